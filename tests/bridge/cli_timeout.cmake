# Included by the ctest scripts that run `moto` (cli_run.cmake, cli_paper_cases.cmake): TIMEOUT [s],
# the bound of each command, is what the test passes (tests/bridge/CMakeLists.txt: 120 x
# MOTO_TEST_TIME_SCALE), 120 when it passes none; an integer MOTO_CLI_TIMEOUT in the test's
# environment overrides either.
if(NOT DEFINED TIMEOUT)
  set(TIMEOUT 120)
endif()
if("$ENV{MOTO_CLI_TIMEOUT}" MATCHES "^[0-9]+$")
  set(TIMEOUT $ENV{MOTO_CLI_TIMEOUT})
endif()
