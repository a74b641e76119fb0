# Runs `rad validate` on a file with a misspelt key: exit code 2 and a file:line:column message.
execute_process(COMMAND ${RAD} validate ${BAD} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "rad validate exited with ${rc}, expected 2:\n${out}${err}")
endif()
if(NOT err MATCHES "bad_scenario.yaml:6:[0-9]+: .*stifness_n_per_m")
  message(FATAL_ERROR "no file:line:column message naming the key:\n${err}")
endif()
