# rad::scenarios: scenario files, metrics and result writers (no simulator needed).
file(GLOB rad_scenarios_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
add_library(rad_scenarios ${rad_scenarios_sources})
add_library(rad::scenarios ALIAS rad_scenarios)
target_include_directories(rad_scenarios PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rad_scenarios
  PUBLIC rad::controller yaml-cpp nlohmann_json::nlohmann_json
  PRIVATE rad_warnings)

if(TARGET rad::sim AND TARGET rad::dialogue AND TARGET rad::render AND TARGET rad::hw)
  add_subdirectory(runner)
endif()
add_subdirectory(ros)  # rad::ros, when ROS 1 is installed
if(RAD_PYTHON AND TARGET rad::runner)
  add_subdirectory(python)  # import rad
endif()

# The `rad` program (build/bin/rad). Each command group lives in app/<group>_command.cc.
file(GLOB rad_app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cc)
add_executable(rad ${rad_app_sources})
target_link_libraries(rad PRIVATE rad::controller CLI11::CLI11 nlohmann_json::nlohmann_json rad_warnings)
foreach(lib rad::dialogue rad::sim rad::render rad::scenarios rad::runner rad::hw rad::robot_server)
  if(TARGET ${lib})
    target_link_libraries(rad PRIVATE ${lib})
  endif()
endforeach()
target_compile_definitions(rad PRIVATE RAD_MODELS_DIR="${RAD_MODELS_DIR}" RAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RAD_HW_CONFIG_DIR="${RAD_HW_CONFIG_DIR}" RAD_VERSION="${PROJECT_VERSION}")
# rad nlu serve: Rasa's HTTP API (rad::nlu_server, on Debian's cpp-httplib).
target_link_libraries(rad PRIVATE rad::nlu_server)
# rad asr: speech in front of the chatbot (rad::speech), where PocketSphinx was found.
if(TARGET rad::speech)
  target_link_libraries(rad PRIVATE rad::speech)
  target_compile_definitions(rad PRIVATE RAD_WITH_SPEECH=1)
endif()
if(TARGET rad::ros)
  target_link_libraries(rad PRIVATE rad::ros)
  target_compile_definitions(rad PRIVATE RAD_HAVE_ROS=1)
endif()
