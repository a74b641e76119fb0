# Intent classifier: parse latency and training time (build/bench/nlu_bench).
if(TARGET rad::dialogue)
  rad_add_benchmark(nlu_bench
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/nlu_bench.cc
    LIBS rad::dialogue)
endif()
