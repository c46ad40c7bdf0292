# Tests of the bridge (rider, runs, core, suite) and CLI
moto_add_test(NAME metrics_test SOURCES metrics_test.cpp LIBS moto::bridge)
moto_add_test(NAME sensor_noise_test SOURCES sensor_noise_test.cpp LIBS moto::bridge)
moto_add_test(NAME estimation_run_test SOURCES estimation_run_test.cpp LIBS moto::bridge)
moto_add_test(NAME rider_test SOURCES rider_test.cpp LIBS moto::rider moto::runs)
moto_add_test(NAME scenario_rider_test SOURCES scenario_rider_test.cpp LIBS moto::rider)
moto_add_test(NAME danger_path_shapes_test SOURCES danger_path_shapes_test.cpp LIBS moto::rider)
moto_add_test(NAME truth_log_test SOURCES truth_log_test.cpp LIBS moto::runs)
moto_add_test(NAME run_record_test SOURCES run_record_test.cpp LIBS moto::runs)
# The jourdain plant's run options: budgets from RunOptions, the integrator choice.
moto_add_test(NAME jourdain_plant_options_test SOURCES jourdain_plant_options_test.cpp LIBS moto::runs)
if(MOTO_WITH_SIMBODY)
  # runs_test also recomputes measurements on sim::Plant itself (Simbody headers, -UNDEBUG).
  moto_add_test(NAME runs_test SOURCES runs_test.cpp LIBS moto::runs moto::reference_sim_internal)
  moto_add_test(NAME danger_road_friction_test SOURCES danger_road_friction_test.cpp LIBS moto::runs moto::estimator_io)
  moto_add_test(NAME danger_scenarios_test SOURCES danger_scenarios_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_fourth_set_dangerous_test SOURCES danger_fourth_set_dangerous_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_fifth_set_safe_first_test SOURCES danger_fifth_set_safe_first_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_fifth_set_lowsides_test SOURCES danger_fifth_set_lowsides_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_fifth_set_safe_second_test SOURCES danger_fifth_set_safe_second_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_fifth_set_highsides_test SOURCES danger_fifth_set_highsides_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_sixth_set_safe_second_test SOURCES danger_sixth_set_safe_second_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_sixth_set_falls_test SOURCES danger_sixth_set_falls_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_sixth_set_lowsides_test SOURCES danger_sixth_set_lowsides_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_sixth_set_highsides_test SOURCES danger_sixth_set_highsides_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_sixth_set_safe_first_test SOURCES danger_sixth_set_safe_first_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_sixth_set_safe_third_test SOURCES danger_sixth_set_safe_third_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_seventh_set_falls_test SOURCES danger_seventh_set_falls_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_seventh_set_highsides_test SOURCES danger_seventh_set_highsides_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_eighth_set_highsides_test SOURCES danger_eighth_set_highsides_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_ninth_set_highsides_test SOURCES danger_ninth_set_highsides_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_tenth_set_highsides_test SOURCES danger_tenth_set_highsides_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_eleventh_set_highsides_test SOURCES danger_eleventh_set_highsides_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_seventh_set_lowsides_test SOURCES danger_seventh_set_lowsides_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_seventh_set_safe_first_test SOURCES danger_seventh_set_safe_first_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_seventh_set_safe_second_test SOURCES danger_seventh_set_safe_second_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_seventh_set_safe_third_test SOURCES danger_seventh_set_safe_third_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_eighth_set_safe1_test SOURCES danger_eighth_set_safe1_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_ninth_set_safe1_test SOURCES danger_ninth_set_safe1_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_tenth_set_safe1_test SOURCES danger_tenth_set_safe1_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_eleventh_set_safe1_test SOURCES danger_eleventh_set_safe1_test.cpp LIBS moto::danger_bench moto::estimator_io)

  moto_add_test(NAME danger_eighth_set_lowsides_test SOURCES danger_eighth_set_lowsides_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_ninth_set_lowsides_test SOURCES danger_ninth_set_lowsides_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_tenth_set_lowsides_test SOURCES danger_tenth_set_lowsides_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_eleventh_set_lowsides_front_test SOURCES danger_eleventh_set_lowsides_front_test.cpp LIBS moto::danger_bench moto::estimator_io)

  moto_add_test(NAME danger_tenth_set_extra_test SOURCES danger_tenth_set_extra_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_eleventh_set_lowsides_rear_test SOURCES danger_eleventh_set_lowsides_rear_test.cpp LIBS moto::danger_bench moto::estimator_io)

  moto_add_test(NAME danger_tenth_set_extra2_test SOURCES danger_tenth_set_extra2_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_eleventh_set_lowsides_front2_test SOURCES danger_eleventh_set_lowsides_front2_test.cpp LIBS moto::danger_bench moto::estimator_io)

  moto_add_test(NAME danger_tenth_set_extra3_test SOURCES danger_tenth_set_extra3_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_eleventh_set_lowsides_rear2_test SOURCES danger_eleventh_set_lowsides_rear2_test.cpp LIBS moto::danger_bench moto::estimator_io)

  moto_add_test(NAME danger_eighth_set_safe2_test SOURCES danger_eighth_set_safe2_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_ninth_set_safe2_test SOURCES danger_ninth_set_safe2_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_tenth_set_safe2_test SOURCES danger_tenth_set_safe2_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_eleventh_set_safe2_test SOURCES danger_eleventh_set_safe2_test.cpp LIBS moto::danger_bench moto::estimator_io)

  moto_add_test(NAME danger_eighth_set_falls_test SOURCES danger_eighth_set_falls_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_ninth_set_falls_test SOURCES danger_ninth_set_falls_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_tenth_set_falls_test SOURCES danger_tenth_set_falls_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_eleventh_set_falls_test SOURCES danger_eleventh_set_falls_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_eleventh_set_falls2_test SOURCES danger_eleventh_set_falls2_test.cpp LIBS moto::danger_bench moto::estimator_io)

  moto_add_test(NAME danger_eighth_set_safe3_test SOURCES danger_eighth_set_safe3_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_ninth_set_safe3_test SOURCES danger_ninth_set_safe3_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_tenth_set_safe3_test SOURCES danger_tenth_set_safe3_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_eleventh_set_safe3_test SOURCES danger_eleventh_set_safe3_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_eleventh_set_safe4_test SOURCES danger_eleventh_set_safe4_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_cause_onset_test SOURCES danger_cause_onset_test.cpp LIBS moto::danger_bench)
  moto_add_test(NAME danger_bench_test SOURCES danger_bench_test.cpp LIBS moto::danger_bench nlohmann_json::nlohmann_json)
  target_include_directories(danger_bench_test PRIVATE ${PROJECT_SOURCE_DIR}/bridge/danger/src)  # write_summary_json
  moto_add_test(NAME danger_truth_column_test SOURCES danger_truth_column_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_thresholds_keys_test SOURCES danger_thresholds_keys_test.cpp LIBS moto::danger_bench)
  moto_add_test(NAME danger_steady_lean_test SOURCES danger_steady_lean_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME ekf_vs_schedule_test SOURCES ekf_vs_schedule_test.cpp LIBS moto::suite moto::estimator_io)
endif()
moto_add_test(NAME kalman_plant_consistency_test SOURCES kalman_plant_consistency_test.cpp LIBS moto::bridge moto::estimator_io)
moto_add_test(NAME offline_estimate_test SOURCES offline_estimate_test.cpp LIBS moto::bridge moto::estimator_io)
moto_add_test(NAME offline_estimate_inputs_test SOURCES offline_estimate_inputs_test.cpp LIBS moto::bridge moto::estimator_io)
moto_add_test(NAME paper_suite_test SOURCES paper_suite_test.cpp LIBS moto::suite nlohmann_json::nlohmann_json)
target_include_directories(paper_suite_test PRIVATE ${PROJECT_SOURCE_DIR}/bridge/suite/src)  # report_claims.hpp
# The figure helpers: envelope decimation, y axes, styles, display units.
moto_add_test(NAME figure_layout_test SOURCES figure_layout_test.cpp LIBS moto::bridge)
# The gnuplot driver's long-lived process: a figure's bytes do not depend on what it drew before.
moto_add_test(NAME gnuplot_session_test SOURCES gnuplot_session_test.cpp LIBS moto::bridge)
# The error contract itself (bridge/cli/error_contract.cpp): exit 2 / exit 3 mapping, one line.
moto_add_test(NAME cli_error_contract_test SOURCES cli_error_contract_test.cpp LIBS moto::cli_errors moto::estimator_io)
# The output directory a refused or failed command does not leave behind (bridge/cli/output_directory.cpp).
moto_add_test(NAME cli_output_directory_test SOURCES cli_output_directory_test.cpp LIBS moto::cli_errors moto::estimator_io)
# CLI usage errors (bridge/cli/main.cpp): exit code 2 and one line "moto <command>: <option>: <message>".
set(veh ${PROJECT_SOURCE_DIR}/data/vehicles/gsxr1000.toml)
set(data ${PROJECT_SOURCE_DIR}/data)
set(imu ${PROJECT_SOURCE_DIR}/data/sensors/imu.toml)
set(gain ${PROJECT_SOURCE_DIR}/data/logs/example_gain_80kph_imu.json)
set(log ${PROJECT_SOURCE_DIR}/data/logs/example_straight_80kph_imu.csv)
set(out ${CMAKE_CURRENT_BINARY_DIR})
# A usage-error test (cli_usage_error.cmake: exit code 2, exactly one line on stderr beginning with
# PREFIX, nothing on stdout). ARGS: the command line, '|'-separated; CONTAINS, FORBID, NO_PATH: the
# script's optional checks; PROGRAM: the executable target (default moto).
function(moto_cli_usage_error name)
  cmake_parse_arguments(PARSE_ARGV 1 U "" "PROGRAM;ARGS;PREFIX;CONTAINS;FORBID;NO_PATH" "")
  if(NOT DEFINED U_PROGRAM)
    set(U_PROGRAM moto)
  endif()
  set(defs "")
  foreach(k CONTAINS FORBID NO_PATH)
    if(DEFINED U_${k})
      list(APPEND defs "-D${k}=${U_${k}}")
    endif()
  endforeach()
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DMOTO=$<TARGET_FILE:${U_PROGRAM}> "-DARGS=${U_ARGS}" "-DPREFIX=${U_PREFIX}" ${defs}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_usage_error.cmake)
endfunction()
foreach(case
    "unknown_option|simulate|--out|unused.csv|--bogus|moto simulate: --bogus: "
    "out_of_range|simulate|--speed-kph|5|moto simulate: --speed-kph: "
    "not_a_number|simulate|--speed-kph|abc|moto simulate: --speed-kph: "
    "missing_required|modes|moto modes: --vehicle: "
    # Input refusals of every command (README, "Errors and exit codes"): same one-line contract.
    "simulate_nan_torque|simulate|--vehicle|${veh}|--out|${out}/nan.csv|--steer-torque-step|nan|moto simulate: --steer-torque-step: "
    "simulate_out_is_input|simulate|--vehicle|${veh}|--out|${veh}|moto simulate: --out: "
    "estimate_out_is_log|estimate|--vehicle|${veh}|--observer|${gain}|--log|${log}|--out|${log}|moto estimate: --out: "
    "design_vehicle_is_directory|design|--vehicle|${data}|--speed-kph|80|--sensors|${imu}|--out|${out}/dir.json|moto design: ${data}: is a directory"
    "equilibrium_directory|equilibrium|--vehicle|${data}|--speed-kph|80|moto equilibrium: ${data}: is a directory"
    "vehicle_directory|vehicle|${data}|moto vehicle: "
    "observability_sensors_directory|observability|--vehicle|${veh}|--speed-kph|80|--sensors|${data}|moto observability: "
    "modes_speed_out_of_range|modes|--vehicle|${veh}|--speeds|1:2:1|moto modes: "
    "modes_speeds_kph_out_of_range|modes|--vehicle|${veh}|--speeds-kph|5:20:5|moto modes: --speeds-kph '5:20:5' (in m/s: "
    "paper_jobs_out_of_range|paper|--jobs|999|moto paper: --jobs: ")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(LENGTH parts n)
  math(EXPR last "${n} - 1")
  math(EXPR nargs "${n} - 2")
  list(GET parts ${last} prefix)
  list(SUBLIST parts 1 ${nargs} args)
  string(REPLACE ";" "|" args "${args}")
  moto_cli_usage_error(cli_usage_error_${name}
    ARGS "${args}"
    PREFIX "${prefix}")
endforeach()
# moto --version: "moto <project version>" on stdout, exit 0.
add_test(NAME cli_version
  COMMAND ${CMAKE_COMMAND} -DMOTO=$<TARGET_FILE:moto> -DEXPECTED=moto\ ${PROJECT_VERSION}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_version.cmake)
# One CLI convention (README, "The CLI"): per command a happy path and a refusal; --vehicle,
# --rate-hz, the shared model options (bridge/cli/model_options.hpp), defaults in --help, --json.
set(cli_run ${CMAKE_CURRENT_SOURCE_DIR}/cli_run.cmake)
# Bound of each `moto` command of these tests: 120 s in Release (the slowest, one `moto paper`
# straight, takes ~3 s there) times MOTO_TEST_TIME_SCALE (tests/CMakeLists.txt: 15 in the sanitize
# presets, 1800 s). An integer MOTO_CLI_TIMEOUT in the test's environment overrides it, in every
# script that runs `moto` (cli_timeout.cmake).
moto_time_budget(cli_seconds 120)
set(cli_timeout -DTIMEOUT=${cli_seconds})
# A bounded run's MAX_SECONDS (cli_bounded_run.cmake): 10 s and 30 s in Release, scaled alike.
moto_time_budget(bounded_10 10)
moto_time_budget(bounded_30 30)
# The moto_adaptation_tuning refusal tests' TIMEOUT (below): 10 s in Release, scaled alike.
moto_time_budget(tool_seconds 10)
foreach(case
    "vehicle_json|0|vehicle|--vehicle|${veh}|--json|JSON=1"
    "vehicle_positional|0|vehicle|${veh}|STDOUT_REGEX=trail +0.0965 m"
    "vehicle_derive|0|vehicle|--vehicle|${veh}|--derive|STDOUT_REGEX=.geometry_from.*trail = 0.0965"
    "vehicle_help|0|vehicle|--help|STDOUT_REGEX=--vehicle"
    "vehicle_two_files|2|vehicle|--vehicle|${veh}|${data}/vehicles/gsxr1000_paper.toml|PREFIX=moto vehicle: --vehicle "
    "equilibrium_linear|0|equilibrium|--vehicle|${veh}|--speed-kph|80|--tyre-law|linear|--json|JSON=1|STDOUT_REGEX=tyre law linear"
    "equilibrium_bad_law|2|equilibrium|--vehicle|${veh}|--speed-kph|80|--tyre-law|magic|PREFIX=moto equilibrium: --tyre-law: "
    "observability_profile|0|observability|--vehicle|${veh}|--speed-kph|80|--sensors|${imu}|--profile|corrected|--json|JSON=1"
    "observability_bad_profile|2|observability|--vehicle|${veh}|--speed-kph|80|--sensors|${imu}|--profile|exact|PREFIX=moto observability: --profile: "
    # --augmentation's refusals (docs/observer.md sec. 4): the file missing, a kind whose channel the
    # sensor set lacks (io::require_channels, the kinds allowed with the set listed); an unknown key in
    # cli_observability_augmented_test.sh. (The line's '; ' would split a CMake list: PREFIX up to it, CONTAINS after.)
    "observability_augmentation_missing|2|observability|--vehicle|${veh}|--speed-kph|80|--sensors|${imu}|--augmentation|${out}/no_such_augmentation.toml|PREFIX=moto observability: ${out}/no_such_augmentation.toml: no such file"
    "observability_augmentation_no_channel|2|observability|--vehicle|${veh}|--speed-kph|80|--sensors|${data}/sensors/paper.toml|--augmentation|${CMAKE_CURRENT_SOURCE_DIR}/data/paper_aug_wheel_scale.toml|PREFIX=moto observability: ${CMAKE_CURRENT_SOURCE_DIR}/data/paper_aug_wheel_scale.toml: disturbance[1].kind: 'wheel_scale_front' has no channel in sensor set 'paper'|CONTAINS=allowed with this set: resistance_front, resistance_rear, resistance_total, gyro_bias_x, gyro_bias_z, accel_bias_x, accel_bias_y"
    "design_contact|0|design|--vehicle|${veh}|--speed-kph|80|--sensors|${imu}|--out|${out}/contact_gain.json|--contact|paper|--json|JSON=1|STDOUT_REGEX=\"contact\": \"paper\""
    "design_help_defaults|0|design|--help|STDOUT_REGEX=--tyre-law TEXT:{mfmc,linear}=mfmc"
    "design_bad_contact|2|design|--vehicle|${veh}|--speed-kph|80|--sensors|${imu}|--out|${out}/bad.json|--contact|round|PREFIX=moto design: --contact: "
    "simulate_rate_hz|0|simulate|--vehicle|${veh}|--duration|0.1|--rate-hz|50|--profile|paper|--out|${out}/rate.csv"
    "simulate_old_rate_name|0|simulate|--vehicle|${veh}|--duration|0.1|--sample-rate-hz|50|--out|${out}/rate_old.csv"
    "simulate_help|0|simulate|--help|STDOUT_REGEX=--rate-hz FLOAT:[^=]*=100\n"
    "simulate_both_rates|2|simulate|--vehicle|${veh}|--rate-hz|50|--sample-rate-hz|50|--out|${out}/both.csv|PREFIX=moto simulate: --"
    "simulate_rate_out_of_range|2|simulate|--vehicle|${veh}|--rate-hz|0.5|--out|${out}/slow.csv|PREFIX=moto simulate: --rate-hz: ")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 rc)
  set(args "")
  set(defs "")
  list(SUBLIST parts 2 -1 rest)
  foreach(p IN LISTS rest)
    if(p MATCHES "^(JSON|STDOUT_REGEX|PREFIX|CONTAINS)=")
      list(APPEND defs "-D${p}")
    else()
      list(APPEND args "${p}")
    endif()
  endforeach()
  string(REPLACE ";" "|" args "${args}")
  add_test(NAME cli_${name} COMMAND ${CMAKE_COMMAND} -DMOTO=$<TARGET_FILE:moto> "-DARGS=${args}" -DEXPECT_RC=${rc} ${defs}
                                    ${cli_timeout} -P ${cli_run})
endforeach()
# --json of the commands that write files (README, "The CLI"): stdout is one JSON object with the
# run's figures and the files written; run in the source tree (the suites' default data paths).
# The regexes check identities of the inputs: runs = scenarios x plants x settings (1 x 1 x 9 for
# paper, 1 x 1 x 7 for observers), samples = duration x rate + 1, draws = the campaign's `draws`.
function(moto_cli_json name args regex)
  add_test(NAME cli_${name}_json WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    COMMAND ${CMAKE_COMMAND} -DMOTO=$<TARGET_FILE:moto> "-DARGS=${args}" -DEXPECT_RC=0 -DJSON=1 "-DSTDOUT_REGEX=${regex}"
            ${cli_timeout} -P ${cli_run})
endfunction()
moto_cli_json(paper "paper|--only|straight_50kph|--plant|jourdain|--no-figures|--quiet|--json|--out|${out}/json_paper"
              "\"runs\": 9,.*\"claims\".*\"report\": \"[^\"]*json_paper/report.md\"")
moto_cli_json(observers "observers|--only|straight_50kph|--plant|jourdain|--no-figures|--quiet|--json|--out|${out}/json_obs"
              "\"runs\": 7,.*\"report\": \"[^\"]*json_obs/report.md\"")
moto_cli_json(estimate "estimate|--vehicle|${veh}|--observer|${gain}|--log|${log}|--out|${out}/json_est.csv|--json"
              "\"samples\": 501,.*\"v_x\": {[^}]*\"unit\": \"m/s\".*\"files\": .*json_est.report.md\"")
moto_cli_json(simulate "simulate|--engine|jourdain|--vehicle|${veh}|--speed-kph|80|--duration|0.1|--json|--out|${out}/json_sim.csv"
              "\"status\": \"completed\",.*\"samples\": 11,.*json_sim.csv\"")
# campaign run from an empty directory (computed = draws), then report on it.
add_test(NAME cli_campaign_json_clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${out}/json_campaign)
set_tests_properties(cli_campaign_json_clean PROPERTIES FIXTURES_SETUP json_campaign_clean)
moto_cli_json(campaign_run "campaign|run|${CMAKE_CURRENT_SOURCE_DIR}/data/tiny_campaign.toml|--out|${out}/json_campaign|--quiet|--json"
              "\"computed\": 6,\n  \"already_complete\": 0,\n  \"shard_draws\": 6,")
set_tests_properties(cli_campaign_run_json PROPERTIES FIXTURES_REQUIRED json_campaign_clean FIXTURES_SETUP json_campaign_run)
moto_cli_json(campaign_report "campaign|report|${out}/json_campaign|--no-figures|--json"
              "\"draws\": 6,\n  \"report\": \"[^\"]*json_campaign/report.md\"")
set_tests_properties(cli_campaign_report_json PROPERTIES FIXTURES_REQUIRED json_campaign_run)
# A failed rerun of campaign report into a directory holding an earlier report: the figures fail
# after the directory was committed (no gnuplot on an empty PATH), and the stale report.md must be
# gone (one error line; the user's directory keeps only its own file).
add_test(NAME cli_campaign_report_failed_rerun
  COMMAND ${CMAKE_COMMAND} -E env PATH=${out}/no_such_bin_dir ${CMAKE_COMMAND} -DMOTO=$<TARGET_FILE:moto>
          "-DARGS=campaign|report|${out}/json_campaign|--out|${out}/report_rerun" -DEXPECT_RC=2
          "-DPREFIX=moto campaign: gnuplot failed (status " -DUSER_DIR=${out}/report_rerun -DSTALE=report.md ${cli_timeout}
          -P ${cli_run})
set_tests_properties(cli_campaign_report_failed_rerun PROPERTIES FIXTURES_REQUIRED json_campaign_run)
if(MOTO_WITH_SIMBODY)  # the danger benchmark runs the realistic plant
  moto_cli_json(danger "danger|--only|fall_capsize_10kph|--observers|imu|--no-figures|--quiet|--json|--out|${out}/json_danger"
                "\"runs\": 1,.*\"report\": \"[^\"]*json_danger/report.md\"")
  # --only with names no scenario of the library has (one known name among them): exit 2 before
  # anything is written, one line naming --only, the unknown names in the given order (not the known
  # one) and where the allowed names are (the library is too long to list).
  moto_cli_usage_error(cli_danger_only_unknown
    ARGS "danger|--only|no_such_run,fall_capsize_10kph,fall_capsize_10kphx|--no-figures|--quiet|--out|${out}/only_unknown"
    PREFIX "moto danger: --only: no_such_run, fall_capsize_10kphx: no danger scenario of these names; allowed: one of the "
    CONTAINS "scenario names in ${PROJECT_SOURCE_DIR}/scenarios/danger (each *.toml's [scenario] name"
    NO_PATH "${out}/only_unknown")
  # tools/danger_replay.py (docs/danger.md, "Warnings") on four short tuning runs of moto danger, one of
  # each label: validate matches them (exit 0) and not a run of other rules (exit 1); its refusals
  # (the RL key, a bad --set, a missing directory: one line, exit 2). Python 3.11 with NumPy: the
  # system interpreter, where scripts/setup.sh installs python3-numpy (a python3 earlier on PATH, pyenv
  # or venv, may lack it). About 14 s of CPU at a load of 2; FL's checks (two more runs where FL acts, a
  # synthetic reversal) make it 1.4 x the test without them (15.5 against 10.9 s wall in one run).
  if(EXISTS /usr/bin/python3)
    execute_process(COMMAND /usr/bin/python3 -c "import numpy, tomllib" RESULT_VARIABLE _moto_replay_py
                    OUTPUT_QUIET ERROR_QUIET)
  endif()
  if(_moto_replay_py EQUAL 0)
    add_test(NAME danger_replay_test
      COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/danger_replay_test.py --moto $<TARGET_FILE:moto>
              --root ${PROJECT_SOURCE_DIR} --out ${out}/danger_replay)
    set_tests_properties(danger_replay_test PROPERTIES TIMEOUT ${cli_seconds})
  else()
    message(STATUS "danger_replay_test skipped: no /usr/bin/python3 3.11 with numpy (apt-get install python3-numpy)")
  endif()
  # One unknown name: the singular form, and the section of docs/danger.md that lists the names (the
  # message cites it as docs/danger.md, "Scenario library").
  moto_cli_usage_error(cli_danger_only_unknown_one
    ARGS "danger|--only|no_such_run|--no-figures|--quiet|--out|${out}/only_unknown_one"
    PREFIX "moto danger: --only: no_such_run: no danger scenario of that name; allowed: one of the "
    CONTAINS "docs/danger.md, \"Scenario library\")"
    NO_PATH "${out}/only_unknown_one")
  # A Kalman crown radius not below its wheel's radius: exit 2 before any run, one line naming the
  # weights file and the key with its allowed range (not the --observers option).
  moto_cli_usage_error(cli_danger_kalman_crown_refused
    ARGS "danger|--only|fall_capsize_10kph|--observers|ekf|--no-figures|--quiet|--kalman-weights|${CMAKE_CURRENT_SOURCE_DIR}/data/kalman_crown_too_big.toml|--out|${out}/crown_refused"
    PREFIX "moto danger: ${CMAKE_CURRENT_SOURCE_DIR}/data/kalman_crown_too_big.toml: weights 'crown_too_big': model.crown_radius_rear = 0.5 m; allowed: 0 <= model.crown_radius_rear < "
    FORBID "--observers")
  # One refusal of a thresholds file (docs/danger.md, "Thresholds file"): the shipped
  # data/danger/thresholds.toml with REGEX replaced by REPL, written to ${out}/NAME.toml; `moto danger` must
  # stop before any run with exit 2 and the one line "moto danger: <that file>: " PREFIX.
  function(moto_danger_thresholds_refused name regex repl prefix)
    add_test(NAME ${name}
      COMMAND ${CMAKE_COMMAND} -DMOTO=$<TARGET_FILE:moto> -DSRC1=${PROJECT_SOURCE_DIR}/data/danger/thresholds.toml
              "-DREGEX1=${regex}" "-DREPL1=${repl}" -DIN1=${out}/${name}.toml
              "-DARGS=danger|--only|fall_capsize_10kph|--observers|imu|--no-figures|--quiet|--thresholds|@IN1@|--out|${out}/${name}"
              -DEXPECT_RC=2 "-DPREFIX=moto danger: ${out}/${name}.toml: ${prefix}"
              ${cli_timeout} -P ${cli_run})
  endfunction()
  # A thresholds file with a key of "Monitor rules chosen on 85 runs" out of range (a negative
  # rear_slide_min): exit 2 before any run, one line naming the file, the key and its allowed range.
  moto_danger_thresholds_refused(cli_danger_thresholds_refused
    "\nrear_slide_min = [0-9.]+" "\nrear_slide_min = -0.1"
    "timing.rear_slide_min: got -0.1; allowed: a finite number in [0, 1] s")
  # The keys of "Monitor rules chosen on 128 runs": a negative slip_min_speed, and a front_slide_min
  # (absent from the data file: inserted into [timing]) above its 1 s range.
  moto_danger_thresholds_refused(cli_danger_thresholds_slip_min_speed_refused
    "\nslip_min_speed = [0-9.]+" "\nslip_min_speed = -0.5"
    "friction.slip_min_speed: got -0.5; allowed: a finite number in [0, 10] m/s")
  moto_danger_thresholds_refused(cli_danger_thresholds_front_slide_min_refused
    "\nrear_slide_min = " "\nfront_slide_min = 1.5\nrear_slide_min = "
    "timing.front_slide_min: got 1.5; allowed: a finite number in [0, 1] s")
  # The keys of "Monitor rules chosen on 193 runs": a rear_lock_class_bound above its 10 s range, and a
  # fall_saturation_min (absent from the data file: inserted into [timing]) above its 1 s range.
  moto_danger_thresholds_refused(cli_danger_thresholds_lock_class_bound_refused
    "\nrear_lock_class_bound = [0-9.]+" "\nrear_lock_class_bound = 12.5"
    "timing.rear_lock_class_bound: got 12.5; allowed: a finite number in [0, 10] s")
  moto_danger_thresholds_refused(cli_danger_thresholds_fall_saturation_min_refused
    "\nrear_slide_min = " "\nfall_saturation_min = 1.5\nrear_slide_min = "
    "timing.fall_saturation_min: got 1.5; allowed: a finite number in [0, 1] s")
  # The candidate keys of docs/danger.md, "Warnings": a class_hold (absent from the data file: inserted)
  # above its 10 s range, a negative one, and a fall_needs_stops_beyond_impact (FS, in the data file since the
  # eleventh look: its value replaced) that is not true or false.
  moto_danger_thresholds_refused(cli_danger_thresholds_class_hold_refused
    "\nrear_slide_min = " "\nclass_hold = 12.5\nrear_slide_min = "
    "timing.class_hold: got 12.5; allowed: a finite number in [0, 10] s")
  moto_danger_thresholds_refused(cli_danger_thresholds_class_hold_negative_refused
    "\nrear_slide_min = " "\nclass_hold = -1.5\nrear_slide_min = "
    "timing.class_hold: got -1.5; allowed: a finite number in [0, 10] s")
  moto_danger_thresholds_refused(cli_danger_thresholds_fall_stops_refused
    "\nfall_needs_stops_beyond_impact = true " "\nfall_needs_stops_beyond_impact = 1 "
    "roll.fall_needs_stops_beyond_impact: got an integer; allowed: true or false")
  # The candidate key RL of docs/danger.md, "Warnings" (absent from the data file: inserted into [roll]):
  # a rear_lock_lean_deg above its 89 deg range, and a negative one.
  moto_danger_thresholds_refused(cli_danger_thresholds_lock_lean_refused
    "\nhorizon = " "\nrear_lock_lean_deg = 95\nhorizon = "
    "roll.rear_lock_lean_deg: got 95; allowed: a finite number in [0, 89] deg")
  moto_danger_thresholds_refused(cli_danger_thresholds_lock_lean_negative_refused
    "\nhorizon = " "\nrear_lock_lean_deg = -50\nhorizon = "
    "roll.rear_lock_lean_deg: got -50; allowed: a finite number in [0, 89] deg")
  # The key LO of docs/danger.md, "Warnings" (adopted at the tenth look: the data file's value replaced):
  # a rear_lock_onset_lean_deg above its 89 deg range, and a negative one.
  moto_danger_thresholds_refused(cli_danger_thresholds_lock_onset_lean_refused
    "\nrear_lock_onset_lean_deg = 36.0 " "\nrear_lock_onset_lean_deg = 95 "
    "roll.rear_lock_onset_lean_deg: got 95; allowed: a finite number in [0, 89] deg")
  moto_danger_thresholds_refused(cli_danger_thresholds_lock_onset_lean_negative_refused
    "\nrear_lock_onset_lean_deg = 36.0 " "\nrear_lock_onset_lean_deg = -36 "
    "roll.rear_lock_onset_lean_deg: got -36; allowed: a finite number in [0, 89] deg")

  # The key LS of docs/danger.md, "Warnings" (adopted at the tenth look, with LO's key: the data file's value
  # replaced): a rear_lock_onset_imbalance_deg above its 60 deg range, one below -90 deg, and the key alone
  # (LO's line taken out of the data file: LS gates LO, alone it would be read and do nothing).
  moto_danger_thresholds_refused(cli_danger_thresholds_lock_onset_imbalance_refused
    "\nrear_lock_onset_imbalance_deg = 0.0 " "\nrear_lock_onset_imbalance_deg = 61 "
    "roll.rear_lock_onset_imbalance_deg: got 61; allowed: a finite number in [-90, 60] deg")
  moto_danger_thresholds_refused(cli_danger_thresholds_lock_onset_imbalance_low_refused
    "\nrear_lock_onset_imbalance_deg = 0.0 " "\nrear_lock_onset_imbalance_deg = -91 "
    "roll.rear_lock_onset_imbalance_deg: got -91; allowed: a finite number in [-90, 60] deg")
  moto_danger_thresholds_refused(cli_danger_thresholds_lock_onset_imbalance_alone_refused
    "\nrear_lock_onset_lean_deg = [^\n]*" ""
    "roll.rear_lock_onset_imbalance_deg: above -90 with roll.rear_lock_onset_lean_deg 0 or absent; allowed: with roll.rear_lock_onset_lean_deg above 0 (LO), or -90 or absent (off)")

  # The keys SC of docs/danger.md, "Warnings" (adopted at the ninth look: the data file's values replaced):
  # a slow_capsize_speed above its 30 m/s range, and a negative slow_capsize_latency.
  moto_danger_thresholds_refused(cli_danger_thresholds_slow_capsize_speed_refused
    "\nslow_capsize_speed = 6.7 " "\nslow_capsize_speed = 40 "
    "roll.slow_capsize_speed: got 40; allowed: a finite number in [0, 30] m/s")
  moto_danger_thresholds_refused(cli_danger_thresholds_slow_capsize_latency_refused
    "\nslow_capsize_latency = 0.25 " "\nslow_capsize_latency = -0.2 "
    "timing.slow_capsize_latency: got -0.2; allowed: a finite number in [0, 2] s")
  # SC's latency without its speed would be read and do nothing: refused, naming both keys (the speed's
  # line taken out of the data file).
  moto_danger_thresholds_refused(cli_danger_thresholds_slow_capsize_latency_alone_refused
    "\nslow_capsize_speed = [^\n]*" ""
    "timing.slow_capsize_latency: set without roll.slow_capsize_speed; allowed: with it (SC), or absent")
  # The key FL of docs/danger.md, "Warnings" (adopted at the tenth look: the data file's value replaced): a
  # fall_lean_follow above its range [0, 1] and a negative one (a fraction of the gyro's roll rate).
  moto_danger_thresholds_refused(cli_danger_thresholds_fall_lean_follow_refused
    "\nfall_lean_follow = 0.5 " "\nfall_lean_follow = 1.5 "
    "roll.fall_lean_follow: got 1.5; allowed: a finite number in [0, 1]")
  moto_danger_thresholds_refused(cli_danger_thresholds_fall_lean_follow_negative_refused
    "\nfall_lean_follow = 0.5 " "\nfall_lean_follow = -0.3 "
    "roll.fall_lean_follow: got -0.3; allowed: a finite number in [0, 1]")
  # The candidate key CL of docs/danger.md, "Warnings" (absent from the data file: inserted into [timing]): a
  # highside_hold above its 10 s range, and a negative one.
  moto_danger_thresholds_refused(cli_danger_thresholds_highside_hold_refused
    "\nrear_slide_min = " "\nhighside_hold = 10.5\nrear_slide_min = "
    "timing.highside_hold: got 10.5; allowed: a finite number in [0, 10] s")
  moto_danger_thresholds_refused(cli_danger_thresholds_highside_hold_negative_refused
    "\nrear_slide_min = " "\nhighside_hold = -0.5\nrear_slide_min = "
    "timing.highside_hold: got -0.5; allowed: a finite number in [0, 10] s")
  # Crown radii below the wheels' but with a load-weighted crown not below half the CoM height (the
  # monitor's steady-turn lean, docs/danger.md "Indicators"): exit 2 before any run, naming the file and keys.
  moto_cli_usage_error(cli_danger_kalman_crown_over_half_height
    ARGS "danger|--only|fall_capsize_10kph|--observers|ekf|--no-figures|--quiet|--kalman-weights|${CMAKE_CURRENT_SOURCE_DIR}/data/kalman_crown_over_half_height.toml|--out|${out}/crown_half_height"
    PREFIX "moto danger: ${CMAKE_CURRENT_SOURCE_DIR}/data/kalman_crown_over_half_height.toml: model.crown_radius_front / model.crown_radius_rear: DangerModel: the load-weighted crown radius 0.27"
    FORBID "--observers")
endif()
# A vehicle file with [geometry_from] (the GSX-R's measured quantities) gives the same report as
# gsxr1000.toml: mass, centre of mass, static loads, wheelbase, trail, tyre stiffnesses (lines
# 2-10; the header names the file, and the upright mass matrix moves in its 4th decimal because
# the shipped c, s are rounded: vehicle_geometry_test bounds that difference).
add_test(NAME cli_vehicle_derived
  COMMAND ${CMAKE_COMMAND} -DMOTO=$<TARGET_FILE:moto> -DSRC1=${veh} "-DREGEX1=\\[geometry\\]\n[^[]*"
          -DREPL_FILE1=${PROJECT_SOURCE_DIR}/tests/io/data/gsxr1000_geometry_from.toml -DIN1=${out}/gsxr1000_derived.toml
          "-DARGS=vehicle|--vehicle|@IN1@" -DEXPECT_RC=0 "-DSAME_AS=vehicle|--vehicle|${veh}" -DSKIP_LINES=1
          -DCOMPARE_LINES=9 ${cli_timeout} -P ${cli_run})
# A physically impossible vehicle: one line naming the file, the key, both numbers and the bound.
add_test(NAME cli_vehicle_inconsistent
  COMMAND ${CMAKE_COMMAND} -DMOTO=$<TARGET_FILE:moto> -DSRC1=${veh} "-DREGEX1=radius = 0.282" "-DREPL1=radius = 0.31"
          -DIN1=${out}/big_front_wheel.toml "-DARGS=vehicle|--vehicle|@IN1@" -DEXPECT_RC=2
          "-DPREFIX=moto vehicle: ${out}/big_front_wheel.toml: front_wheel.radius: front wheel radius 0.31 m but"
          "-DCONTAINS=refused beyond 0.01 m" ${cli_timeout} -P ${cli_run})
if(MOTO_WITH_SIMBODY)
  add_test(NAME cli_crosscheck_few_states WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}  # its default --scenario
    COMMAND ${CMAKE_COMMAND} -DMOTO=$<TARGET_FILE:moto> "-DARGS=crosscheck|--vehicle|${veh}|--states|3|--tyre-law|mfmc|--json"
            -DEXPECT_RC=0 -DJSON=1 "-DSTDOUT_REGEX=\"passed\": true" ${cli_timeout} -P ${cli_run})
  add_test(NAME cli_crosscheck_paper_profile
    COMMAND ${CMAKE_COMMAND} -DMOTO=$<TARGET_FILE:moto> "-DARGS=crosscheck|--vehicle|${veh}|--profile|paper" -DEXPECT_RC=2
            "-DPREFIX=moto crosscheck: " "-DCONTAINS=the Simbody plant models only corrected" ${cli_timeout} -P ${cli_run})
  # The realistic plant on a vehicle without [realistic]: refused, naming the vehicle file and the key.
  add_test(NAME cli_realistic_needs_companion
    COMMAND ${CMAKE_COMMAND} -DMOTO=$<TARGET_FILE:moto>
            -DSRC1=${veh} "-DREGEX1=\\[realistic\\][^[]*\\[geometry\\]" "-DREPL1=[geometry]" -DIN1=${out}/no_companion.toml
            -DSRC2=${PROJECT_SOURCE_DIR}/scenarios/lane_change_100kph.toml "-DREGEX2=vehicle = \"[^\"]*\"" "-DREPL2=vehicle = \"@IN1@\""
            -DIN2=${out}/no_companion_scenario.toml
            "-DARGS=simulate|--engine|realistic|--scenario|@IN2@|--out|${out}/no_companion_run/run" -DEXPECT_RC=2
            "-DPREFIX=moto simulate: ${out}/no_companion.toml: realistic.file: missing"
            -DABSENT=${out}/no_companion_run ${cli_timeout} -P ${cli_run})
  # The realistic plant on a vehicle with a crown radius (its tyres come from its companion file):
  # refused before any run, naming the vehicle file and the key; the --out directory is not left behind.
  add_test(NAME cli_realistic_vehicle_crown_refused
    COMMAND ${CMAKE_COMMAND} -DMOTO=$<TARGET_FILE:moto>
            -DSRC1=${veh} "-DREGEX1=radius = 0.282" "-DREPL1=crown_radius = 0.06\nradius = 0.282" -DIN1=${out}/crowned_realistic.toml
            -DSRC2=${PROJECT_SOURCE_DIR}/scenarios/lane_change_100kph.toml "-DREGEX2=vehicle = \"[^\"]*\"" "-DREPL2=vehicle = \"@IN1@\""
            -DIN2=${out}/crowned_realistic_scenario.toml
            "-DARGS=simulate|--engine|realistic|--scenario|@IN2@|--out|${out}/crowned_realistic_run" -DEXPECT_RC=2
            "-DPREFIX=moto simulate: ${out}/crowned_realistic.toml: front_wheel.crown_radius: 0.06 m; "
            -DABSENT=${out}/crowned_realistic_run ${cli_timeout} -P ${cli_run})
  # The matched plant on a vehicle file with round tyres (crowns 0.06 m front, 0.09 m rear, inserted
  # before each wheel's radius): the cross-check and the trajectory pass (docs/reference_sim.md "Round tyres").
  add_test(NAME cli_crosscheck_round_tyres WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}  # its default --scenario
    COMMAND ${CMAKE_COMMAND} -DMOTO=$<TARGET_FILE:moto>
            -DSRC1=${veh} "-DREGEX1=radius = 0.282" "-DREPL1=crown_radius = 0.06\nradius = 0.282" -DIN1=${out}/round_front.toml
            -DSRC2=${out}/round_front.toml "-DREGEX2=radius = 0.297" "-DREPL2=crown_radius = 0.09\nradius = 0.297"
            -DIN2=${out}/round_tyres.toml
            "-DARGS=crosscheck|--vehicle|@IN2@|--states|3|--json" -DEXPECT_RC=0 -DJSON=1
            "-DSTDOUT_REGEX=\"passed\": true" ${cli_timeout} -P ${cli_run})
endif()
# moto design --augmentation and moto estimate on the augmented gains JSON.
add_test(NAME cli_augmented_test
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_augmented_test.sh $<TARGET_FILE:moto> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/cli_augmented_test)
# moto design --augmentation with paper_aug.toml's rolling-resistance prior: in the numbers, and only
# for a vehicle file without f_r (docs/observer.md sec. 11.7).
add_test(NAME cli_augmentation_prior_test
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_augmentation_prior_test.sh $<TARGET_FILE:moto> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/cli_augmentation_prior_test)
# moto observability --augmentation: the augmented pair's report, text and JSON (docs/observer.md sec. 4, 11).
add_test(NAME cli_observability_augmented_test
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_observability_augmented_test.sh $<TARGET_FILE:moto> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/cli_observability_augmented_test)
# moto modes: --speeds-kph, several --vehicle, the PNG and SVG plot (docs/modes.md).
add_test(NAME cli_modes_test
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_modes_test.sh $<TARGET_FILE:moto> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/cli_modes_test)
# moto estimate on real-log shapes (schedule, unmeasured inputs, units, resampling, vehicle hash,
# --truth) and moto simulate --sensors; the round trip against the paper suite's imu setting.
add_test(NAME cli_estimate_test
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_estimate_test.sh $<TARGET_FILE:moto> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/cli_estimate_test)
# moto estimate --standstill on moto_make_example_log's noisy log and standstill record (docs/observer.md
# sec. 11.9): the lean error it removes, the report, byte-identical without it, the refusals.
if(TARGET moto_make_example_log)
  add_test(NAME cli_estimate_standstill_test
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_estimate_standstill_test.sh $<TARGET_FILE:moto> ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/cli_estimate_standstill_test $<TARGET_FILE:moto_make_example_log>)
endif()
add_test(NAME cli_estimate_roundtrip_test
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_estimate_roundtrip_test.sh $<TARGET_FILE:moto> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/cli_estimate_roundtrip_test)
# Monte-Carlo campaigns (bridge/campaign): draws, statistics, runner, merge.
moto_add_test(NAME campaign_sampling_test SOURCES campaign_sampling_test.cpp LIBS moto::campaign)
moto_add_test(NAME campaign_run_test SOURCES campaign_run_test.cpp LIBS moto::campaign)
moto_add_test(NAME campaign_perturb_test SOURCES campaign_perturb_test.cpp LIBS moto::campaign)
# The suite's settings table in campaigns (it is internal to moto::suite: bridge/suite/src).
moto_add_test(NAME campaign_settings_test SOURCES campaign_settings_test.cpp LIBS moto::campaign moto::suite)
target_include_directories(campaign_settings_test PRIVATE ${PROJECT_SOURCE_DIR}/bridge/suite/src)
# imu+aug's standstill calibration with a drawn gyro_noise: the drawn set for the samples, the design's
# for the prior (docs/observer.md sec. 11.9).
moto_add_test(NAME campaign_calibration_test SOURCES campaign_calibration_test.cpp LIBS moto::campaign)
if(MOTO_WITH_SIMBODY)  # danger scoring needs the realistic plant
  moto_add_test(NAME campaign_danger_test SOURCES campaign_danger_test.cpp LIBS moto::campaign)
endif()
# moto campaign run as concurrent shard processes into one directory, and kill -9 then resume:
# both must give the unsharded run's draw files and report byte for byte.
add_test(NAME campaign_cli_test
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/campaign_cli_test.sh $<TARGET_FILE:moto>
          ${CMAKE_CURRENT_SOURCE_DIR}/data/tiny_campaign.toml ${CMAKE_CURRENT_BINARY_DIR}/campaign_cli_test)
# A refused campaign file: exit 2, one line naming the file and the key (docs/campaigns.md).
moto_cli_usage_error(cli_campaign_refused
  ARGS "campaign|run|${CMAKE_CURRENT_SOURCE_DIR}/data/bad_campaign.toml|--out|${CMAKE_CURRENT_BINARY_DIR}/bad_campaign_out"
  PREFIX "moto campaign: ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_campaign.toml: parameters.rolling_resistance.apply: plant 'jourdain' does not apply")
# A setting the suite's table does not know: exit 2, one line naming the file and the key.
moto_cli_usage_error(cli_campaign_bad_setting
  ARGS "campaign|run|${CMAKE_CURRENT_SOURCE_DIR}/data/bad_setting_campaign.toml|--out|${CMAKE_CURRENT_BINARY_DIR}/bad_setting_out"
  PREFIX "moto campaign: ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_setting_campaign.toml: campaign.settings: 'ekff' is not a setting of the suite")
if(MOTO_WITH_SIMBODY)  # moto crosscheck exists only with the Simbody plant
  # Scenario runs: the integrator choice (RunOptions::integrator) is the jourdain plant's only.
  foreach(engine matched realistic)
    moto_cli_usage_error(cli_simulate_integrator_refused_${engine}
      ARGS "simulate|--scenario|${PROJECT_SOURCE_DIR}/scenarios/straight_80kph.toml|--engine|${engine}|--integrator|rosenbrock|--out|${out}/integrator_refused_${engine}"
      PREFIX "moto simulate: --integrator rosenbrock: "
      CONTAINS "--engine jourdain")
  endforeach()
  moto_cli_usage_error(cli_usage_error_crosscheck_directory
    ARGS "crosscheck|--vehicle|${data}"
    PREFIX "moto crosscheck: --vehicle: ")
endif()
# All or nothing (moto/io/atomic_file.hpp, StagedFiles): the header cannot be written (its
# directory does not exist), so the gains JSON staged before it must not appear either.
add_test(NAME cli_design_header_fails_leaves_nothing
  COMMAND ${CMAKE_COMMAND} -DMOTO=$<TARGET_FILE:moto>
          "-DARGS=design|--vehicle|${veh}|--speed-kph|80|--sensors|${imu}|--out|${out}/aon_gain.json|--header|${out}/no_such_dir/gain.h"
          "-DPREFIX=moto design: " "-DFILES=${out}/aon_gain.json|${out}/no_such_dir/gain.h"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_all_or_nothing.cmake)
# Bounded runs (estimator/simulate.hpp budgets): the three extreme cases end within 10 s with a
# result or a clear refusal (a stiff steering damper, a huge steering step, a tiny wheel radius).
foreach(case
    "stiff_damper|K_delta = [0-9.]+|K_delta = 1e9|--duration|1|--steer-torque-step|2"
    "huge_steer_step|K_delta = [0-9.]+|K_delta = 12.6738|--duration|1|--steer-torque-step|1e9"
    "tiny_wheel_radius|radius = [0-9.]+|radius = 1e-6|--duration|1|--steer-torque-step|2")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 regex)
  list(GET parts 2 replacement)
  list(SUBLIST parts 3 -1 extra)
  string(REPLACE ";" "|" extra "${extra}")
  add_test(NAME cli_bounded_run_${name}
    COMMAND ${CMAKE_COMMAND} -DMOTO=$<TARGET_FILE:moto> -DSRC=${veh} "-DKEY_REGEX=${regex}" "-DREPLACEMENT=${replacement}"
            -DVEHICLE_OUT=${out}/bounded_${name}.toml -DOUT=${out}/bounded_${name}.csv -DMAX_SECONDS=${bounded_10}
            "-DARGS=simulate|--engine|jourdain|--vehicle|@VEHICLE@|--speed-kph|80|--out|${out}/bounded_${name}.csv|${extra}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_bounded_run.cmake)
endforeach()
# Nothing wrong accepted: a 1e308 log cell is finite input, but it overflows the estimate; the
# non-finite result is refused with the first bad row and column, and no estimate is written.
add_test(NAME cli_estimate_overflow_refused
  COMMAND ${CMAKE_COMMAND} -DMOTO=$<TARGET_FILE:moto> -DSRC=${log} "-DKEY_REGEX=\n0.005[0-9]*,[^,]+," "-DREPLACEMENT=\n0.005,1e308,"
          -DVEHICLE_OUT=${out}/overflow_log.csv -DOUT=${out}/overflow_est.csv -DMAX_SECONDS=${bounded_30} -DEXPECT_RC=2
          "-DARGS=estimate|--vehicle|${veh}|--observer|${gain}|--log|@VEHICLE@|--out|${out}/overflow_est.csv"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_bounded_run.cmake)
# A scenario file sets its own model, rate and tolerances: the open-loop options are refused on a
# --scenario run (exit 2, one line naming the option), as is --seed without --noise.
foreach(opt profile|paper tol|1e-9 rate-hz|100)
  string(REPLACE "|" ";" _o "${opt}")
  list(GET _o 0 _name)
  moto_cli_usage_error(cli_simulate_scenario_refuses_${_name}
    ARGS "simulate|--scenario|${PROJECT_SOURCE_DIR}/scenarios/straight_80kph.toml|--engine|jourdain|--${opt}|--out|${out}/scenario_refuses_${_name}"
    PREFIX "moto simulate: --${_name}: an open-loop option")
endforeach()
moto_cli_usage_error(cli_simulate_seed_needs_noise
  ARGS "simulate|--scenario|${PROJECT_SOURCE_DIR}/scenarios/straight_80kph.toml|--engine|jourdain|--sensors|${PROJECT_SOURCE_DIR}/data/sensors/imu.toml|--seed|7|--out|${out}/seed_needs_noise"
  PREFIX "moto simulate: --seed: seeds the noise of --noise")
# A scenario run on the jourdain plant with the stiff integrator: exit 0 (the integrators'
# agreement: jourdain_plant_options_test).
add_test(NAME cli_simulate_scenario_rosenbrock
  COMMAND moto simulate --scenario ${PROJECT_SOURCE_DIR}/scenarios/straight_80kph.toml --engine jourdain
          --integrator rosenbrock --out ${out}/scenario_rosenbrock)
# Stiff integrator (estimator/src/simulate_rosenbrock.cpp): the stiff damper that the default
# refuses (its message names the remedy) runs to the end with --integrator rosenbrock, exit 0.
add_test(NAME cli_stiff_damper_refusal_names_rosenbrock
  COMMAND ${CMAKE_COMMAND} -DMOTO=$<TARGET_FILE:moto> -DSRC=${veh} "-DKEY_REGEX=K_delta = [0-9.]+" "-DREPLACEMENT=K_delta = 1e9"
          -DVEHICLE_OUT=${out}/stiff_refused.toml -DOUT=${out}/stiff_refused.csv -DMAX_SECONDS=${bounded_10} -DEXPECT_RC=2
          "-DEXPECT_STDERR=stiff at t = .*--integrator rosenbrock"
          "-DARGS=simulate|--vehicle|@VEHICLE@|--speed-kph|80|--duration|1|--steer-torque-step|2|--out|${out}/stiff_refused.csv"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_bounded_run.cmake)
add_test(NAME cli_stiff_damper_rosenbrock
  COMMAND ${CMAKE_COMMAND} -DMOTO=$<TARGET_FILE:moto> -DSRC=${veh} "-DKEY_REGEX=K_delta = [0-9.]+" "-DREPLACEMENT=K_delta = 1e9"
          -DVEHICLE_OUT=${out}/stiff_rosenbrock.toml -DOUT=${out}/stiff_rosenbrock.csv -DMAX_SECONDS=${bounded_10} -DEXPECT_RC=0
          "-DEXPECT_STDERR=moto simulate: completed, 101 samples"
          "-DARGS=simulate|--vehicle|@VEHICLE@|--speed-kph|80|--duration|1|--steer-torque-step|2|--integrator|rosenbrock|--out|${out}/stiff_rosenbrock.csv"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_bounded_run.cmake)
# Unclear messages of the audit (docs/reliability.md, "Messages"): a JSON number beyond the double
# range in a gains file is one line naming the file, exit 2 (not the JSON library's message).
add_test(NAME cli_estimate_gain_number_overflow
  COMMAND ${CMAKE_COMMAND} -DMOTO=$<TARGET_FILE:moto> -DSRC=${gain} "-DKEY_REGEX=\"riccati_residual\": [^,\n]+"
          "-DREPLACEMENT=\"riccati_residual\": 1e400" -DVEHICLE_OUT=${out}/overflow_gain.json -DOUT=${out}/overflow_gain_est.csv
          -DMAX_SECONDS=${bounded_30} -DEXPECT_RC=2 "-DEXPECT_STDERR=moto estimate: [^\n]*overflow_gain.json[^\n]*JSON number out of range"
          "-DARGS=estimate|--vehicle|${veh}|--observer|@VEHICLE@|--log|${log}|--out|${out}/overflow_gain_est.csv"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_bounded_run.cmake)
# An option the user gave, not the internal function that checked it: `--horizon`, never
# `analyze_observability`.
moto_cli_usage_error(cli_usage_error_observability_horizon
  ARGS "observability|--vehicle|${veh}|--speed-kph|80|--sensors|${imu}|--horizon|-1"
  PREFIX "moto observability: "
  CONTAINS "--horizon"
  FORBID "analyze_observability")
# A path the file system refuses (an output directory under a regular file): the path and the
# system's reason, without the library's "filesystem error:" wording (OutputDirectory::create).
moto_cli_usage_error(cli_usage_error_campaign_out_under_a_file
  ARGS "campaign|run|${CMAKE_CURRENT_SOURCE_DIR}/data/tiny_campaign.toml|--out|${veh}/x"
  PREFIX "moto campaign: --out: ${veh}/x: cannot create the output directory (${veh}: not a directory)"
  FORBID "filesystem")
# moto paper's input files (bridge/cli/suite_options.cpp): a non-default --imu-augmentation reaches
# imu+aug and metrics.json / --json record which file each setting used.
add_test(NAME cli_paper_inputs WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}  # the other inputs: the suite's defaults
  COMMAND ${CMAKE_COMMAND} -DMOTO=$<TARGET_FILE:moto> -DOUT=${out}/paper_inputs
          -DAUG=${PROJECT_SOURCE_DIR}/data/augmentation/imu_aug_adaptive.toml ${cli_timeout}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_paper_inputs.cmake)
add_test(NAME cli_paper_report_text WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}  # report.md describes the loaded augmentation
  COMMAND ${CMAKE_COMMAND} -DMOTO=$<TARGET_FILE:moto> -DOUT=${out}/paper_report_text
          -DAUG=data/augmentation/exploratory/imu_aug_adaptive_wy_fz.toml
          -DPAPER_AUG=tests/bridge/data/paper_aug_yaw_bias.toml ${cli_timeout}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_paper_report_text.cmake)
# A refused command leaves no --out directory (bridge/cli/output_directory.hpp, README "The CLI"):
# per command family a refusal (a missing or bad input file, a bad option value), once with --out a
# fresh path two levels deep (nothing may be left: ABSENT) and once with --out the user's
# directory holding one file (left exactly as it was: USER_DIR). @OUT@ stands for the --out path.
set(bad_aug ${out}/bad_imu_aug.toml)  # imu_aug.toml with a disturbance kind the loader does not know
set(no_file ${out}/no_such_input.toml)
set(out_cases
    "paper_missing_augmentation|paper|--imu-augmentation|${no_file}|--out|@OUT@|moto paper: --imu-augmentation: ${no_file}: not found"
    "paper_bad_augmentation|paper|--imu-augmentation|@IN1@|--out|@OUT@|moto paper: --imu-augmentation: ${bad_aug}: disturbance"
    # metrics.json records the path as given: one that is not UTF-8 is refused up front
    "paper_non_utf8_path|paper|--imu-augmentation|@IN1@|--out|@OUT@|moto paper: --imu-augmentation: \"${out}/aug_"
    # ... and so is an --out that is not UTF-8 (the --json summary records it), by OutputDirectory
    "paper_non_utf8_out|paper|--json|--quiet|--out|@OUT@/sub@E9@|moto paper: --out: \"${out}/paper_non_utf8_out_"
    "simulate_non_utf8_out|simulate|--scenario|${PROJECT_SOURCE_DIR}/scenarios/straight_80kph.toml|--json|--out|@OUT@/sub@E9@|moto simulate: --out: \"${out}/simulate_non_utf8_out_"
    "paper_bad_plant|paper|--plant|bogus|--out|@OUT@|moto paper: --plant bogus: "
    # the filters' bias model refuses what they do not run (suite::load_kalman_bias_augmentation)
    "paper_kalman_adaptive_augmentation|paper|--kalman-bias-augmentation|${PROJECT_SOURCE_DIR}/data/augmentation/imu_aug_adaptive.toml|--out|@OUT@|moto paper: --kalman-bias-augmentation: ${PROJECT_SOURCE_DIR}/data/augmentation/imu_aug_adaptive.toml: adaptation: the Kalman filters"
    "observers_missing_weights|observers|--kalman-weights|${no_file}|--out|@OUT@|moto observers: --kalman-weights: ${no_file}: not found"
    "simulate_missing_sensors|simulate|--scenario|${PROJECT_SOURCE_DIR}/scenarios/straight_80kph.toml|--sensors|${no_file}|--out|@OUT@|moto simulate: ${no_file}: "
    "campaign_run_bad_file|campaign|run|${CMAKE_CURRENT_SOURCE_DIR}/data/bad_campaign.toml|--out|@OUT@|moto campaign: ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_campaign.toml: "
    "campaign_report_no_results|campaign|report|${out}/no_such_results|--out|@OUT@|moto campaign: ${out}/no_such_results/campaign.json: missing")
if(MOTO_WITH_SIMBODY)
  list(APPEND out_cases "danger_bad_observer|danger|--only|fall_capsize_10kph|--observers|bogus|--out|@OUT@|moto danger: --observers: bogus: "
       # The realistic plant refuses the scenario's vehicle (its [realistic] companion file does not
       # exist): refused with the other inputs, before any job or directory.
       "paper_job_refused|paper|--scenarios|${out}/job_refused_scenarios|--plant|realistic|--no-figures|--quiet|--out|@OUT@|moto paper: ${out}/no_companion_paper.toml: realistic.file: "
       "danger_job_refused|danger|--scenarios|${out}/danger_job_refused_scenarios|--only|fall_capsize_10kph|--no-figures|--quiet|--out|@OUT@|moto danger: ${out}/no_companion_danger.toml: realistic.file: ")
endif()
set(inputs_paper_bad_augmentation -DSRC1=${PROJECT_SOURCE_DIR}/data/augmentation/imu_aug.toml "-DREGEX1=gyro_bias_x"
    "-DREPL1=gyro_bias_q" -DIN1=${bad_aug})
set(inputs_paper_non_utf8_path -DSRC1=${PROJECT_SOURCE_DIR}/data/augmentation/imu_aug.toml "-DREGEX1=gyro_bias_x" "-DREPL1=gyro_bias_x"
    -DIN1=${out}/aug_@E9@.toml)
set(inputs_paper_job_refused -DSRC1=${veh} "-DREGEX1=file = \"gsxr1000_realistic.toml\"" "-DREPL1=file = \"no_such_realistic.toml\""
    -DIN1=${out}/no_companion_paper.toml -DSRC2=${PROJECT_SOURCE_DIR}/scenarios/paper/straight_50kph.toml
    "-DREGEX2=vehicle = \"[^\"]*\"" "-DREPL2=vehicle = \"@IN1@\"" -DIN2=${out}/job_refused_scenarios/straight_50kph.toml)
set(inputs_danger_job_refused -DSRC1=${veh} "-DREGEX1=file = \"gsxr1000_realistic.toml\"" "-DREPL1=file = \"no_such_realistic.toml\""
    -DIN1=${out}/no_companion_danger.toml -DSRC2=${PROJECT_SOURCE_DIR}/scenarios/danger/fall_capsize_10kph.toml
    "-DREGEX2=vehicle = \"[^\"]*\"" "-DREPL2=vehicle = \"@IN1@\"" -DIN2=${out}/danger_job_refused_scenarios/fall_capsize_10kph.toml)
foreach(case IN LISTS out_cases)
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts -1 prefix)
  list(SUBLIST parts 1 -1 rest)
  list(REMOVE_AT rest -1)
  string(REPLACE ";" "|" args "${rest}")
  string(REPLACE "@OUT@" "${out}/${name}_fresh/out" args_fresh "${args}")
  string(REPLACE "@OUT@" "${out}/${name}_user" args_user "${args}")
  foreach(kind fresh user)
    if(kind STREQUAL "fresh")
      set(check "-DABSENT=${out}/${name}_fresh")
      set(test_name cli_${name}_leaves_no_out)
    else()
      set(check "-DUSER_DIR=${out}/${name}_user")
      set(test_name cli_${name}_keeps_user_dir)
    endif()
    add_test(NAME ${test_name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}  # the suites' default inputs
      COMMAND ${CMAKE_COMMAND} -DMOTO=$<TARGET_FILE:moto> "-DARGS=${args_${kind}}" -DEXPECT_RC=2 "-DPREFIX=${prefix}" ${check}
              ${inputs_${name}} ${cli_timeout} -P ${cli_run})
  endforeach()
endforeach()
# A failure after the runs began (README "The CLI", Output directories): the user's --out holds a
# regular file where a run wants its directory, so that run fails after the directory was made and
# after an earlier run (paper, observers: --jobs 1, the blocked scenario second) wrote its results;
# what was written stays, the stale report.md (and danger's summary.json) planted beside it is
# gone, and one stderr line names the directory holding the partial results (a helper that did
# nothing prints no such line). Fields: name, the command's arguments, the blocker, the path kept.
set(partial_cases
    "paper|paper|--only|straight_50kph,straight_80kph|--plant|jourdain|--jobs|1|--no-figures|--quiet|straight_80kph|straight_50kph/jourdain|moto paper: straight_80kph on jourdain: "
    "observers|observers|--only|straight_50kph,straight_80kph|--plant|jourdain|--jobs|1|--no-figures|--quiet|straight_80kph|straight_50kph/jourdain|moto observers: straight_80kph on jourdain: ")
if(MOTO_WITH_SIMBODY)
  list(APPEND partial_cases "danger|danger|--only|fall_capsize_10kph|--no-figures|--quiet|fall_capsize_10kph|.|moto danger: fall_capsize_10kph: ")
endif()
foreach(case IN LISTS partial_cases)
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 command)
  list(GET parts -1 prefix)
  list(GET parts -2 kept)
  list(GET parts -3 blocker)
  list(SUBLIST parts 1 -1 rest)
  list(REMOVE_AT rest -1 -2 -3)
  string(REPLACE ";" "|" args "${rest}")
  set(dir ${out}/${name}_partial)
  set(stale report.md)
  if(command STREQUAL "danger")
    set(stale "report.md|summary.json")
  endif()
  add_test(NAME cli_${name}_keeps_partial WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    COMMAND ${CMAKE_COMMAND} -DMOTO=$<TARGET_FILE:moto> "-DARGS=${args}|--out|${dir}" -DEXPECT_RC=2 "-DPREFIX=${prefix}"
            -DUSER_DIR=${dir} -DBLOCKER=${blocker} "-DSTALE=${stale}" -DKEPT=${dir}/${kept}
            "-DPARTIAL_NOTE=moto ${command}: --out ${dir}: partial results of the failed run kept (no report)"
            ${cli_timeout} -P ${cli_run})
endforeach()
if(MOTO_WITH_SIMBODY)
  # The augmented settings' Musts (about 14 runs of 15 s scenarios on the realistic and matched plants).
  moto_add_test(NAME aug_suite_test SOURCES aug_suite_test.cpp LIBS moto::suite nlohmann_json::nlohmann_json)
endif()
# The developer tool moto_adaptation_tuning (tools/adaptation_tuning, built with MOTO_BUILD_TOOLS):
# a directory given for an input file is refused before any run, one line naming the option and
# the path, exit 2 (a directory opens as an ifstream, so the former check passed it and the run
# threw later). The judges of sec. 11.5 and 11.6 (docs/observer.md) are closed, since neither
# selection found an admissible point: --judge and --judge2 refuse before reading anything, so the
# held-out variants F, G, H stay unseen. An OUT_DIR that cannot be created (an existing file) is
# refused in one line, exit 2 (it used to abort on create_directories' exception). Every case passes
# an OUT_DIR that cannot be created (under a file) and a 10 s timeout, so a regressed check aborts
# before any run instead of running tuning variants inside ctest.
if(TARGET moto_adaptation_tuning)
  # One refusal case: the tool run with ARGS ('|'-separated) must print one line starting PREFIX, exit 2.
  function(moto_tool_refusal name args prefix)
    moto_cli_usage_error(tool_adaptation_tuning_${name}
      PROGRAM moto_adaptation_tuning
      ARGS "${args}"
      PREFIX "${prefix}")
    set_tests_properties(tool_adaptation_tuning_${name} PROPERTIES TIMEOUT ${tool_seconds})
  endfunction()
  set(_tool_out "${PROJECT_SOURCE_DIR}/README.md/x")
  set(_wy_fz "${PROJECT_SOURCE_DIR}/data/augmentation/exploratory/imu_aug_adaptive_wy_fz.toml")
  foreach(opt states select select2)
    moto_tool_refusal(${opt}_directory "${_tool_out}|--${opt}|${PROJECT_SOURCE_DIR}/data"
      "moto_adaptation_tuning: --${opt}: '${PROJECT_SOURCE_DIR}/data' is not a readable file")
    # FILE without the w_y, f_z states (imu_aug.toml) is refused after it is parsed, before any run; the
    # judges, once opened, run the same check before F's bias draw (adaptation_tuning.cpp, wy_fz_file).
    moto_tool_refusal(${opt}_without_wy_fz "${_tool_out}|--${opt}|${PROJECT_SOURCE_DIR}/data/augmentation/imu_aug.toml"
      "moto_adaptation_tuning: --${opt}: '${PROJECT_SOURCE_DIR}/data/augmentation/imu_aug.toml': [[disturbance]] kind: needs both")
  endforeach()
  foreach(opt judge judge2)
    moto_tool_refusal(${opt}_closed "${_tool_out}|--${opt}|${_wy_fz}|1e-6"
      "moto_adaptation_tuning: --${opt}: no point of its grid was admissible on A..E")
  endforeach()
  moto_tool_refusal(out_is_a_file "${PROJECT_SOURCE_DIR}/README.md|--select2|${_wy_fz}"
    "moto_adaptation_tuning: OUT_DIR '${PROJECT_SOURCE_DIR}/README.md': cannot be created")
endif()
# The exploratory tools of docs/observer.md sec. 11.8 and 11.9 (built with MOTO_BUILD_TOOLS): bad input is
# one line naming the file or argument and what is allowed, exit 2, before any design or run (their
# analyses are not part of ctest). OUT_DIR under a file cannot be created, so a regressed check fails
# at once instead of running the suite inside ctest.
if(TARGET moto_lateral_modes)
  moto_cli_usage_error(tool_lateral_modes_missing_weights
    PROGRAM moto_lateral_modes ARGS "${PROJECT_SOURCE_DIR}/no_such_weights.toml"
    PREFIX "moto_lateral_modes: ${PROJECT_SOURCE_DIR}/no_such_weights.toml: ")
  moto_cli_usage_error(tool_lateral_modes_two_arguments
    PROGRAM moto_lateral_modes ARGS "a.toml|b.toml" PREFIX "moto_lateral_modes: at most one argument")
  set_tests_properties(tool_lateral_modes_missing_weights tool_lateral_modes_two_arguments PROPERTIES TIMEOUT ${tool_seconds})
endif()
if(TARGET moto_standstill_compare)
  foreach(case
      "jobs_not_a_number|${PROJECT_SOURCE_DIR}/README.md/x|suite|abc|moto_standstill_compare: JOBS 'abc': "
      "jobs_zero|${PROJECT_SOURCE_DIR}/README.md/x|suite|0|moto_standstill_compare: JOBS '0': "
      "jobs_trailing|${PROJECT_SOURCE_DIR}/README.md/x|variants|2x|moto_standstill_compare: JOBS '2x': "
      "unknown_mode|${PROJECT_SOURCE_DIR}/README.md/x|all|moto_standstill_compare: usage: "
      "out_is_under_a_file|${PROJECT_SOURCE_DIR}/README.md/x|suite|1|moto_standstill_compare: OUT_DIR '${PROJECT_SOURCE_DIR}/README.md/x': cannot be created")
    string(REPLACE "|" ";" parts "${case}")
    list(POP_FRONT parts name)
    list(POP_BACK parts prefix)
    string(REPLACE ";" "|" args "${parts}")
    moto_cli_usage_error(tool_standstill_compare_${name} PROGRAM moto_standstill_compare ARGS "${args}" PREFIX "${prefix}")
    set_tests_properties(tool_standstill_compare_${name} PROPERTIES TIMEOUT ${tool_seconds})
  endforeach()
endif()
# The standstill gyro calibration (docs/observer.md sec. 11.9): closed form, its stream, the observer's
# start, and two Jourdain-plant straights through the suite (no Simbody).
moto_add_test(NAME standstill_calibration_test SOURCES standstill_calibration_test.cpp LIBS moto::suite moto::estimator_io)
# What is left of imu+aug's static lean error after the standstill calibration (docs/observer.md sec. 11.10):
# the time-varying filter's linear static response against Jourdain-plant straights through the suite (no
# Simbody), one input at a time, and the accel_bias_y weight's requirement.
moto_add_test(NAME lean_remainder_test SOURCES lean_remainder_test.cpp LIBS moto::suite moto::estimator_io)
# Rule E's expected error (docs/observer.md sec. 11.11): the bias inputs of moto_lean_remainder's prediction
# (tools/lean_remainder/bias_inputs.hpp) and the RMS over draws, hand-computed and in closed form.
moto_add_test(NAME lean_expected_test SOURCES lean_expected_test.cpp LIBS moto::estimator_io)

# moto estimate --standstill's record (docs/observer.md sec. 11.9): the suite's calibration, every refusal.
moto_add_test(NAME standstill_record_test SOURCES standstill_record_test.cpp LIBS moto::bridge moto::estimator_io)
