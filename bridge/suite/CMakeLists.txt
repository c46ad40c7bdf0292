# moto::suite — the paper's experiment suite (moto paper): scenarios x plants x observer settings,
# outputs, report and gnuplot figures. The Simbody plants come in through moto::engines.
add_library(moto_suite
  src/paper_suite.cpp
  src/plants.cpp
  src/run_outputs.cpp
  src/report.cpp
  src/figures.cpp
)
add_library(moto::suite ALIAS moto_suite)
target_include_directories(moto_suite PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(moto_suite PUBLIC moto::bridge PRIVATE nlohmann_json::nlohmann_json moto::warnings)
find_package(Threads REQUIRED)
target_link_libraries(moto_suite PRIVATE Threads::Threads)
if(MOTO_WITH_SIMBODY)
  # plants.cpp includes the engines (Simbody) headers; -UNDEBUG comes with moto::engines.
  target_link_libraries(moto_suite PRIVATE moto::engines)
  target_compile_definitions(moto_suite PRIVATE MOTO_HAVE_SIMBODY)
endif()
