# The scenario runner end to end through the `rad` program: a short trial set's figures against
# its logs, determinism across thread counts and reruns, input errors, `rad chat` on piped stdin,
# and renders (label render). About a minute on a 2-core machine.
if(NOT TARGET rad)
  return()
endif()

# One label per test: gtest_discover_tests hands a list of labels on as separate words, so a
# second label would be lost. LABELS replaces the default, runner.
function(rad_runner_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  set(label runner)
  if(ARG_LABELS)
    set(label ${ARG_LABELS})
  endif()
  rad_add_test(${name} SOURCES ${ARG_SOURCES}
    LIBS nlohmann_json::nlohmann_json ${ARG_LIBS} LABELS ${label})
  target_compile_definitions(${name} PRIVATE
    RAD_EXE="$<TARGET_FILE:rad>"
    RAD_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    RAD_TEST_SCRATCH="${PROJECT_BINARY_DIR}/tests/runner_scratch")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_dependencies(${name} rad)
endfunction()

rad_runner_test(runner_end_to_end_test SOURCES end_to_end_test.cc LIBS rad::scenarios)
# Label repeat: byte-identical outputs are a Release-build question; the sanitizer suite leaves it
# out (the same code paths run instrumented in the other runner tests).
rad_runner_test(runner_determinism_test SOURCES determinism_test.cc LABELS repeat)
rad_runner_test(runner_cli_errors_test SOURCES cli_errors_test.cc)
# rad paper --emergent over the first 3 participants of each set (12 trials, about 20 s; label
# long: the sanitizer suite leaves it out, the same code runs instrumented in the comfort and
# runner tests). All 10 of each (40 trials, about a minute on two cores): label experiment, which
# scripts/test.sh leaves out; `ctest --test-dir build -L experiment` runs it.
rad_runner_test(runner_emergent_test SOURCES emergent_test.cc LIBS rad::scenarios LABELS long)
add_test(NAME Emergent.TenParticipantsPerSet COMMAND runner_emergent_test)
set_tests_properties(Emergent.TenParticipantsPerSet PROPERTIES
  ENVIRONMENT RAD_EMERGENT_TRIALS=10 LABELS experiment TIMEOUT 900)
rad_runner_test(runner_chat_test SOURCES chat_test.cc)
# Two seconds of wall-clock time on the real-time loop; nothing about timing is asserted.
rad_runner_test(runner_realtime_faults_test SOURCES realtime_faults_test.cc)
find_package(ZLIB)
if(ZLIB_FOUND)
  rad_runner_test(runner_render_test SOURCES render_test.cc LIBS ZLIB::ZLIB LABELS render)
endif()

# The session's control side (the real-time thread's share) allocates nothing; its own binary
# because it replaces operator new.
rad_add_test(runner_session_alloc_test SOURCES session_alloc_test.cc
  LIBS rad::runner rad_test_counting_new LABELS runner)
