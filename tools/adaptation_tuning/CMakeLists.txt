# moto_adaptation_tuning: the tuning runs of imu+aug's input-activity trigger (docs/observer.md
# sec. 11.3) on scenarios/tuning, with the selection criterion and ship rule fixed in the source. The
# grid that chose sec. 11.2's NIS values (floor, window, fall_time) is this tool as of commit 226da01.
# With --states FILE [VARIANTS]: the exploratory w_y / f_z states study of sec. 11.4; with --select FILE and
# --judge FILE S_MIN: the lock-in study and its ship rule of sec. 11.5. Not part of ctest.
add_executable(moto_adaptation_tuning adaptation_tuning.cpp)
target_link_libraries(moto_adaptation_tuning PRIVATE moto::suite moto::warnings)
target_compile_definitions(moto_adaptation_tuning PRIVATE MOTO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
