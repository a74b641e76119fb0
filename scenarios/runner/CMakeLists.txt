# rad::runner: replays trials with the simulator, the controller, the chatbot and the simulated
# participant, on N threads; one Session advances a trial in every mode (batch, chat, real time).
file(GLOB rad_runner_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
add_library(rad_runner ${rad_runner_sources})
add_library(rad::runner ALIAS rad_runner)
target_include_directories(rad_runner PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
find_package(Threads REQUIRED)
# rad::hw for the backend decorators (faults, the robot's model) and the real-time loop.
target_link_libraries(rad_runner
  PUBLIC rad::scenarios rad::sim rad::dialogue rad::render rad::controller rad::hw
  PRIVATE Threads::Threads rad_warnings)
