# The MuJoCo world: models, backend, sensors, sleeve and snags.
rad_add_test(rad_sim_plant_tests
  SOURCES config_test.cc model_test.cc backend_test.cc sensor_test.cc dressing_test.cc
    person_forces_test.cc
  LIBS rad::sim rad::controller rad::hw)
# 100 s of simulation: labelled long (ctest -L long); the unit suite runs 20 s of the same.
rad_add_test(rad_sim_plant_long_tests SOURCES long_test.cc LIBS rad::sim rad::controller
  LABELS long)
