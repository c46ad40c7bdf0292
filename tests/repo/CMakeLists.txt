# Repository text check (check_repo_text.py): every file, directory and citation named in the
# user-facing text must exist in a clone; no citations of the unpublished specification or of
# issue numbers. MOTO_REPO_TEXT_SCOPE lists what is checked (paths relative to the source root; a
# directory means all its text files). Widen it as more files are cleaned.
set(MOTO_REPO_TEXT_SCOPE
  README.md CITATION.cff LICENSE data
  docs/model.md docs/simbody.md docs/vehicle_file.md docs/modes.md docs/linear_algebra.md
  docs/paper_suite.md docs/rider.md docs/scenario_file.md docs/benchmarks.md
  CACHE STRING "Files and directories scanned by the repo_text test")
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME repo_text_selftest
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_repo_text.py --self-test)
  add_test(NAME repo_text
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_repo_text.py
                   --root ${PROJECT_SOURCE_DIR} ${MOTO_REPO_TEXT_SCOPE})
else()
  message(STATUS "python3 not found: repo_text tests skipped")
endif()
