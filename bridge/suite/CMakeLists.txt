# moto::suite — the paper's experiment suite (moto paper): scenarios x plants x observer settings,
# outputs, report and gnuplot figures. The plants come from the moto::runs registry (through
# moto::bridge), the Simbody ones when the build has them.
add_library(moto_suite
  src/paper_suite.cpp
  src/run_outputs.cpp
  src/report.cpp
  src/report_claims.cpp
  src/report_tables.cpp
  src/figures.cpp
  src/observer_figures.cpp
  src/settings.cpp
  src/observers_report.cpp
  src/normal_load_metrics.cpp
)
add_library(moto::suite ALIAS moto_suite)
target_include_directories(moto_suite PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(moto_suite PUBLIC moto::bridge moto::runs PRIVATE nlohmann_json::nlohmann_json moto::warnings)
find_package(Threads REQUIRED)
target_link_libraries(moto_suite PRIVATE Threads::Threads)
