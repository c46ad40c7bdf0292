find_package(Boost 1.74 REQUIRED COMPONENTS unit_test_framework)

# Shared test helpers (check_close, random states, paths to data files).
add_library(moto_test_support INTERFACE)
target_include_directories(moto_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(moto_test_support INTERFACE
  MOTO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" BOOST_TEST_DYN_LINK)
target_link_libraries(moto_test_support INTERFACE Boost::unit_test_framework)

# Wall-clock budgets of the tests (docs/reliability.md sec. 6): every bound set for a Release build
# (a `moto` command's TIMEOUT in the CLI scripts, a bounded run's MAX_SECONDS, a test's TIMEOUT
# property, the fuzz targets' --max-seconds, an in-test wall-clock or real-time assert) is its
# Release value times this integer factor. The sanitize presets (CMakePresets.json) set 15: ASan +
# UBSan at -O1 run a `moto paper` straight (~3 s in Release, bound 120 s) more than 40x slower, and
# 15 x 120 s = 1800 s keeps the CLI bound near the 1500 s the whole-suite sanitizer run of
# 2026-12-15 passed with. A build configured without the presets whose CMAKE_CXX_FLAGS contain
# -fsanitize= gets 15 as well, unless the factor is given (the default applies when the cache
# variable is first created). moto_time_budget(<var> <seconds>) sets <var> to seconds x the factor;
# a C++ test with such an assert gets it as the compile definition MOTO_TEST_TIME_SCALE
# (moto_time_scaled).
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=")
  set(_moto_time_scale_default 15)
else()
  set(_moto_time_scale_default 1)
endif()
set(MOTO_TEST_TIME_SCALE ${_moto_time_scale_default} CACHE STRING
    "Factor (a positive integer) on the tests' wall-clock budgets; the sanitize presets and -fsanitize= builds default to 15")
if(NOT MOTO_TEST_TIME_SCALE MATCHES "^[1-9][0-9]*$")
  message(FATAL_ERROR "MOTO_TEST_TIME_SCALE=${MOTO_TEST_TIME_SCALE}: allowed: a positive integer (1 for Release)")
endif()
function(moto_time_budget var seconds)
  math(EXPR b "${seconds} * ${MOTO_TEST_TIME_SCALE}")
  set(${var} ${b} PARENT_SCOPE)
endfunction()
function(moto_time_scaled target)
  target_compile_definitions(${target} PRIVATE MOTO_TEST_TIME_SCALE=${MOTO_TEST_TIME_SCALE})
endfunction()

# moto_add_test(NAME name SOURCES file.cpp ... LIBS lib ...): one Boost.Test executable, one ctest entry.
function(moto_add_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS" ${ARGN})
  # Every test links Boost.Test's shared library (moto_test_support); a test that also includes
  # its header-only implementation has two copies of its statics, destroyed twice at exit (ASan:
  # double-free in the sanitizer builds), so refuse it here rather than in a sanitizer run. Checked
  # when CMake configures (a fresh clone's CI always does), on #include lines only.
  foreach(src IN LISTS T_SOURCES)
    file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/${src}" _moto_included
         REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]boost/test/included/")
    if(_moto_included)
      message(FATAL_ERROR "${src}: includes boost/test/included/... while linking Boost.Test's shared library; "
                          "include <boost/test/unit_test.hpp>")
    endif()
  endforeach()
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE moto_test_support moto::warnings ${T_LIBS})
  set_target_properties(${T_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  add_test(NAME ${T_NAME} COMMAND ${T_NAME} --log_level=test_suite --report_level=short)
endfunction()

add_subdirectory(estimator)
add_subdirectory(io)
if(MOTO_WITH_SIMBODY)
  add_subdirectory(reference_sim)
endif()
add_subdirectory(bridge)
add_subdirectory(fuzz)
add_subdirectory(repo)
if(NOT DEFINED MOTO_INSTALL OR MOTO_INSTALL)  # the option is declared after tests/ in the top level
  add_subdirectory(package)
endif()
add_subdirectory(cheader)
