# Fault injection in simulation: every fault at several points of a trial ends safe, with the
# event log complete.
rad_add_test(fault_matrix_test
  SOURCES fault_matrix_test.cc
  LIBS rad::runner
  LABELS faults)

rad_add_test(dialogue_log_test
  SOURCES dialogue_log_test.cc
  LIBS rad::runner)

# The scene's reflex through the robot's model, in the batch replay.
rad_add_test(robot_reflex_test
  SOURCES robot_reflex_test.cc
  LIBS rad::runner
  LABELS faults)

# The baseline participant reacts to the force on the arm, not to the robot's estimate.
rad_add_test(felt_force_test
  SOURCES felt_force_test.cc
  LIBS rad::runner)

# A set's sim: overrides merged into the shipped scene.
rad_add_test(sim_overrides_test
  SOURCES sim_overrides_test.cc
  LIBS rad::runner)

# Planted controller faults, each caught by its safety property online and offline.
rad_add_test(mutants_test
  SOURCES mutants_test.cc
  LIBS rad::runner
  LABELS faults)

# Pain reports that arise from what the participant feels (participant.comfort). Label long:
# the sanitizer suite leaves these two whole-trial runs out (the participant's comfort and
# freeing logic runs instrumented in scenarios_test, the person's move in rad_sim_plant_tests).
rad_add_test(comfort_test
  SOURCES comfort_test.cc
  LIBS rad::runner
  LABELS long)

# Fabric the arm holds by itself, freed (or not) by the participant's own movement.
rad_add_test(physical_release_test
  SOURCES physical_release_test.cc
  LIBS rad::runner
  LABELS long)
