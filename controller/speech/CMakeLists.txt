# rad::speech: speech in front of the chatbot, offline (PocketSphinx and its en-us model from
# Debian). Built when pkg-config finds PocketSphinx; without it `rad asr` says so.
find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(RAD_POCKETSPHINX pocketsphinx)
endif()
if(NOT RAD_POCKETSPHINX_FOUND)
  message(STATUS "rad: PocketSphinx not found (libpocketsphinx-dev): no rad::speech")
  return()
endif()
add_library(rad_speech src/wav.cc src/dictionary.cc src/recognizer.cc src/adaptation.cc
  src/endpointer.cc src/stream.cc src/model_files.cc
  src/synthesis.cc)
add_library(rad::speech ALIAS rad_speech)
target_include_directories(rad_speech PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Debian's .pc names an include folder it does not ship: keep the ones that exist.
set(rad_pocketsphinx_includes)
foreach(dir ${RAD_POCKETSPHINX_INCLUDE_DIRS})
  if(IS_DIRECTORY ${dir})
    list(APPEND rad_pocketsphinx_includes ${dir})
  endif()
endforeach()
target_include_directories(rad_speech SYSTEM PRIVATE ${rad_pocketsphinx_includes})
target_link_libraries(rad_speech
  PUBLIC rad::dialogue
  PRIVATE Eigen3::Eigen
  PRIVATE ${RAD_POCKETSPHINX_LIBRARIES} rad_warnings)
