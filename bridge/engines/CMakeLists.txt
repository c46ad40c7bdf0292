# moto::engines — scenario runs on the Simbody plant with the shared rider, and the engine
# cross-checks. Links Simbody, hence spec 9's -UNDEBUG (inherited from moto::reference_sim).
add_library(moto_engines
  src/simbody_run.cpp
  src/realistic_run.cpp
)
add_library(moto::engines ALIAS moto_engines)
target_include_directories(moto_engines PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(moto_engines PUBLIC moto::rider moto::reference_sim moto::realistic_sim moto::realistic_log
  PRIVATE moto::warnings)
