# Python module `moto` (pybind11 + NumPy from Debian: python3-pybind11, python3-numpy), built into
# <build>/python/moto, with its pytest suite and the modes-plot example under ctest
# (docs/python.md). Option MOTO_BUILD_PYTHON: ON when pybind11 and a Python 3 with NumPy are found.

# Prefer the system interpreter when it has NumPy (setup.sh installs the Debian packages there);
# a python3 earlier on PATH (pyenv, venv) may lack them. -DPython3_EXECUTABLE=... overrides.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  execute_process(COMMAND /usr/bin/python3 -c "import numpy" RESULT_VARIABLE _moto_np OUTPUT_QUIET ERROR_QUIET)
  if(_moto_np EQUAL 0)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
set(_moto_py_ok OFF)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy" RESULT_VARIABLE _moto_np OUTPUT_QUIET ERROR_QUIET)
  if(pybind11_FOUND AND _moto_np EQUAL 0)
    set(_moto_py_ok ON)
  endif()
endif()
option(MOTO_BUILD_PYTHON "Build the Python module moto (pybind11, NumPy)" ${_moto_py_ok})
if(NOT MOTO_BUILD_PYTHON)
  message(STATUS "moto Python module: off (needs pybind11 and NumPy for ${Python3_EXECUTABLE})")
  return()
endif()
if(NOT _moto_py_ok)
  message(FATAL_ERROR "MOTO_BUILD_PYTHON=ON but pybind11 or NumPy is missing (apt-get install python3-pybind11 python3-numpy)")
endif()

# The static libraries go into a shared extension module.
set_target_properties(moto_estimator moto_estimator_io PROPERTIES POSITION_INDEPENDENT_CODE ON)

set(MOTO_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/moto)
pybind11_add_module(moto_python
  src/module.cpp
  src/bind_model.cpp
  src/bind_modes.cpp
  src/bind_simulate.cpp
  src/bind_observer.cpp
)
set_target_properties(moto_python PROPERTIES OUTPUT_NAME _moto LIBRARY_OUTPUT_DIRECTORY ${MOTO_PYTHON_DIR})
target_compile_definitions(moto_python PRIVATE MOTO_VERSION="${PROJECT_VERSION}")
target_link_libraries(moto_python PRIVATE moto::estimator moto::estimator_io moto::warnings)
configure_file(moto/__init__.py ${MOTO_PYTHON_DIR}/__init__.py COPYONLY)
message(STATUS "moto Python module: ${MOTO_PYTHON_DIR} (PYTHONPATH=${PROJECT_BINARY_DIR}/python, ${Python3_EXECUTABLE})")

if(MOTO_BUILD_TESTS)
  set(_moto_py_env "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "MOTO_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  # Sanitizer builds (CMakePresets.json "sanitize"): the interpreter is not instrumented, so the
  # ASan runtime must be loaded before it, with libstdc++ (ASan intercepts __cxa_throw and finds
  # the real one only if libstdc++ is already loaded). CPython does not free all of its memory at
  # exit, so leak checking stays with the C++ tests.
  if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*address")
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE _moto_asan
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so OUTPUT_VARIABLE _moto_stdcxx
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(NOT IS_ABSOLUTE "${_moto_asan}" OR NOT EXISTS "${_moto_asan}" OR NOT EXISTS "${_moto_stdcxx}")
      # -print-file-name echoes the bare name when it finds nothing (e.g. clang's runtime is named
      # libclang_rt.asan-*): refuse rather than run the Python tests with a useless preload.
      message(FATAL_ERROR "sanitizer build: ${CMAKE_CXX_COMPILER} -print-file-name found no libasan.so/libstdc++.so "
                          "to preload for the Python tests ('${_moto_asan}', '${_moto_stdcxx}'); use GCC or -DMOTO_BUILD_PYTHON=OFF")
    endif()
    list(APPEND _moto_py_env "LD_PRELOAD=${_moto_asan} ${_moto_stdcxx}" "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  endif()
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE _moto_pytest OUTPUT_QUIET ERROR_QUIET)
  if(_moto_pytest EQUAL 0)
    add_test(NAME python_module
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set_tests_properties(python_module PROPERTIES ENVIRONMENT "${_moto_py_env}")
  else()
    message(STATUS "pytest not found for ${Python3_EXECUTABLE}: python_module test skipped")
  endif()
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import matplotlib" RESULT_VARIABLE _moto_mpl OUTPUT_QUIET ERROR_QUIET)
  if(_moto_mpl EQUAL 0)
    add_test(NAME python_modes_example
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/examples/modes_plot.py
                     --vehicle ${PROJECT_SOURCE_DIR}/data/vehicles/gsxr1000.toml
                     --out ${PROJECT_BINARY_DIR}/python/modes_example.png)
    set_tests_properties(python_modes_example PROPERTIES ENVIRONMENT "${_moto_py_env};MPLBACKEND=Agg")
  endif()
endif()
