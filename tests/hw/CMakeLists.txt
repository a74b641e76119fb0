rad_add_test(hw_test
  SOURCES realtime_loop_test.cc lossy_backend_test.cc dry_run_test.cc latency_histogram_test.cc
    hil_test.cc
  LIBS rad::hw)
target_include_directories(hw_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/controller)

# The 10 s wall-clock run: labelled so that noisy or quick test runs can skip it (-LE realtime).
rad_add_test(hw_realtime_test
  SOURCES realtime_hold_test.cc
  LIBS rad::hw
  LABELS realtime)
target_include_directories(hw_realtime_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/controller)

# The same hold with the MuJoCo plant, where it is built.
if(TARGET rad::sim)
  rad_add_test(hw_hil_sim_test
    SOURCES hil_sim_test.cc
    LIBS rad::hw rad::sim
    LABELS realtime)
endif()

# Its own binary: it replaces operator new to count the control thread's allocations.
rad_add_test(hw_alloc_test SOURCES loop_alloc_test.cc LIBS rad::hw)
target_include_directories(hw_alloc_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/controller)
