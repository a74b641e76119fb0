rad_add_test(hw_test
  SOURCES realtime_loop_test.cc lossy_backend_test.cc dry_run_test.cc latency_histogram_test.cc
    hil_test.cc fault_backend_test.cc
  LIBS rad::hw)
target_include_directories(hw_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/controller)

# The 10 s wall-clock run: labelled so that noisy or quick test runs can skip it (-LE realtime).
rad_add_test(hw_realtime_test
  SOURCES realtime_hold_test.cc
  LIBS rad::hw
  LABELS realtime)
target_include_directories(hw_realtime_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/controller)

# The same hold with the MuJoCo plant, where it is built.
if(TARGET rad::sim)
  rad_add_test(hw_hil_sim_test
    SOURCES hil_sim_test.cc
    LIBS rad::hw rad::sim
    LABELS realtime)
endif()

# Its own binary: it counts the control thread's allocations through a replaced operator new.
rad_add_test(hw_alloc_test SOURCES loop_alloc_test.cc LIBS rad::hw rad_test_counting_new)
target_include_directories(hw_alloc_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/controller)

# The command line: `rad hw --dry-run` passes on the paper's scenario (exit 0), refuses bad
# thresholds and an unreachable person (exit 2), and a build without libfranka says so for a
# session (exit 2).
if(TARGET rad)
  set(rad_hw_scenario ${PROJECT_SOURCE_DIR}/scenarios/paper/human_intervention.yaml)
  function(rad_hw_cli_test name code text)
    add_test(NAME ${name}
      COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=${code} -DEXPECT_TEXT=${text}
              -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake -- $<TARGET_FILE:rad> ${ARGN})
  endfunction()
  rad_hw_cli_test(hw_cli_dry_run_passes 0 "Dry run passed"
    hw --dry-run --scenario ${rad_hw_scenario})
  rad_hw_cli_test(hw_cli_dry_run_bad_thresholds 2
    "\\[FAIL\\] reflex force above the hazardous threshold"
    hw --dry-run --scenario ${rad_hw_scenario} --trial trial_01
    --robot-config ${CMAKE_CURRENT_SOURCE_DIR}/data/reflex_below_hazard.yaml)
  rad_hw_cli_test(hw_cli_dry_run_unreachable 2
    "\\[FAIL\\] reachability: [0-9]+ of [0-9]+ points unreachable"
    hw --dry-run --scenario ${rad_hw_scenario} --trial trial_01
    --pose ${CMAKE_CURRENT_SOURCE_DIR}/data/far_pose.yaml)
  rad_hw_cli_test(hw_cli_needs_a_scenario 2 "give --scenario" hw --dry-run)
  get_target_property(rad_hw_defs rad_hw INTERFACE_COMPILE_DEFINITIONS)
  if(NOT "RAD_HW_WITH_FRANKA=1" IN_LIST rad_hw_defs)
    rad_hw_cli_test(hw_cli_session_needs_libfranka 2 "this build of rad has no libfranka"
      hw --robot 172.16.0.2 --scenario ${rad_hw_scenario})
  endif()
endif()

# The robot side of libfranka's protocol against the tests' own client, over loopback.
rad_add_test(robot_server_test
  SOURCES robot_server_test.cc
  LIBS rad::robot_server)
# 10 s of wall clock against the dressing scene: labelled with the other real-time runs.
if(TARGET rad::sim)
  rad_add_test(sim_serve_test
    SOURCES sim_serve_test.cc
    LIBS rad::robot_server rad::sim
    LABELS realtime
    SERIAL)
endif()

# The model library (dlopen, as libfranka does) and its round trip through the server.
rad_add_test(model_library_test
  SOURCES model_library_test.cc
  LIBS rad::robot_server rad::controller ${CMAKE_DL_LIBS})

# The served world's person link, and a trial driven through it on the wall clock (about a
# minute; labelled with the other real-time runs, alone on the machine).
if(TARGET rad::runner)
  rad_add_test(served_world_test SOURCES served_world_test.cc LIBS rad::runner)
  rad_add_test(served_trial_test
    SOURCES served_trial_test.cc
    LIBS rad::runner
    LABELS realtime
    SERIAL)
endif()
