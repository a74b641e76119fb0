if(NOT TARGET rad::render)
  return()
endif()

file(GLOB rad_render_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
rad_add_test(rad_render_test SOURCES ${rad_render_test_sources} LIBS rad::render rad::controller mujoco::mujoco
  LABELS render)
