rad_add_benchmark(controller_bench
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/controller_bench.cc
  LIBS rad::controller)
target_include_directories(controller_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/controller)
