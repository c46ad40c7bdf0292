add_subdirectory(rider)
add_subdirectory(core)
if(MOTO_WITH_SIMBODY)
  add_subdirectory(engines)
endif()
add_subdirectory(suite)
# moto CLI: one file per command under cli/, registered in main.cpp.
add_executable(moto
  cli/main.cpp
  cli/cmd_vehicle.cpp
  cli/cmd_simulate.cpp
  cli/cmd_equilibrium.cpp
  cli/cmd_observability.cpp
  cli/cmd_design.cpp
  cli/cmd_modes.cpp
  cli/cmd_estimate.cpp
  cli/cmd_paper.cpp
  cli/output.cpp
)
target_include_directories(moto PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(moto PRIVATE moto::estimator moto::estimator_io moto::rider moto::bridge moto::suite CLI11::CLI11 nlohmann_json::nlohmann_json moto::warnings)
if(MOTO_WITH_SIMBODY)
  # The Simbody-backed commands (crosscheck, simulate --engine simbody); -UNDEBUG comes with moto::engines.
  target_sources(moto PRIVATE cli/cmd_crosscheck.cpp)
  target_link_libraries(moto PRIVATE moto::engines)
  target_compile_definitions(moto PRIVATE MOTO_HAVE_SIMBODY)
endif()
