find_package(Threads REQUIRED)
file(GLOB dialogue_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
rad_add_test(dialogue_test
  SOURCES ${dialogue_test_sources}
  LIBS rad::dialogue nlohmann_json::nlohmann_json Threads::Threads)

# The command line: `rad nlu parse` reads stdin lines and answers one JSON object per line.
if(TARGET rad)
  add_test(NAME dialogue_cli_nlu_parse
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/nlu_parse_cli.sh $<TARGET_FILE:rad>)
  add_test(NAME dialogue_cli_nlu_evaluate
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/nlu_evaluate_cli.sh $<TARGET_FILE:rad>
            ${RAD_MODELS_DIR}/dialogue ${PROJECT_BINARY_DIR}/tests)
endif()
