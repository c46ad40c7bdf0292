# Tests of the bridge (rider, runs, core, suite) and CLI
moto_add_test(NAME metrics_test SOURCES metrics_test.cpp LIBS moto::bridge)
moto_add_test(NAME sensor_noise_test SOURCES sensor_noise_test.cpp LIBS moto::bridge)
moto_add_test(NAME estimation_run_test SOURCES estimation_run_test.cpp LIBS moto::bridge)
moto_add_test(NAME rider_test SOURCES rider_test.cpp LIBS moto::rider moto::runs)
moto_add_test(NAME scenario_test SOURCES scenario_test.cpp LIBS moto::rider)
moto_add_test(NAME truth_log_test SOURCES truth_log_test.cpp LIBS moto::runs)
moto_add_test(NAME run_record_test SOURCES run_record_test.cpp LIBS moto::runs)
if(MOTO_WITH_SIMBODY)
  moto_add_test(NAME runs_test SOURCES runs_test.cpp LIBS moto::runs)
  moto_add_test(NAME danger_road_friction_test SOURCES danger_road_friction_test.cpp LIBS moto::runs moto::estimator_io)
  moto_add_test(NAME danger_scenarios_test SOURCES danger_scenarios_test.cpp LIBS moto::danger_bench moto::estimator_io)
  moto_add_test(NAME danger_bench_test SOURCES danger_bench_test.cpp LIBS moto::danger_bench nlohmann_json::nlohmann_json)
endif()
moto_add_test(NAME kalman_plant_consistency_test SOURCES kalman_plant_consistency_test.cpp LIBS moto::bridge moto::estimator_io)
moto_add_test(NAME offline_estimate_test SOURCES offline_estimate_test.cpp LIBS moto::bridge moto::estimator_io)
moto_add_test(NAME paper_suite_test SOURCES paper_suite_test.cpp LIBS moto::suite nlohmann_json::nlohmann_json)
# CLI usage errors (bridge/cli/main.cpp): exit code 2 and one line "moto <command>: <option>: <message>".
foreach(case
    "unknown_option|simulate|--out|unused.csv|--bogus|moto simulate: --bogus: "
    "out_of_range|simulate|--speed-kph|5|moto simulate: --speed-kph: "
    "not_a_number|simulate|--speed-kph|abc|moto simulate: --speed-kph: "
    "missing_required|modes|moto modes: --vehicle: ")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(LENGTH parts n)
  math(EXPR last "${n} - 1")
  math(EXPR nargs "${n} - 2")
  list(GET parts ${last} prefix)
  list(SUBLIST parts 1 ${nargs} args)
  string(REPLACE ";" "|" args "${args}")
  add_test(NAME cli_usage_error_${name}
    COMMAND ${CMAKE_COMMAND} -DMOTO=$<TARGET_FILE:moto> "-DARGS=${args}" "-DPREFIX=${prefix}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_usage_error.cmake)
endforeach()
# moto --version: "moto <project version>" on stdout, exit 0.
add_test(NAME cli_version
  COMMAND ${CMAKE_COMMAND} -DMOTO=$<TARGET_FILE:moto> -DEXPECTED=moto\ ${PROJECT_VERSION}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_version.cmake)
# Monte-Carlo campaigns (bridge/campaign): draws, statistics, runner, merge.
moto_add_test(NAME campaign_sampling_test SOURCES campaign_sampling_test.cpp LIBS moto::campaign)
moto_add_test(NAME campaign_run_test SOURCES campaign_run_test.cpp LIBS moto::campaign)
moto_add_test(NAME campaign_perturb_test SOURCES campaign_perturb_test.cpp LIBS moto::campaign)
# moto campaign run as concurrent shard processes into one directory, and kill -9 then resume:
# both must give the unsharded run's draw files and report byte for byte.
add_test(NAME campaign_cli_test
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/campaign_cli_test.sh $<TARGET_FILE:moto>
          ${CMAKE_CURRENT_SOURCE_DIR}/data/tiny_campaign.toml ${CMAKE_CURRENT_BINARY_DIR}/campaign_cli_test)
# A refused campaign file: exit 2, one line naming the file and the key (docs/campaigns.md).
add_test(NAME cli_campaign_refused
  COMMAND ${CMAKE_COMMAND} -DMOTO=$<TARGET_FILE:moto>
          "-DARGS=campaign|run|${CMAKE_CURRENT_SOURCE_DIR}/data/bad_campaign.toml|--out|${CMAKE_CURRENT_BINARY_DIR}/bad_campaign_out"
          "-DPREFIX=moto: error: ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_campaign.toml: parameters.rolling_resistance.apply: plant 'jourdain' does not apply"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_usage_error.cmake)
if(MOTO_WITH_SIMBODY)
  # The augmented settings' Musts on the realistic plant (one 15 s scenario).
  moto_add_test(NAME aug_suite_test SOURCES aug_suite_test.cpp LIBS moto::suite)
endif()
