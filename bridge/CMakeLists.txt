# Layers (docs/architecture.md): rider <- runs <- core (moto::bridge) <- suite <- cli.
add_subdirectory(rider)
add_subdirectory(runs)
add_subdirectory(core)
add_subdirectory(suite)
add_subdirectory(campaign)
if(MOTO_WITH_SIMBODY)
  add_subdirectory(danger)  # the danger benchmark needs the realistic plant
endif()
# The CLI's error contract (exit codes 0 / 2 / 3, one line; a refused command leaves no output
# directory), a library of its own so that the ctests cli_error_contract_test and
# cli_output_directory_test (tests/bridge) run it without the commands.
add_library(moto_cli_errors STATIC cli/error_contract.cpp cli/output_directory.cpp)
add_library(moto::cli_errors ALIAS moto_cli_errors)
target_include_directories(moto_cli_errors PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(moto_cli_errors PUBLIC CLI11::CLI11 PRIVATE moto::estimator_io nlohmann_json::nlohmann_json moto::warnings)  # InputError; the UTF-8 check
# moto CLI: one file per command under cli/, registered in main.cpp.
add_executable(moto
  cli/main.cpp
  cli/cmd_vehicle.cpp
  cli/cmd_simulate.cpp
  cli/cmd_equilibrium.cpp
  cli/cmd_observability.cpp
  cli/cmd_design.cpp
  cli/cmd_modes.cpp
  cli/modes_plot.cpp
  cli/cmd_estimate.cpp
  cli/cmd_observers.cpp
  cli/cmd_paper.cpp
  cli/cmd_campaign.cpp
  cli/output.cpp
  cli/suite_options.cpp
  cli/model_options.cpp
)
target_include_directories(moto PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_compile_definitions(moto PRIVATE MOTO_VERSION="${PROJECT_VERSION}")  # moto --version
target_link_libraries(moto PRIVATE moto::cli_errors moto::estimator moto::estimator_io moto::rider moto::runs moto::bridge moto::suite moto::campaign
  CLI11::CLI11 nlohmann_json::nlohmann_json moto::warnings)
if(MOTO_WITH_SIMBODY)
  # The Simbody-backed command crosscheck; MOTO_HAVE_SIMBODY and -UNDEBUG come with moto::runs.
  target_sources(moto PRIVATE cli/cmd_crosscheck.cpp cli/cmd_danger.cpp)
  target_link_libraries(moto PRIVATE moto::danger_bench)
endif()
