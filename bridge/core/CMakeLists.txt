# moto::bridge — runs plant + sensors + observer in lockstep; metrics; log I/O. No Simbody here:
# the Simbody plant is reached through moto::reference_sim where the CLI links it.
add_library(moto_bridge
  src/metrics.cpp
  src/log_csv.cpp
  src/sensor_log.cpp
  src/offline_estimate.cpp
  src/sensor_noise.cpp
  src/plant_record.cpp
  src/estimation_run.cpp
)
add_library(moto::bridge ALIAS moto_bridge)
target_include_directories(moto_bridge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(moto_bridge PUBLIC moto::estimator moto::estimator_io moto::rider PRIVATE moto::warnings)
