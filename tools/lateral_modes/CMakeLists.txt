# moto_lateral_modes: exploratory eigen-analysis of imu+aug's discrete design, the closed-loop modes
# the lean and the lateral biases take part in and their rates against each process weight
# (docs/observer.md sec. 11.8). Its analysis is not part of ctest; its refusals are
# (tool_lateral_modes_*, tests/bridge/CMakeLists.txt).
add_executable(moto_lateral_modes lateral_modes.cpp)
target_link_libraries(moto_lateral_modes PRIVATE moto::estimator_io moto::warnings)
target_compile_definitions(moto_lateral_modes PRIVATE MOTO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
