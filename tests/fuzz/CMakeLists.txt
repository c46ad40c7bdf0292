# moto_fuzz (fuzz_parsers.cpp): in-process mutation fuzzing of the input parsers, one ctest per
# parser with a fixed number of executions and a fixed seed (deterministic; a few seconds each).
# The longer campaign (>= 1e6 executions per parser) is in docs/reliability.md.
add_executable(moto_fuzz fuzz_parsers.cpp)
target_link_libraries(moto_fuzz PRIVATE moto::estimator_io moto::rider moto::warnings)
set_target_properties(moto_fuzz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(seeds_vehicle ${PROJECT_SOURCE_DIR}/data/vehicles/gsxr1000.toml ${PROJECT_SOURCE_DIR}/data/vehicles/gsxr1000_paper.toml)
set(seeds_scenario ${PROJECT_SOURCE_DIR}/scenarios/straight_80kph.toml ${PROJECT_SOURCE_DIR}/scenarios/lane_change_100kph.toml
    ${PROJECT_SOURCE_DIR}/scenarios/turn_50m.toml)
set(seeds_sensor ${PROJECT_SOURCE_DIR}/data/sensors/imu.toml ${PROJECT_SOURCE_DIR}/data/sensors/paper.toml)
set(seeds_weights ${PROJECT_SOURCE_DIR}/data/weights/default.toml)
set(seeds_gains ${PROJECT_SOURCE_DIR}/data/logs/example_gain_80kph_imu.json)
# The shipped log's header and first 20 samples: the parser's paths are all reached on a short
# log, and a 500-row seed would make each execution ~25 x slower.
file(STRINGS ${PROJECT_SOURCE_DIR}/data/logs/example_straight_80kph_imu.csv log_lines LIMIT_COUNT 21)
string(REPLACE ";" "\n" log_text "${log_lines}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/log_seed.csv "${log_text}\n")
set(seeds_log ${CMAKE_CURRENT_BINARY_DIR}/log_seed.csv)
# Executions per parser in ctest: 2000 keeps each target under ~5 s on a loaded core (measured
# 0.3..4 s at load 16 on 2 cores; the slowest, gains, parses a ~100 kB JSON per run);
# --max-seconds 30 (Release; times MOTO_TEST_TIME_SCALE, tests/CMakeLists.txt, so 450 s under the
# sanitize presets, below sanitize-fast's 600 s per-test timeout) caps a pathological slow-down.
moto_time_budget(fuzz_seconds 30)
foreach(target vehicle scenario sensor weights gains log)
  add_test(NAME fuzz_${target}
    COMMAND moto_fuzz --target ${target} --runs 2000 --seed 1 --max-seconds ${fuzz_seconds} ${seeds_${target}})
endforeach()
