# Bad input for every rad command, one CTest test per group of cases in bad_input.sh.
if(NOT TARGET rad)
  return()
endif()
foreach(c validate run paper scene_export nlu_data nlu_stream usage hw)
  add_test(NAME cli_bad_input_${c}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_input.sh $<TARGET_FILE:rad>
                   ${PROJECT_BINARY_DIR}/test_scratch/cli ${c})
  set_tests_properties(cli_bad_input_${c} PROPERTIES LABELS cli TIMEOUT 300)
endforeach()

# rad diff and --baseline: an unchanged rerun, a changed threshold, bad input.
add_test(NAME cli_diff
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/diff.sh $<TARGET_FILE:rad>
                 ${PROJECT_BINARY_DIR}/test_scratch/cli/diff)
# Label repeat: four runs of a set to compare; rad diff's code runs instrumented in
# run_diff_test, so the sanitizer suite leaves this one out.
set_tests_properties(cli_diff PROPERTIES LABELS "cli;repeat" TIMEOUT 600)

# rad verify: a good run, a violated property, bad input.
add_test(NAME cli_verify
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/verify.sh $<TARGET_FILE:rad>
                 ${PROJECT_BINARY_DIR}/test_scratch/cli/verify)
set_tests_properties(cli_verify PROPERTIES LABELS cli TIMEOUT 600)

# rad study: a small paired study, its resume after a lost trial, bad input.
add_test(NAME cli_study
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/study.sh $<TARGET_FILE:rad>
                 ${PROJECT_BINARY_DIR}/test_scratch/cli/study)
set_tests_properties(cli_study PROPERTIES LABELS cli TIMEOUT 600)

# rad study as a Slurm job array on a one-node Slurm the test brings up and stops (skipped, with
# the reason, where the daemons cannot start). Label repeat: under the sanitizers it would only
# repeat cli_study's shard code.
add_test(NAME cli_slurm_study
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_study.sh $<TARGET_FILE:rad>
                 ${PROJECT_BINARY_DIR}/test_scratch/cli/slurm_study)
set_tests_properties(cli_slurm_study PROPERTIES LABELS "cli;repeat" TIMEOUT 900
                     SKIP_RETURN_CODE 77)

# rad as an installed CMake package used by a project outside rad. Label repeat: under the
# sanitizers it would only rebuild the same code.
add_test(NAME cli_cmake_package
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cmake_package.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_BINARY_DIR}/test_scratch/cli/cmake_package)
set_tests_properties(cli_cmake_package PROPERTIES LABELS "cli;repeat" TIMEOUT 600)

# rad nlu serve: Rasa's HTTP API over loopback, hostile requests, concurrent clients, shutdown.
add_test(NAME cli_nlu_serve
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/nlu_serve.sh $<TARGET_FILE:rad>
                 ${PROJECT_BINARY_DIR}/test_scratch/cli/nlu_serve)
set_tests_properties(cli_nlu_serve PROPERTIES LABELS cli TIMEOUT 300)

# rad run --rosbag: the bag read back with rosbag info and Python's rosbag against the trial's
# CSV and event log (skipped, with the reason, when rad was built without ROS 1).
add_test(NAME cli_rosbag
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/rosbag.sh $<TARGET_FILE:rad>
                 ${PROJECT_BINARY_DIR}/test_scratch/cli/rosbag)
set_tests_properties(cli_rosbag PROPERTIES LABELS cli TIMEOUT 300 SKIP_RETURN_CODE 77)
