# rad::sim (plant/): the MuJoCo world, sleeve, snags, sensors and the simulated ArmBackend.
# rad::render (render/): off-screen OSMesa rendering, PNG stills and MP4 through ffmpeg.
foreach(part plant render)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
