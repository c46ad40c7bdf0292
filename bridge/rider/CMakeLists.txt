# moto::rider — closed-loop rider (speed PI + gain-scheduled LQR path follower), manoeuvres,
# scenario policies, input replay (scenario and record files are read by moto::estimator_io).
# Plant-agnostic: depends on the Jourdain model only for its own design linearizations; no Simbody
# here (the plants of moto::runs drive this rider).
add_library(moto_rider
  src/path.cpp
  src/clothoid_turn_path.cpp
  src/slalom_path.cpp
  src/rider.cpp
  src/replay.cpp
  src/scenario.cpp
  src/road_spec.cpp
  src/input_events.cpp
)
add_library(moto::rider ALIAS moto_rider)
target_include_directories(moto_rider PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(moto_rider PUBLIC moto::estimator moto::estimator_io PRIVATE moto::warnings)
target_compile_features(moto_rider PUBLIC cxx_std_17)
