# moto_truth_integration_study: the danger truth's integration settings judged against a tight
# reference (docs/benchmarks.md, "The impact instant localized within the step"), and its settling
# against a long one ("The danger truth's settling against a settled start"). Not part of ctest.
add_executable(moto_truth_integration_study truth_integration_study.cpp)
target_link_libraries(moto_truth_integration_study PRIVATE moto::danger_bench moto::runs moto::rider moto::warnings)
target_compile_definitions(moto_truth_integration_study PRIVATE MOTO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
