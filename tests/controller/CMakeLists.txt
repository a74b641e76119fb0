file(GLOB controller_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
rad_add_test(controller_test
  SOURCES ${controller_test_sources}
  LIBS rad::controller)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/dialogue/CMakeLists.txt)
  add_subdirectory(dialogue)
endif()

# The controller must not be able to see MuJoCo: a source that includes mujoco.h, compiled with
# the controller's own flags, has to fail.
add_library(rad_controller_forbidden_check OBJECT EXCLUDE_FROM_ALL forbidden_include_check.cc)
target_compile_options(rad_controller_forbidden_check PRIVATE
  $<TARGET_PROPERTY:rad_controller,COMPILE_OPTIONS>)
target_link_libraries(rad_controller_forbidden_check PRIVATE rad::controller)
add_test(NAME controller_cannot_include_mujoco
  COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target rad_controller_forbidden_check)
set_tests_properties(controller_cannot_include_mujoco PROPERTIES WILL_FAIL TRUE)

# And its link interface names no MuJoCo, OSMesa or libfranka library.
file(GENERATE OUTPUT ${PROJECT_BINARY_DIR}/controller_link_libraries.txt
  CONTENT "$<TARGET_PROPERTY:rad_controller,LINK_LIBRARIES>;$<TARGET_PROPERTY:rad_controller,INTERFACE_LINK_LIBRARIES>\n")
add_test(NAME controller_links_no_backend
  COMMAND ${CMAKE_COMMAND} -DFILE=${PROJECT_BINARY_DIR}/controller_link_libraries.txt
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_link_libraries.cmake)
