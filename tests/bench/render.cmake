# BM_RenderFrame: one 640x480 off-screen frame (scene update, render, HUD, read-back) per preset.
if(TARGET rad::render)
  rad_add_benchmark(render_bench SOURCES ${CMAKE_CURRENT_LIST_DIR}/render_bench.cc
    LIBS rad::render mujoco::mujoco)
endif()
