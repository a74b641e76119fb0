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
