# moto::campaign — Monte-Carlo campaigns (moto campaign run / report, docs/campaigns.md): counter-based
# draws, perturbed plant runs with the suite's observer settings, shards, resume, merge and report;
# danger scoring of the danger library's runs (moto::danger_bench's event truth and judge).
add_library(moto_campaign
  src/sampling.cpp
  src/perturb.cpp
  src/setup.cpp
  src/draw.cpp
  src/runner.cpp
  src/statistics.cpp
  src/merge.cpp
  src/report_data.cpp
  src/report.cpp
  src/figures.cpp
  src/histogram.cpp
  src/sensitivity.cpp
  src/report_danger.cpp
  src/danger_scoring.cpp
)
add_library(moto::campaign ALIAS moto_campaign)
target_include_directories(moto_campaign PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(moto_campaign PUBLIC moto::bridge moto::runs moto::estimator_io nlohmann_json::nlohmann_json
  PRIVATE moto::suite moto::warnings)  # suite: the settings table, its designs and observers
# The suite's settings table is internal to moto::suite (bridge/suite/src/settings.hpp): the one
# place that names, designs and builds every observer setting, used here rather than copied.
target_include_directories(moto_campaign PRIVATE ${PROJECT_SOURCE_DIR}/bridge/suite/src)
if(MOTO_WITH_SIMBODY)
  target_link_libraries(moto_campaign PRIVATE moto::danger_bench)  # event truth, monitor pass, judge
endif()
find_package(Threads REQUIRED)
target_link_libraries(moto_campaign PRIVATE Threads::Threads)
