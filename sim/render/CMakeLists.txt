# rad::render: off-screen OSMesa rendering of any mjModel/mjData, a HUD overlay, PNG stills (zlib)
# and H.264 MP4 clips through the ffmpeg program. It only reads the simulation state.
find_package(ZLIB QUIET)
if(NOT ZLIB_FOUND)
  message(FATAL_ERROR "rad: zlib was not found. Install the Debian package 'zlib1g-dev'.")
endif()

file(GLOB rad_render_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
add_library(rad_render ${rad_render_sources})
add_library(rad::render ALIAS rad_render)
target_include_directories(rad_render PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_definitions(rad_render PRIVATE RAD_MODELS_DIR="${RAD_MODELS_DIR}")
target_link_libraries(rad_render
  PUBLIC mujoco::mujoco
  PRIVATE PkgConfig::OSMesa ZLIB::ZLIB rad::controller rad_warnings)

# rad_render_mjcf: a still or a clip of any MJCF file, for checking scenes and cameras by eye.
add_executable(rad_render_mjcf ${CMAKE_CURRENT_SOURCE_DIR}/tools/render_mjcf.cc)
target_link_libraries(rad_render_mjcf PRIVATE rad::render rad::controller CLI11::CLI11 rad_warnings)
