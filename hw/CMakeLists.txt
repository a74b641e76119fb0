# rad::hw: the real-time loop, the fault-injecting backend, the dry run, and (where libfranka is
# installed) the libfranka backend. Nothing here is needed by the controller or the simulator.
set(RAD_WITH_FRANKA AUTO CACHE STRING "Build the libfranka backend: AUTO (when found), ON, OFF")
set_property(CACHE RAD_WITH_FRANKA PROPERTY STRINGS AUTO ON OFF)

find_package(Threads REQUIRED)

add_library(rad_hw
  src/realtime_loop.cc
  src/lossy_backend.cc
  src/fault_backend.cc
  src/franka_config.cc
  src/fixed_pose.cc
  src/dry_run.cc
  src/hil.cc)
add_library(rad::hw ALIAS rad_hw)
target_include_directories(rad_hw PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rad_hw
  PUBLIC rad::controller Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json rad_warnings)
# The shipped robot settings and pose, the default of `rad hw` (scenarios/CMakeLists.txt).
set(RAD_HW_CONFIG_DIR ${CMAKE_CURRENT_SOURCE_DIR}/config PARENT_SCOPE)

set(rad_franka_found FALSE)
if(NOT RAD_WITH_FRANKA STREQUAL "OFF")
  find_package(Franka 0.9 QUIET)
  if(Franka_FOUND)
    set(rad_franka_found TRUE)
  elseif(RAD_WITH_FRANKA STREQUAL "ON")
    message(FATAL_ERROR
      "rad: RAD_WITH_FRANKA=ON but libfranka (0.9 or later) was not found. libfranka is not "
      "packaged in Debian: build and install it from https://github.com/frankaemika/libfranka, then "
      "pass -DCMAKE_PREFIX_PATH=<its install prefix>, or configure with -DRAD_WITH_FRANKA=AUTO.")
  endif()
endif()

set(RAD_HW_WITH_FRANKA ${rad_franka_found} PARENT_SCOPE)  # for radConfig.cmake
if(rad_franka_found)
  # The backend is part of rad_hw itself, so everything that links rad::hw gets it.
  target_sources(rad_hw PRIVATE franka/src/franka_backend.cc)
  target_include_directories(rad_hw PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/franka/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(rad_hw PRIVATE Franka::Franka)
  target_compile_definitions(rad_hw PUBLIC RAD_HW_WITH_FRANKA=1)
  message(STATUS "rad: libfranka ${Franka_VERSION} found: building the libfranka backend")
else()
  message(STATUS "rad: building without libfranka (RAD_WITH_FRANKA=${RAD_WITH_FRANKA}); "
                 "`rad hw --robot` is unavailable, `rad hw --dry-run` works")
endif()

# The robot's side of libfranka's network protocol (research interface 5), served from any
# ArmBackend: `rad sim serve` puts the simulated dressing world behind it. No libfranka needed.
add_library(rad_robot_server
  protocol/src/franka_wire.cc
  protocol/src/robot_server.cc)
add_library(rad::robot_server ALIAS rad_robot_server)
target_include_directories(rad_robot_server PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/protocol/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rad_robot_server
  PUBLIC rad::controller Threads::Threads
  PRIVATE rad_warnings)

# The model library the server hands to libfranka (franka::Robot::loadModel): libfranka 0.9's
# exported functions computed from the project's URDF, whose numbers a build-time tool writes
# into a header (so the library reads no file on the client's machine).
add_executable(rad_make_model_params protocol/model/make_model_params.cc)
target_link_libraries(rad_make_model_params PRIVATE rad_urdfdom)
set(rad_model_params_h ${CMAKE_CURRENT_BINARY_DIR}/model_params/panda_model_params.h)
add_custom_command(OUTPUT ${rad_model_params_h}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/model_params
  COMMAND rad_make_model_params ${RAD_MODELS_DIR}/panda.urdf ${rad_model_params_h}
  DEPENDS rad_make_model_params ${RAD_MODELS_DIR}/panda.urdf
  COMMENT "Panda model parameters from panda.urdf")
add_library(rad_panda_model SHARED protocol/model/panda_model.cc ${rad_model_params_h})
target_include_directories(rad_panda_model PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/model_params)
target_link_libraries(rad_panda_model PRIVATE Eigen3::Eigen)
set_target_properties(rad_panda_model PROPERTIES CXX_VISIBILITY_PRESET hidden
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
target_compile_definitions(rad_robot_server PUBLIC
  RAD_PANDA_MODEL_LIBRARY="$<TARGET_FILE:rad_panda_model>")
add_dependencies(rad_robot_server rad_panda_model)
# The state's end effector (m_ee, F_x_Cee, I_ee) is the same URDF hand.
target_sources(rad_robot_server PRIVATE ${rad_model_params_h})
target_include_directories(rad_robot_server PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/model_params)
install(TARGETS rad_panda_model LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
