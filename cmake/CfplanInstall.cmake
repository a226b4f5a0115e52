include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

foreach(module core sampling graph planning)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${module}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
install(FILES ${PROJECT_BINARY_DIR}/generated/include/cfplan/core/version.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/cfplan/core)

install(TARGETS cfplan_core cfplan_sampling cfplan_graph cfplan_planning cfplan_all
  EXPORT cfplanTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS cfplan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

install(EXPORT cfplanTargets NAMESPACE cfplan:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cfplan)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/cfplanConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cfplanConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cfplan)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cfplanConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cfplanConfig.cmake ${PROJECT_BINARY_DIR}/cfplanConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/CfplanDependencies.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cfplan)
