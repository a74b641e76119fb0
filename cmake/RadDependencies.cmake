# Every dependency comes from a Debian package; a missing one stops configuration and names the
# package to install (scripts/setup.sh installs them all).
function(rad_require package debian_package)
  find_package(${package} ${ARGN} QUIET)
  if(NOT ${package}_FOUND)
    message(FATAL_ERROR
      "rad: ${package} was not found. Install the Debian package '${debian_package}' "
      "(apt-get install ${debian_package}), or run ./scripts/setup.sh, which installs everything rad needs.")
  endif()
endfunction()

rad_require(Eigen3 libeigen3-dev 3.3 NO_MODULE)
rad_require(urdfdom liburdfdom-dev)
rad_require(yaml-cpp libyaml-cpp-dev)
rad_require(mujoco libmujoco-dev 2.2)
rad_require(nlohmann_json nlohmann-json3-dev 3)
rad_require(CLI11 libcli11-dev)
rad_require(fmt libfmt-dev)

find_package(PkgConfig QUIET)
if(NOT PkgConfig_FOUND)
  message(FATAL_ERROR "rad: pkg-config was not found. Install the Debian package 'pkg-config'.")
endif()
pkg_check_modules(OSMesa QUIET IMPORTED_TARGET osmesa)
if(NOT OSMesa_FOUND)
  message(FATAL_ERROR "rad: OSMesa was not found. Install the Debian package 'libosmesa6-dev'.")
endif()

pkg_check_modules(HTTPLIB QUIET IMPORTED_TARGET cpp-httplib)
if(NOT HTTPLIB_FOUND)
  message(FATAL_ERROR "rad: cpp-httplib was not found. Install the Debian package 'libcpp-httplib-dev'.")
endif()

if(RAD_BUILD_TESTS)
  rad_require(GTest libgtest-dev)
endif()
if(RAD_BUILD_BENCHMARKS)
  rad_require(benchmark libbenchmark-dev)
endif()

# urdfdom's variables do not leave rad_require's function scope, but its imported targets do:
# wrap the model parser (which brings console_bridge and tinyxml) in one target.
if(NOT TARGET rad_urdfdom)
  add_library(rad_urdfdom INTERFACE)
  target_link_libraries(rad_urdfdom INTERFACE urdfdom::urdfdom_model)
endif()
