# Repository text check (check_repo_text.py): every file, directory and citation named in the
# user-facing text must exist in a clone; no citations of documents a clone lacks ("spec N") or of
# issue numbers. MOTO_REPO_TEXT_SCOPE lists what is checked (paths relative to the source root; a
# directory means all its text files). Widen it as more files are cleaned.
set(MOTO_REPO_TEXT_SCOPE
  README.md CITATION.cff LICENSE data docs scenarios campaigns estimator bridge reference_sim bench python scripts
  tests/bridge tests/estimator tests/io tests/support tests/fuzz tests/cheader tests/repo
  # tests/package and tests/reference_sim hold CMake scripts whose regexes and generated file names
  # read as paths; their text is not user-facing.
)
find_program(MOTO_PYTHON3 NAMES python3)  # stdlib only; not FindPython3 (python/ chooses the interpreter with NumPy)
if(MOTO_PYTHON3)
  add_test(NAME repo_text_selftest
           COMMAND ${MOTO_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_repo_text.py --self-test)
  add_test(NAME repo_text
           COMMAND ${MOTO_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_repo_text.py
                   --root ${PROJECT_SOURCE_DIR} ${MOTO_REPO_TEXT_SCOPE})
  # The danger pages' section links and every citation of a danger page's section by name in the tree
  # (check_danger_doc_links.py): each must name a heading or a bold paragraph label of that page.
  add_test(NAME danger_doc_links_selftest
           COMMAND ${MOTO_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_danger_doc_links.py --self-test)
  add_test(NAME danger_doc_links
           COMMAND ${MOTO_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_danger_doc_links.py --root ${PROJECT_SOURCE_DIR})
  # Every markdown table row has its header's cell count (check_doc_tables.py): an unescaped `|` in a
  # cell or two rows run together by a merge would render shifted or cut.
  add_test(NAME doc_tables_selftest
           COMMAND ${MOTO_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_tables.py --self-test)
  add_test(NAME doc_tables
           COMMAND ${MOTO_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_tables.py --root ${PROJECT_SOURCE_DIR})
  # tools/danger_margins.py (docs/danger_history.md, "Monitor rules chosen on 85 runs") on a constructed
  # moto danger output with hand-counted margins.
  add_test(NAME danger_margins_test
           COMMAND ${MOTO_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/danger_margins_test.py --root ${PROJECT_SOURCE_DIR})
  # tools/danger_lean_lag.py (docs/danger_history.md, "The suspension's heave and the filters' f_z") on a
  # constructed moto danger output with hand-counted lags.
  add_test(NAME danger_lean_lag_test
           COMMAND ${MOTO_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/danger_lean_lag_test.py --root ${PROJECT_SOURCE_DIR})
else()
  message(STATUS "python3 not found: repo_text tests skipped")
endif()
