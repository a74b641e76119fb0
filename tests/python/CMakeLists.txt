# `import rad` from Debian's /usr/bin/python3 against this build (tests/python/test_rad.py).
# Without the module (no pybind11, or a sanitizer build) the test stays registered and says why.
if(TARGET rad_python)
  add_test(NAME python_module
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_rad.py -v)
  set_tests_properties(python_module PROPERTIES LABELS "python;runner" TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;RAD=$<TARGET_FILE:rad>;RAD_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
else()
  if(RAD_SANITIZE OR RAD_FUZZ)
    set(rad_python_why "an instrumented module cannot load into the system python3")
  else()
    set(rad_python_why "pybind11 or Python 3's headers were not found (RAD_WITH_PYTHON)")
  endif()
  # The reason is passed as an argument, so no quoting of it matters.
  add_test(NAME python_module
    COMMAND sh -c "echo \"SKIP: no Python module: $1\"; exit 77" sh "${rad_python_why}")
  set_tests_properties(python_module PROPERTIES LABELS python SKIP_RETURN_CODE 77)
endif()
