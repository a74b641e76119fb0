cmake_minimum_required(VERSION 3.25)
project(rad VERSION 0.1.0 DESCRIPTION "Simulation and evaluation harness for robot-assisted dressing" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

option(RAD_BUILD_TESTS "Build the unit, closed-loop and error-path tests" ON)
option(RAD_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(RAD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RAD_FUZZ "Build the libFuzzer programs in tests/fuzz/ (clang only)" OFF)

# Absolute path of the shipped models, compiled into the programs as the default data folder.
set(RAD_MODELS_DIR ${PROJECT_SOURCE_DIR}/models)

if(RAD_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # Instrumented code at -O3 takes three times as long to compile as uninstrumented (ASan's
  # checks go through every inlined Eigen loop); -O2 compiles 17 % faster and runs the
  # simulation tests about as fast. The test programs themselves go to -O1 (tests/CMakeLists.txt).
  string(REPLACE "-O3" "-O2" CMAKE_CXX_FLAGS_RELEASE "${CMAKE_CXX_FLAGS_RELEASE}")
  string(REPLACE "-O3" "-O2" CMAKE_C_FLAGS_RELEASE "${CMAKE_C_FLAGS_RELEASE}")
  # Eight sources a compiler run: the same Eigen, GoogleTest and JSON templates are instrumented
  # once a batch instead of once a file (8 controller tests: 107 s, 2.1 GB, against 87 s for
  # the largest alone). Only here: clang-tidy reads the Release build's per-file commands.
  set(CMAKE_UNITY_BUILD ON)
endif()
if(RAD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "RAD_FUZZ needs clang: configure with CC=clang CXX=clang++")
  endif()
  # Coverage feedback and sanitizers in every library; the fuzz programs add libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings for the project's own code only.
add_library(rad_warnings INTERFACE)
target_compile_options(rad_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)

include(GNUInstallDirs)
include(cmake/RadDependencies.cmake)

# `import rad` (scenarios/python/, pybind11 from Debian): built when found, not under the
# sanitizers (an instrumented module cannot load into Debian's python3). A Python module links
# the static libraries, so they are position-independent then.
set(RAD_WITH_PYTHON AUTO CACHE STRING "Build the Python module: AUTO (when pybind11 is found), ON, OFF")
set_property(CACHE RAD_WITH_PYTHON PROPERTY STRINGS AUTO ON OFF)
set(RAD_PYTHON OFF)
if(NOT RAD_WITH_PYTHON STREQUAL "OFF" AND NOT RAD_SANITIZE AND NOT RAD_FUZZ)
  # Debian's interpreter, where python3-numpy lives, whatever else is first on PATH.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
  find_package(pybind11 CONFIG QUIET)
  if(pybind11_FOUND AND Python3_FOUND)
    set(RAD_PYTHON ON)
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  elseif(RAD_WITH_PYTHON STREQUAL "ON")
    message(FATAL_ERROR "rad: RAD_WITH_PYTHON=ON but pybind11 or Python 3's headers were not "
      "found: install pybind11-dev python3-dev python3-numpy (./scripts/setup.sh does)")
  endif()
endif()

add_subdirectory(controller)
foreach(folder sim hw)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${folder}/CMakeLists.txt)
    add_subdirectory(${folder})
  endif()
endforeach()
add_subdirectory(scenarios)
include(cmake/RadInstall.cmake)

if(RAD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
