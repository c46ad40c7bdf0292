cmake_minimum_required(VERSION 3.25)
project(moto VERSION 0.1.0 LANGUAGES CXX)

# C++17: Simbody 3.7's headers do not compile as C++20 (spec section 9).
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MOTO_BUILD_TESTS "Build the Boost.Test suite under ctest" ON)
option(MOTO_WITH_SIMBODY "Build the Simbody reference plant (reference_sim/)" ON)
option(MOTO_BUILD_BENCH "Build moto_bench (Google Benchmark)" ON)
option(MOTO_BUILD_TOOLS "Build developer tools (tools/: example-log generator)" OFF)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Boost 1.74 REQUIRED)  # header-only parts: Odeint
if(MOTO_WITH_SIMBODY)
  find_package(Simbody 3.7 REQUIRED CONFIG)
endif()

# Warnings for our own targets only (no global flags).
add_library(moto_warnings INTERFACE)
target_compile_options(moto_warnings INTERFACE -Wall -Wextra -Wpedantic)
add_library(moto::warnings ALIAS moto_warnings)

add_subdirectory(estimator)
if(MOTO_WITH_SIMBODY)
  add_subdirectory(reference_sim)
endif()
add_subdirectory(bridge)
if(MOTO_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(MOTO_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(MOTO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
