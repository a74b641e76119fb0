# The dressing controller driving the MuJoCo world through ArmBackend: the closed-loop checks.
rad_add_test(rad_sim_closed_loop_tests
  SOURCES closed_loop_test.cc
  LIBS rad::sim rad::controller)
target_include_directories(rad_sim_closed_loop_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/sim/plant)
