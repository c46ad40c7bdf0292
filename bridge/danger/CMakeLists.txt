# moto::danger_bench — the danger benchmark (`moto danger`, docs/danger.md): event truth of
# realistic-plant runs, the monitor (moto::danger in moto::estimator) on the observer's estimates
# and on the truth, report and figures. Needs the realistic plant (MOTO_WITH_SIMBODY).
add_library(moto_danger_bench
  src/event_truth.cpp
  src/cause_onset.cpp
  src/thresholds_loader.cpp
  src/monitor_pass.cpp
  src/estimate_pass.cpp
  src/danger_bench.cpp
  src/danger_stats.cpp
  src/danger_files.cpp
  src/danger_figure.cpp
  src/danger_report.cpp
)
add_library(moto::danger_bench ALIAS moto_danger_bench)
target_include_directories(moto_danger_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(moto_danger_bench PUBLIC moto::bridge moto::runs moto::realistic_sim moto::suite
  PRIVATE nlohmann_json::nlohmann_json moto::warnings)
find_package(Threads REQUIRED)
target_link_libraries(moto_danger_bench PRIVATE Threads::Threads)
