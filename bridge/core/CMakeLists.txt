# moto::bridge — the observer benchmark's pieces: sensor noise, error metrics, sensor-set slices,
# one observer pass over a run record (estimation_run.hpp), and the log formats (log CSV, sensor
# logs, offline estimation), and the gnuplot driver. Above moto::runs (it consumes RunRecord), below moto::suite.
add_library(moto_bridge
  src/metrics.cpp
  src/sensor_log.cpp
  src/offline_estimate.cpp
  src/sensor_noise.cpp
  src/standstill_calibration.cpp
  src/standstill_record.cpp
  src/channel_sets.cpp
  src/estimation_run.cpp
  src/gnuplot.cpp
  src/gnuplot_session.cpp
  src/figure_layout.cpp
  src/display_units.cpp
  src/unmeasured_inputs.cpp
  src/truth_compare.cpp
  src/estimate_report.cpp
)
add_library(moto::bridge ALIAS moto_bridge)
target_include_directories(moto_bridge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(moto_bridge PUBLIC moto::estimator moto::estimator_io moto::runs PRIVATE moto::warnings)
target_link_libraries(moto_bridge PRIVATE nlohmann_json::nlohmann_json)  # truth_compare.cpp: metrics JSON (header-only)
