# moto_adaptation_tuning: the tuning runs of imu+aug's adaptive process noise (docs/observer.md
# sec. 11.2) on scenarios/tuning, with the selection criterion fixed in the source. Not part of ctest.
add_executable(moto_adaptation_tuning adaptation_tuning.cpp)
target_link_libraries(moto_adaptation_tuning PRIVATE moto::suite moto::warnings)
target_compile_definitions(moto_adaptation_tuning PRIVATE MOTO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
