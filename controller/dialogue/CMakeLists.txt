# rad::dialogue: the chatbot beside the controller. Rasa-format training data, an intent classifier
# trained at load, and the dialogue manager that turns text into controller requests and controller
# events into replies. No MuJoCo: it links the controller's value types and YAML reader only.
file(GLOB rad_dialogue_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
add_library(rad_dialogue ${rad_dialogue_sources})
add_library(rad::dialogue ALIAS rad_dialogue)
target_include_directories(rad_dialogue PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rad_dialogue
  PUBLIC rad::controller yaml-cpp nlohmann_json::nlohmann_json
  PRIVATE rad_warnings)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/server/CMakeLists.txt)
  add_subdirectory(server)
endif()
