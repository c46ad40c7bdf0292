# moto_lean_remainder: exploratory measurement and linear prediction of imu+aug's static lean, F_fy and
# F_ry errors on the straights after the standstill calibration (docs/observer.md sec. 11.10) and rule E on
# the accel_bias_y weight by expected error (sec. 11.11). Its runs are not part of ctest.
add_executable(moto_lean_remainder lean_remainder.cpp)
target_link_libraries(moto_lean_remainder PRIVATE moto::suite moto::warnings)
target_compile_definitions(moto_lean_remainder PRIVATE MOTO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
