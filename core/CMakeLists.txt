cfplan_add_module(NAME core
  PUBLIC_DEPS Eigen3::Eigen spdlog::spdlog
  PRIVATE_DEPS yaml-cpp Boost::boost)
# CGAL (found in CfplanDependencies.cmake) is included by src/mesh_reader_cgal.cc alone. Its
# header-only readers need no CGAL library and none of CGAL::CGAL's kernel flags, and Debian's
# headers are on the default include path (adding /usr/include explicitly breaks #include_next).
