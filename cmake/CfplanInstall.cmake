# The installed package: the libraries' headers and targets, a package config that finds only
# what their link interfaces name (cmake/cfplanConfig.cmake.in), and the cfplan tool. Not
# installed: cfplan_bench_support (sampling/bench/), the tests and the benchmarks.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
include(CfplanPackageDependencies)

foreach(module core sampling sampling/ompl graph planning)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${module}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
install(FILES ${PROJECT_BINARY_DIR}/generated/include/cfplan/core/version.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/cfplan/core)

set(cfplan_libraries cfplan_core cfplan_sampling cfplan_graph cfplan_planning)
install(TARGETS ${cfplan_libraries} cfplan_all
  EXPORT cfplanTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The OMPL adapter in its own export set, loaded by the config only for component sampling_ompl.
install(TARGETS cfplan_sampling_ompl
  EXPORT cfplanSamplingOmplTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS cfplan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

set(cfplan_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/cfplan)
install(EXPORT cfplanTargets NAMESPACE cfplan:: DESTINATION ${cfplan_cmake_dir})
install(EXPORT cfplanSamplingOmplTargets NAMESPACE cfplan:: DESTINATION ${cfplan_cmake_dir})

# The config's find_dependency() calls, from the exported link interfaces (static libraries, the
# default, carry their private dependencies there too).
cfplan_package_dependencies(CFPLAN_PACKAGE_DEPENDENCIES ${cfplan_libraries})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/cfplanConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cfplanConfig.cmake
  INSTALL_DESTINATION ${cfplan_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cfplanConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cfplanConfig.cmake ${PROJECT_BINARY_DIR}/cfplanConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/CfplanOmplTarget.cmake
  DESTINATION ${cfplan_cmake_dir})
