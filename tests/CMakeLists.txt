include(GoogleTest)

# rad_add_test(NAME SOURCES a.cc b.cc LIBS rad::controller ... [LABELS l])
# One GoogleTest program per source folder unit; tests see the source tree's models through
# RAD_MODELS_DIR and a scratch folder through RAD_TEST_TMPDIR.
function(rad_add_test name)
  cmake_parse_arguments(ARG "SERIAL" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main rad_warnings)
  target_compile_definitions(${name} PRIVATE
    RAD_MODELS_DIR="${RAD_MODELS_DIR}"
    RAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    RAD_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  if(RAD_SANITIZE)
    # A test's own code is assertions and set-up; the time goes in the libraries it calls. At
    # -O1 an instrumented test file compiles in half the time of -O3 (88 s against 163 s for
    # impedance_controller_test.cc here), which is most of what keeps CI within its budget.
    target_compile_options(${name} PRIVATE -O1)
  endif()
  # SERIAL: a wall-clock run that two busy cores beside it would starve (CTest RUN_SERIAL).
  if(ARG_SERIAL)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}" RUN_SERIAL TRUE)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}")
  endif()
endfunction()

# Replaces the global operator new and delete to count allocations; linked only into the test
# binaries that check real-time code allocates nothing.
add_library(rad_test_counting_new OBJECT support/counting_new.cc)
target_include_directories(rad_test_counting_new PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(rad_test_counting_new PRIVATE rad_warnings)

foreach(folder controller sim hw scenarios docs bench fuzz cli python)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/CMakeLists.txt)
    add_subdirectory(${folder})
  endif()
endforeach()
