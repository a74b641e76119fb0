# rad nlu serve over loopback with 8 concurrent clients: requests per second, p50 and p99
# latency (build/bench/nlu_serve_bench).
if(TARGET rad::nlu_server)
  rad_add_benchmark(nlu_serve_bench
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/nlu_serve_bench.cc
    LIBS rad::nlu_server PkgConfig::HTTPLIB)
endif()
