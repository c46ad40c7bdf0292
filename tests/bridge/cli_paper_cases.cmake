# Included by the ctest scripts that run `moto paper` on one short scenario (straight_50kph, jourdain
# plant, no figures) in several cases, each into its own directory: cli_paper_inputs.cmake,
# cli_paper_report_text.cmake. Needs MOTO and OUT; TIMEOUT [s] and MOTO_CLI_TIMEOUT as in
# cli_timeout.cmake.
include(${CMAKE_CURRENT_LIST_DIR}/cli_timeout.cmake)
set(paper_run paper --only straight_50kph --plant jourdain --no-figures --quiet)

# moto_paper_case(<case> <stdout var> [argument...]): `moto paper` with the extra arguments into a
# fresh ${OUT}/<case>, its standard output in <stdout var>; an exit other than 0 fails the test
# with the command and its standard error.
function(moto_paper_case case stdout_var)
  file(REMOVE_RECURSE "${OUT}/${case}")
  execute_process(COMMAND "${MOTO}" ${paper_run} ${ARGN} --out "${OUT}/${case}" RESULT_VARIABLE rc
                  OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT ${TIMEOUT})
  if(NOT rc STREQUAL "0")
    message(FATAL_ERROR "moto ${paper_run} ${ARGN}: exit ${rc}: ${err}")
  endif()
  set(${stdout_var} "${out}" PARENT_SCOPE)
endfunction()
