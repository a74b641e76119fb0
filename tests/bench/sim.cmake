# BM_SimStep: the dressing scene with an impedance controller in the loop at 1 kHz, one core;
# reports the real-time factor as the counter `rtf` (build/bench/sim_bench).
if(TARGET rad::sim)
  rad_add_benchmark(sim_bench SOURCES ${CMAKE_CURRENT_LIST_DIR}/sim_bench.cc
    LIBS rad::sim rad::controller)
endif()
