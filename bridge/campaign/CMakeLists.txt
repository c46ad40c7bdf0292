# moto::campaign — Monte-Carlo campaigns (moto campaign run / report, docs/campaigns.md): counter-based
# draws, perturbed plant runs with the suite's observer settings, shards, resume, merge and report.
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
)
add_library(moto::campaign ALIAS moto_campaign)
target_include_directories(moto_campaign PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(moto_campaign PUBLIC moto::bridge moto::runs moto::estimator_io nlohmann_json::nlohmann_json
  PRIVATE moto::suite moto::warnings)  # suite: the paper suite's schedule speeds
find_package(Threads REQUIRED)
target_link_libraries(moto_campaign PRIVATE Threads::Threads)
