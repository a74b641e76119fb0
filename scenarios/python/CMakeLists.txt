# `import rad`: build/python/rad.cpython-*.so; `PYTHONPATH=build/python /usr/bin/python3`.
# NO_EXTRAS: no LTO (the static libraries are not built for it) and no stripping.
pybind11_add_module(rad_python MODULE NO_EXTRAS rad_module.cc)
set_target_properties(rad_python PROPERTIES OUTPUT_NAME rad
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(rad_python PRIVATE rad::runner rad::scenarios rad::dialogue rad_warnings)
target_compile_definitions(rad_python PRIVATE RAD_MODELS_DIR="${RAD_MODELS_DIR}"
  RAD_VERSION="${PROJECT_VERSION}")
message(STATUS "rad: pybind11 found: building the Python module (import rad)")
