# rad::controller: pure control logic. It links only Eigen, urdfdom and yaml-cpp; every source is
# compiled with forbid_backends.h force-included, so MuJoCo, OSMesa and libfranka declarations
# cannot compile inside it.
add_library(rad_controller
  src/config_error.cc
  src/yaml_reader.cc
)
add_library(rad::controller ALIAS rad_controller)
target_include_directories(rad_controller PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(rad_controller PRIVATE -include ${CMAKE_CURRENT_SOURCE_DIR}/forbid_backends.h)
target_link_libraries(rad_controller
  PUBLIC Eigen3::Eigen yaml-cpp
  PRIVATE rad_urdfdom rad_warnings)
target_compile_definitions(rad_controller PUBLIC EIGEN_MPL2_ONLY)
