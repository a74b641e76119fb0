# BM_Bootstrap: the study report's bootstrap, 10,000 resamples over 1,000 paired trials.
if(TARGET rad::scenarios)
  rad_add_benchmark(study_bench SOURCES ${CMAKE_CURRENT_LIST_DIR}/study_bench.cc
    LIBS rad::scenarios)
endif()
