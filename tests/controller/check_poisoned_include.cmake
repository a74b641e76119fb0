# controller_cannot_include_mujoco: the controller's flags must accept an allowed source and
# reject a MuJoCo include because of the poisoned name (not for any other build failure).
#   cmake -DBUILD_DIR=... -P check_poisoned_include.cmake
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD_DIR} --target rad_controller_allowed_check
                RESULT_VARIABLE allowed_rc OUTPUT_VARIABLE allowed_out ERROR_VARIABLE allowed_err)
if(NOT allowed_rc EQUAL 0)
  message(FATAL_ERROR "the control source does not build with the controller's flags, so the "
                      "forbidden check proves nothing:\n${allowed_out}${allowed_err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD_DIR} --target rad_controller_forbidden_check
                RESULT_VARIABLE forbidden_rc OUTPUT_VARIABLE forbidden_out ERROR_VARIABLE forbidden_err)
if(forbidden_rc EQUAL 0)
  message(FATAL_ERROR "a source including mujoco.h compiled with the controller's flags")
endif()
if(NOT "${forbidden_out}${forbidden_err}" MATCHES "poisoned")
  message(FATAL_ERROR "the MuJoCo include failed, but not on a poisoned name:\n"
                      "${forbidden_out}${forbidden_err}")
endif()
message(STATUS "a MuJoCo include fails on a poisoned name; the control source builds")
