cfplan_add_module(NAME core
  PUBLIC_DEPS Eigen3::Eigen spdlog::spdlog
  PRIVATE_DEPS yaml-cpp Boost::boost Threads::Threads)
# CGAL (found in CfplanDependencies.cmake) is included by src/mesh_reader_cgal.cc alone. Its
# header-only readers need no CGAL library and none of CGAL::CGAL's kernel flags, and Debian's
# headers are on the default include path (adding /usr/include explicitly breaks #include_next).

# cfplan/core/version.h: the version of project() (cmake/version.h.in), generated into the
# build tree and installed with the public headers.
configure_file(${PROJECT_SOURCE_DIR}/cmake/version.h.in
  ${PROJECT_BINARY_DIR}/generated/include/cfplan/core/version.h @ONLY)
target_include_directories(cfplan_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated/include>)
