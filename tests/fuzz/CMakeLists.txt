# Fuzz targets. With RAD_FUZZ=ON (clang only) each is a libFuzzer program fuzz_<target> in
# build*/bin/; in every build the same entry points replay the seed corpus as a GoogleTest.
set(rad_fuzz_targets scenario controller_config nlu_data nlu_parse sim_config rasa_api robot_protocol
  person_link)
set(rad_fuzz_libs rad::scenarios rad::dialogue rad::sim rad::controller rad::robot_server rad::runner)

if(NOT TARGET rad::scenarios OR NOT TARGET rad::dialogue OR NOT TARGET rad::sim OR
   NOT TARGET rad::runner)
  return()
endif()
# Audio input, where speech recognition is built.
if(TARGET rad::speech)
  list(APPEND rad_fuzz_targets audio)
  list(APPEND rad_fuzz_libs rad::speech)
endif()

set(rad_fuzz_sources)
foreach(t ${rad_fuzz_targets})
  list(APPEND rad_fuzz_sources ${CMAKE_CURRENT_SOURCE_DIR}/${t}_fuzz.cc)
endforeach()

rad_add_test(fuzz_corpus_test
  SOURCES corpus_replay_test.cc ${rad_fuzz_sources}
  LIBS ${rad_fuzz_libs}
  LABELS fuzz)
target_compile_definitions(fuzz_corpus_test PRIVATE
  RAD_FUZZ_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/corpus")
if(TARGET rad::speech)
  target_compile_definitions(fuzz_corpus_test PRIVATE RAD_FUZZ_AUDIO)
endif()

if(RAD_FUZZ)
  foreach(t ${rad_fuzz_targets})
    add_executable(fuzz_${t} ${t}_fuzz.cc)
    target_link_libraries(fuzz_${t} PRIVATE ${rad_fuzz_libs} rad_warnings)
    target_compile_definitions(fuzz_${t} PRIVATE RAD_FUZZ_LIBFUZZER RAD_MODELS_DIR="${RAD_MODELS_DIR}")
    target_compile_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
