# rad::ros: trial records as ROS 1 bags (rad run --rosbag) and a session as a live ROS 1 node
# (rad ros), with Debian's ROS 1 packages. Built when they are found (RAD_WITH_ROS).
set(RAD_WITH_ROS AUTO CACHE STRING "Build the ROS 1 bag writer and node: AUTO (when found), ON, OFF")
set_property(CACHE RAD_WITH_ROS PROPERTY STRINGS AUTO ON OFF)
if(RAD_WITH_ROS STREQUAL "OFF")
  return()
endif()

# The messages' generated headers and their serialization; the bag format itself is written here
# (src/bag_writer.cc), so rosbag's library is not needed. roscpp is for the live node.
pkg_check_modules(RAD_ROS QUIET IMPORTED_TARGET GLOBAL
  roscpp sensor_msgs geometry_msgs std_msgs tf2_msgs roscpp_serialization)
if(NOT RAD_ROS_FOUND)
  if(RAD_WITH_ROS STREQUAL "ON")
    message(FATAL_ERROR "rad: RAD_WITH_ROS=ON but ROS 1's packages were not found. "
      "Install the Debian packages libroscpp-dev libsensor-msgs-dev libgeometry-msgs-dev "
      "libstd-msgs-dev libtf2-msgs-dev (./scripts/setup.sh does).")
  endif()
  message(STATUS "rad: building without ROS 1 (RAD_WITH_ROS=${RAD_WITH_ROS}); rad ros and rad run --rosbag are unavailable")
  return()
endif()

# The ROS translation units, as C++17 (see src/bag_writer.h).
add_library(rad_ros_cxx17 STATIC src/bag_writer.cc src/messages.cc src/node_link.cc)
set_target_properties(rad_ros_cxx17 PROPERTIES CXX_STANDARD 17 POSITION_INDEPENDENT_CODE ON)
target_link_libraries(rad_ros_cxx17 PRIVATE PkgConfig::RAD_ROS)

add_library(rad_ros src/trial_bag.cc src/live_node.cc src/convert.cc)
add_library(rad::ros ALIAS rad_ros)
target_include_directories(rad_ros PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rad_ros PUBLIC rad::scenarios PRIVATE rad_ros_cxx17 rad_warnings)
message(STATUS "rad: ROS 1 found: building rad::ros (rad ros, rad run --rosbag)")
