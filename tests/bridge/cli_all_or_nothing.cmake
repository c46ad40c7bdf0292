# ctest script: a command that writes several files and fails on one must leave none of them
# (staged then renamed together, moto/io/atomic_file.hpp). Exit 2, one line on stderr beginning
# with PREFIX, and none of the files in FILES (separated by |) exists afterwards.
# Usage: cmake -DMOTO=... -DARGS=... -DPREFIX=... -DFILES=... -P cli_all_or_nothing.cmake
string(REPLACE "|" ";" args "${ARGS}")
string(REPLACE "|" ";" files "${FILES}")
file(REMOVE ${files})
execute_process(COMMAND "${MOTO}" ${args} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "moto ${args}: exit '${rc}', expected 2; stderr: ${err}")
endif()
string(FIND "${err}" "${PREFIX}" at)
if(NOT at EQUAL 0)
  message(FATAL_ERROR "moto ${args}: stderr '${err}' does not begin with '${PREFIX}'")
endif()
foreach(f ${files})
  if(EXISTS "${f}")
    message(FATAL_ERROR "moto ${args}: failed, but left ${f} behind")
  endif()
endforeach()
message(STATUS "moto ${args}: exit 2, nothing left behind; stderr: ${err}")
