# Speech recognition: real-time factor on one core and the latency from the end of speech to the
# intent (build/bench/asr_bench).
if(TARGET rad::speech)
  rad_add_benchmark(asr_bench
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/asr_bench.cc
    LIBS rad::speech rad::dialogue)
endif()
