# Google Benchmark programs (build/bench/<name>); scripts/bench.sh runs them. Not CTest tests.
if(NOT RAD_BUILD_BENCHMARKS)
  return()
endif()

# rad_add_benchmark(NAME SOURCES ... LIBS ...)
function(rad_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark rad_warnings)
  target_compile_definitions(${name} PRIVATE RAD_MODELS_DIR="${RAD_MODELS_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endfunction()

# Each benchmark group is added by its own file when its libraries exist.
file(GLOB bench_groups CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(group ${bench_groups})
  include(${group})
endforeach()
