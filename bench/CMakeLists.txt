# moto_bench: Google Benchmark suite (speed is measured here, never in unit tests).
find_package(benchmark REQUIRED)
add_executable(moto_bench
  bm_jourdain.cpp
  bm_observer.cpp
  bm_paper_suite.cpp
  bm_danger.cpp
)
target_compile_definitions(moto_bench PRIVATE MOTO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(moto_bench PRIVATE moto::estimator moto::estimator_io moto::runs moto::suite benchmark::benchmark_main moto::warnings)
if(MOTO_WITH_SIMBODY)
  target_sources(moto_bench PRIVATE bm_simbody.cpp bm_realistic.cpp)  # Simbody plants of moto::runs
endif()
