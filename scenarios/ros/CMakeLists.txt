# rad::ros: trial records as ROS 1 bags (rad run --rosbag), with Debian's ROS 1 message packages.
# Built when they are found (RAD_WITH_ROS).
set(RAD_WITH_ROS AUTO CACHE STRING "Build the ROS 1 bag writer: AUTO (when found), ON, OFF")
set_property(CACHE RAD_WITH_ROS PROPERTY STRINGS AUTO ON OFF)
if(RAD_WITH_ROS STREQUAL "OFF")
  return()
endif()

# The messages' generated headers and their serialization; the bag format itself is written here
# (src/bag_writer.cc), so rosbag's library is not needed.
pkg_check_modules(RAD_ROS_MSGS QUIET IMPORTED_TARGET GLOBAL
  sensor_msgs geometry_msgs std_msgs tf2_msgs roscpp_serialization)
if(NOT RAD_ROS_MSGS_FOUND)
  if(RAD_WITH_ROS STREQUAL "ON")
    message(FATAL_ERROR "rad: RAD_WITH_ROS=ON but ROS 1's message packages were not found. "
      "Install the Debian packages libsensor-msgs-dev libgeometry-msgs-dev libstd-msgs-dev "
      "libtf2-msgs-dev libroscpp-core-dev (./scripts/setup.sh does).")
  endif()
  message(STATUS "rad: building without ROS 1 (RAD_WITH_ROS=${RAD_WITH_ROS}); rad run --rosbag is unavailable")
  return()
endif()

# The ROS translation unit, as C++17 (see src/bag_writer.h).
add_library(rad_ros_bag STATIC src/bag_writer.cc)
set_target_properties(rad_ros_bag PROPERTIES CXX_STANDARD 17 POSITION_INDEPENDENT_CODE ON)
target_link_libraries(rad_ros_bag PRIVATE PkgConfig::RAD_ROS_MSGS)

add_library(rad_ros src/trial_bag.cc)
add_library(rad::ros ALIAS rad_ros)
target_include_directories(rad_ros PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rad_ros PUBLIC rad::scenarios PRIVATE rad_ros_bag rad_warnings)
message(STATUS "rad: ROS 1 message packages found: building rad::ros (rad run --rosbag)")
