# rad::controller: pure control logic. It links only Eigen, urdfdom and yaml-cpp; every source is
# compiled with forbid_backends.h force-included, so MuJoCo, OSMesa and libfranka declarations
# cannot compile inside it.
file(GLOB rad_controller_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/src/verification/*.cc)
add_library(rad_controller ${rad_controller_sources})
add_library(rad::controller ALIAS rad_controller)
target_include_directories(rad_controller PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_options(rad_controller PRIVATE -include ${CMAKE_CURRENT_SOURCE_DIR}/forbid_backends.h)
target_link_libraries(rad_controller
  PUBLIC Eigen3::Eigen yaml-cpp
  PRIVATE rad_urdfdom rad_warnings)

# rad::dialogue: the chatbot (intent recognition and the dressing dialogue), beside the controller.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/dialogue/CMakeLists.txt)
  add_subdirectory(dialogue)
endif()

# rad::speech: offline speech recognition in front of the chatbot, where PocketSphinx is found.
if(TARGET rad::dialogue)
  add_subdirectory(speech)
endif()
