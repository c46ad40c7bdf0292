# moto_bench: Google Benchmark suite (speed is measured here, never in unit tests).
find_package(benchmark REQUIRED)
add_executable(moto_bench
  bm_jourdain.cpp
  bm_observer.cpp
  bm_paper_suite.cpp
  bm_danger.cpp
  bm_augmented.cpp
  bm_kalman_aug.cpp
  bm_number_format.cpp
)
target_compile_definitions(moto_bench PRIVATE MOTO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(moto_bench PRIVATE moto::estimator moto::estimator_io moto::runs moto::suite benchmark::benchmark_main moto::warnings)
if(MOTO_WITH_SIMBODY)
  target_sources(moto_bench PRIVATE bm_realistic.cpp)  # the realistic plant through moto::runs
  # bm_danger.cpp's shipped-threshold benchmarks read data/danger/thresholds.toml (moto::danger_bench's loader)
  target_compile_definitions(moto_bench PRIVATE MOTO_BENCH_DANGER_FILE=1)
  target_link_libraries(moto_bench PRIVATE moto::danger_bench)
  # bm_simbody.cpp drives sim::Plant directly: Simbody headers and -UNDEBUG for that source only
  # (the other benchmarks compile with NDEBUG like the libraries they measure).
  add_library(moto_bench_simbody OBJECT bm_simbody.cpp)
  target_compile_definitions(moto_bench_simbody PRIVATE MOTO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(moto_bench_simbody PRIVATE moto::reference_sim_internal moto::estimator_io moto::runs
                        benchmark::benchmark moto::warnings)
  target_link_libraries(moto_bench PRIVATE moto_bench_simbody)
endif()
