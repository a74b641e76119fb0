# rad::runner: replays trials with the simulator, the controller, the chatbot and the simulated
# participant, on N threads.
file(GLOB rad_runner_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
if(NOT TARGET rad::hw)
  list(FILTER rad_runner_sources EXCLUDE REGEX "realtime_trial\\.cc$")
endif()
add_library(rad_runner ${rad_runner_sources})
add_library(rad::runner ALIAS rad_runner)
target_include_directories(rad_runner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(Threads REQUIRED)
target_link_libraries(rad_runner
  PUBLIC rad::scenarios rad::sim rad::dialogue rad::render rad::controller
  PRIVATE Threads::Threads rad_warnings)
if(TARGET rad::hw)
  target_link_libraries(rad_runner PUBLIC rad::hw)
  target_compile_definitions(rad_runner PUBLIC RAD_RUNNER_WITH_HW)
endif()
