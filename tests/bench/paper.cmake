# BM_PaperReplay: wall time of the full replay of the paper's four trial sets with 2 jobs (and
# BM_PaperReplayQuick: the first trial of each set), outputs written to a scratch folder.
if(TARGET rad::runner)
  rad_add_benchmark(paper_bench SOURCES ${CMAKE_CURRENT_LIST_DIR}/paper_bench.cc
    LIBS rad::runner rad::scenarios)
  target_compile_definitions(paper_bench PRIVATE
    RAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}" RAD_BINARY_DIR="${PROJECT_BINARY_DIR}")
endif()
