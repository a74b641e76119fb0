# `cmake --install BUILD [--prefix DIR]`: rad as a CMake package. Headers go to include/rad/,
# the static libraries to lib/, the models (scene, sleeve, dialogue data, properties) to
# share/rad/models, and radConfig.cmake to lib/cmake/rad, so another project can write
#   find_package(rad 0.1 REQUIRED)
#   target_link_libraries(app PRIVATE rad::controller rad::sim)
# and reads the models from ${rad_MODELS_DIR}. The rad program goes to bin/, and what it reads
# (models, robot settings, plot scripts, the paper's trial sets and figures) to share/rad.
include(CMakePackageConfigHelpers)

set(rad_install_cmakedir ${CMAKE_INSTALL_LIBDIR}/cmake/rad)
set(rad_exported rad_controller rad_dialogue rad_nlu_server rad_sim rad_render rad_scenarios rad_runner rad_hw)
foreach(target IN LISTS rad_exported)
  if(TARGET ${target})
    string(REPLACE "rad_" "" short ${target})
    set_target_properties(${target} PROPERTIES EXPORT_NAME ${short})
    list(APPEND rad_installed ${target})
  endif()
endforeach()
# Linked privately by the static libraries, so the export names them (link-only: the warning
# flags never reach a consumer's compile lines).
set_target_properties(rad_warnings PROPERTIES EXPORT_NAME warnings)
set_target_properties(rad_urdfdom PROPERTIES EXPORT_NAME urdfdom)
install(TARGETS ${rad_installed} rad_warnings rad_urdfdom
  EXPORT radTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
if(TARGET rad)
  install(TARGETS rad RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

foreach(dir controller/include controller/dialogue/include controller/dialogue/server/include
            sim/plant/include sim/render/include scenarios/include scenarios/runner/include
            hw/include)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir}/rad DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
if(RAD_HW_WITH_FRANKA)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/hw/franka/include/rad DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endif()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/rad/models)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/hw/config/ DESTINATION ${CMAKE_INSTALL_DATADIR}/rad/hw)
# What the installed program reads when its source tree is gone (scenarios/app/data_paths.h).
install(PROGRAMS ${PROJECT_SOURCE_DIR}/scripts/plot_trial.py ${PROJECT_SOURCE_DIR}/scripts/plot_study.py
  DESTINATION ${CMAKE_INSTALL_DATADIR}/rad/scripts)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios/paper/ DESTINATION ${CMAKE_INSTALL_DATADIR}/rad/paper)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios/emergent/ DESTINATION ${CMAKE_INSTALL_DATADIR}/rad/emergent)
install(FILES ${PROJECT_SOURCE_DIR}/results/reference/paper.yaml
  DESTINATION ${CMAKE_INSTALL_DATADIR}/rad/reference)

# Whether the archives need libfranka, for the config file.
if(RAD_HW_WITH_FRANKA)
  set(rad_with_franka ON)
else()
  set(rad_with_franka OFF)
endif()
install(EXPORT radTargets NAMESPACE rad:: DESTINATION ${rad_install_cmakedir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/radConfig.cmake.in
  ${PROJECT_BINARY_DIR}/radConfig.cmake
  INSTALL_DESTINATION ${rad_install_cmakedir}
  PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/radConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/radConfig.cmake ${PROJECT_BINARY_DIR}/radConfigVersion.cmake
  DESTINATION ${rad_install_cmakedir})
