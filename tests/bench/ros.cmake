# BM_TrialBag: one paper trial without and with its ROS 1 bag (build/bench/ros_bench).
if(TARGET rad::ros AND TARGET rad::runner)
  rad_add_benchmark(ros_bench SOURCES ${CMAKE_CURRENT_LIST_DIR}/ros_bench.cc
    LIBS rad::ros rad::runner rad::scenarios)
  target_compile_definitions(ros_bench PRIVATE
    RAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}" RAD_BINARY_DIR="${PROJECT_BINARY_DIR}")
endif()
