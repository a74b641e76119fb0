# The `rad` program (build/bin/rad).
add_executable(rad app/main.cc app/nlu_command.cc)
target_link_libraries(rad PRIVATE rad::controller CLI11::CLI11 nlohmann_json::nlohmann_json rad_warnings)
target_compile_definitions(rad PRIVATE RAD_MODELS_DIR="${RAD_MODELS_DIR}")
