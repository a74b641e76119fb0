# rad::speech: WAV input and the recognizer with Debian's en-us model (scripts/setup.sh installs
# it, espeak-ng and sox).
rad_add_test(speech_test
  SOURCES wav_test.cc recognizer_test.cc adaptation_test.cc endpointer_test.cc
  LIBS rad::speech)
# A replay whose participant speaks a recorded phrase.
if(TARGET rad::runner)
  rad_add_test(speech_replay_test
    SOURCES speech_replay_test.cc
    LIBS rad::speech rad::runner)
  target_compile_definitions(speech_replay_test PRIVATE
    RAD_SPOKEN_SCENARIO="${CMAKE_CURRENT_SOURCE_DIR}/spoken.yaml")
endif()
