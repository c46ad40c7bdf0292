# moto_standstill_compare: imu+aug with the standstill gyro calibration against the shipped file on the
# same runs, and the ship rule's items (docs/observer.md sec. 11.9). Exploratory: its runs are not part of ctest; its refusals are
# (tool_standstill_compare_*, tests/bridge/CMakeLists.txt).
add_executable(moto_standstill_compare standstill_compare.cpp)
target_link_libraries(moto_standstill_compare PRIVATE moto::suite moto::warnings)
target_compile_definitions(moto_standstill_compare PRIVATE MOTO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
