file(GLOB scenarios_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
rad_add_test(scenarios_test
  SOURCES ${scenarios_test_sources}
  LIBS rad::scenarios)
