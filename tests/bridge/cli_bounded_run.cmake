# ctest script: a `moto` run on an extreme input must end within MAX_SECONDS with either a result
# (exit 0) or a clear refusal (exit 2, last stderr line "moto <command>: ..."), and a CSV it leaves
# behind after a refusal must say so in its last line ("# status: ..."). The vehicle is SRC with
# the regular expression KEY_REGEX replaced by REPLACEMENT, written to VEHICLE_OUT; @VEHICLE@ in
# ARGS (separated by |) stands for it and OUT names the CSV the command writes. EXPECT_RC, when
# given, is the one exit code allowed; EXPECT_STDERR, when given, a regular expression stderr must
# match. (SRC may be any text input, e.g. a log.)
# Usage: cmake -DMOTO=... -DSRC=... -DKEY_REGEX=... -DREPLACEMENT=... -DVEHICLE_OUT=... -DOUT=...
#              -DARGS=... -DMAX_SECONDS=10 -P cli_bounded_run.cmake
file(READ "${SRC}" text)
string(REGEX REPLACE "${KEY_REGEX}" "${REPLACEMENT}" text "${text}")
file(WRITE "${VEHICLE_OUT}" "${text}")
file(REMOVE "${OUT}")
string(REPLACE "|" ";" args "${ARGS}")
string(REPLACE "@VEHICLE@" "${VEHICLE_OUT}" args "${args}")
string(TIMESTAMP t0 "%s")
execute_process(COMMAND "${MOTO}" ${args} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                TIMEOUT ${MAX_SECONDS})
string(TIMESTAMP t1 "%s")
math(EXPR elapsed "${t1} - ${t0}")
if(DEFINED EXPECT_RC AND NOT rc STREQUAL "${EXPECT_RC}")
  message(FATAL_ERROR "moto ${args}: exit '${rc}', expected ${EXPECT_RC}; stderr: ${err}")
endif()
if(NOT rc STREQUAL "0" AND NOT rc STREQUAL "2")
  message(FATAL_ERROR "moto ${args}: exit '${rc}' after ${elapsed} s (expected 0 or 2 within ${MAX_SECONDS} s); stderr: ${err}")
endif()
if(rc STREQUAL "2")
  string(STRIP "${err}" err_stripped)
  string(REGEX REPLACE ".*\n" "" last_line "${err_stripped}")
  if(NOT last_line MATCHES "^moto [a-z]+: ")
    message(FATAL_ERROR "moto ${args}: refusal without the one-line contract: '${last_line}'")
  endif()
  if(EXISTS "${OUT}")
    file(STRINGS "${OUT}" lines)
    list(GET lines -1 last)
    if(NOT last MATCHES "^# status: ")
      message(FATAL_ERROR "moto ${args}: failed run left ${OUT} without a status line (last line '${last}')")
    endif()
  endif()
endif()
if(DEFINED EXPECT_STDERR AND NOT err MATCHES "${EXPECT_STDERR}")
  message(FATAL_ERROR "moto ${args}: stderr does not match '${EXPECT_STDERR}': ${err}")
endif()
message(STATUS "moto ${args}: exit ${rc} in ${elapsed} s; stderr: ${err}")
