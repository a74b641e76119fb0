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

# rad_cli_script_test(NAME SCRIPT TIMEOUT LABELS [ARG first] [SKIP_RETURN_CODE code]): runs
# tests/cli/SCRIPT with rad's path (or ARG) and its own scratch folder test_scratch/cli/NAME.
function(rad_cli_script_test name script)
  cmake_parse_arguments(T "" "ARG;TIMEOUT;SKIP_RETURN_CODE" "LABELS" ${ARGN})
  if(NOT T_ARG)
    set(T_ARG $<TARGET_FILE:rad>)
  endif()
  add_test(NAME cli_${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${T_ARG}
                   ${PROJECT_BINARY_DIR}/test_scratch/cli/${name})
  set_tests_properties(cli_${name} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT})
  if(T_SKIP_RETURN_CODE)
    set_tests_properties(cli_${name} PROPERTIES SKIP_RETURN_CODE ${T_SKIP_RETURN_CODE})
  endif()
endfunction()

# rad diff and --baseline: an unchanged rerun, a changed threshold, bad input.
# Label repeat: four runs of a set to compare; rad diff's code runs instrumented in
# run_diff_test, so the sanitizer suite leaves this one out.
rad_cli_script_test(diff diff.sh LABELS "cli;repeat" TIMEOUT 600)

# rad verify: a good run, a violated property, bad input.
rad_cli_script_test(verify verify.sh LABELS cli TIMEOUT 600)

# rad study: a small paired study, its resume after a lost trial, bad input.
rad_cli_script_test(study study.sh LABELS cli TIMEOUT 600)

# rad study as a Slurm job array on a one-node Slurm the test brings up and stops (skipped, with
# the reason, where the daemons cannot start). Label repeat: under the sanitizers it would only
# repeat cli_study's shard code.
rad_cli_script_test(slurm_study slurm_study.sh LABELS "cli;repeat" TIMEOUT 900
                    SKIP_RETURN_CODE 77)

# rad as an installed CMake package used by a project outside rad. Label repeat: under the
# sanitizers it would only rebuild the same code.
rad_cli_script_test(cmake_package cmake_package.sh LABELS "cli;repeat" TIMEOUT 600
                    ARG ${PROJECT_BINARY_DIR})

# rad nlu serve: Rasa's HTTP API over loopback, hostile requests, concurrent clients, shutdown.
rad_cli_script_test(nlu_serve nlu_serve.sh LABELS cli TIMEOUT 300)

# rad run --rosbag: the bag read back with rosbag info and Python's rosbag against the trial's
# CSV and event log (skipped, with the reason, when rad was built without ROS 1).
rad_cli_script_test(rosbag rosbag.sh LABELS cli TIMEOUT 300 SKIP_RETURN_CODE 77)

# rad ros run|chat: a live node against the test's own roscore on a free loopback port; a rospy
# listener checks the topics against the trial's logs and plays the person (skipped, with the
# reason, without ROS 1, roscore or rospy).
rad_cli_script_test(ros_node ros_node.sh LABELS cli TIMEOUT 400 SKIP_RETURN_CODE 77)

# The HTML report of rad paper and rad run in headless Chromium: images, video, tables, links,
# no console message (skipped, with the reason, without Chromium).
rad_cli_script_test(html_report html_report.sh LABELS cli;render TIMEOUT 400 SKIP_RETURN_CODE 77)

# rad asr transcribe: bad audio refused by name (exit 2), silence says nothing. Only in a build
# with speech recognition.
if(TARGET rad::speech)
  rad_cli_script_test(asr asr.sh TIMEOUT 120 LABELS cli)
endif()
