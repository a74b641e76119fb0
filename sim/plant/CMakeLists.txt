# rad::sim: the MuJoCo dressing world (Panda, seated person, sleeve, snags), its sensors and the
# simulated ArmBackend.
file(GLOB rad_sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
add_library(rad_sim ${rad_sim_sources})
add_library(rad::sim ALIAS rad_sim)
target_include_directories(rad_sim PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rad_sim
  PUBLIC rad::controller mujoco::mujoco yaml-cpp Eigen3::Eigen
  PRIVATE rad_warnings)
