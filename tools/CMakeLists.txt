# Developer tools (option MOTO_BUILD_TOOLS, default OFF; scripts/setup.sh sets it). Their runs are not part of ctest; the
# refusals of moto_adaptation_tuning are (tool_adaptation_tuning_*, tests/bridge/CMakeLists.txt).
# moto_make_example_log: regenerates data/logs/example_straight_80kph_imu{,_truth}.csv (README,
# "Offline estimation").
add_executable(moto_make_example_log make_example_log.cpp)
target_link_libraries(moto_make_example_log PRIVATE moto::bridge moto::runs moto::rider moto::estimator_io CLI11::CLI11 moto::warnings)
add_subdirectory(floor_study)  # moto_floor_study: docs/realistic_plant.md, "Convergence floor"
add_subdirectory(adaptation_tuning)  # moto_adaptation_tuning: docs/observer.md sec. 11.2, "Tuning runs"
add_subdirectory(truth_integration_study)  # moto_truth_integration_study: docs/benchmarks.md, "The impact instant localized within the step"
add_subdirectory(danger_label)  # moto_danger_label: docs/danger.md, "Held-out protocol"
add_subdirectory(lateral_modes)  # moto_lateral_modes: docs/observer.md sec. 11.8, "Lateral offset modes"
add_subdirectory(standstill_calibration)  # moto_standstill_compare: docs/observer.md sec. 11.9, "Standstill calibration"
add_subdirectory(lean_remainder)  # moto_lean_remainder: docs/observer.md sec. 11.10, "The lean remainder"
