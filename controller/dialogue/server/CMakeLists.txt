# rad::nlu_server: the chatbot behind Rasa's HTTP API (RasaApi) on Debian's cpp-httplib, for
# `rad nlu serve` and its benchmark. Kept apart so rad::dialogue needs no HTTP library.
add_library(rad_nlu_server src/nlu_server.cc)
add_library(rad::nlu_server ALIAS rad_nlu_server)
target_include_directories(rad_nlu_server PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rad_nlu_server
  PUBLIC rad::dialogue
  PRIVATE PkgConfig::HTTPLIB nlohmann_json::nlohmann_json rad_warnings)
