if(NOT TARGET rad::render)
  return()
endif()

file(GLOB rad_render_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
rad_add_test(rad_render_test SOURCES ${rad_render_test_sources} LIBS rad::render rad::controller mujoco::mujoco
  LABELS render)

# The command-line tool renders a file-based model to a still, and refuses an unknown camera.
add_test(NAME rad_render_mjcf.still
  COMMAND rad_render_mjcf --model ${CMAKE_CURRENT_SOURCE_DIR}/tool_scene.xml --quality paper --hud
          --out ${CMAKE_CURRENT_BINARY_DIR}/tool_still.png)
add_test(NAME rad_render_mjcf.unknown_camera
  COMMAND rad_render_mjcf --model ${CMAKE_CURRENT_SOURCE_DIR}/tool_scene.xml --camera top
          --out ${CMAKE_CURRENT_BINARY_DIR}/tool_never.png)
set_tests_properties(rad_render_mjcf.still PROPERTIES LABELS render)
set_tests_properties(rad_render_mjcf.unknown_camera PROPERTIES LABELS render WILL_FAIL TRUE)

# A still of the full dressing scene at a snag shows the sleeve (needs the simulator too).
if(TARGET rad::sim)
  rad_add_test(rad_sleeve_still_test SOURCES sleeve_still.cc
    LIBS rad::sim rad::render rad::controller rad::hw LABELS render)
endif()
