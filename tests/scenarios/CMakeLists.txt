file(GLOB scenarios_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
rad_add_test(scenarios_test
  SOURCES ${scenarios_test_sources}
  LIBS rad::scenarios)

# The command line: the paper's sets validate (exit 0); a broken file gives exit 2 and its
# location.
if(TARGET rad)
  file(GLOB paper_sets ${PROJECT_SOURCE_DIR}/scenarios/paper/*.yaml)
  add_test(NAME rad_validate_paper_sets COMMAND rad validate ${paper_sets})
  file(GLOB emergent_sets ${PROJECT_SOURCE_DIR}/scenarios/emergent/*.yaml)
  add_test(NAME rad_validate_emergent_sets COMMAND rad validate ${emergent_sets})
  add_test(NAME rad_validate_reports_location
    COMMAND ${CMAKE_COMMAND} -DRAD=$<TARGET_FILE:rad>
            -DBAD=${CMAKE_CURRENT_SOURCE_DIR}/data/bad_scenario.yaml
            -P ${CMAKE_CURRENT_SOURCE_DIR}/validate_cli.cmake)
endif()
if(TARGET rad::runner)
  add_subdirectory(runner)
endif()

if(TARGET rad::runner)
  add_subdirectory(faults)
endif()
