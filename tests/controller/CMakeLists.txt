file(GLOB controller_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
rad_add_test(controller_test
  SOURCES ${controller_test_sources}
  LIBS rad::controller rad_test_counting_new)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/dialogue/CMakeLists.txt)
  add_subdirectory(dialogue)
endif()

# The controller must not be able to see MuJoCo: a source that includes mujoco.h, compiled with
# the controller's own flags, has to fail on a poisoned name, while a control source with the same
# flags builds (check_poisoned_include.cmake), so no other build failure can pass the test.
foreach(check forbidden allowed)
  add_library(rad_controller_${check}_check OBJECT EXCLUDE_FROM_ALL ${check}_include_check.cc)
  target_compile_options(rad_controller_${check}_check PRIVATE
    $<TARGET_PROPERTY:rad_controller,COMPILE_OPTIONS>)
  target_link_libraries(rad_controller_${check}_check PRIVATE rad::controller)
endforeach()
add_test(NAME controller_cannot_include_mujoco
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_poisoned_include.cmake)

# And its link interface names no MuJoCo, OSMesa or libfranka library.
file(GENERATE OUTPUT ${PROJECT_BINARY_DIR}/controller_link_libraries.txt
  CONTENT "$<TARGET_PROPERTY:rad_controller,LINK_LIBRARIES>;$<TARGET_PROPERTY:rad_controller,INTERFACE_LINK_LIBRARIES>\n")
add_test(NAME controller_links_no_backend
  COMMAND ${CMAKE_COMMAND} -DFILE=${PROJECT_BINARY_DIR}/controller_link_libraries.txt
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_link_libraries.cmake)
if(TARGET rad::speech)
  add_subdirectory(speech)
endif()
