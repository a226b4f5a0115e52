# OMPL 1.5.2's package config defines no imported target (only OMPL_INCLUDE_DIRS and
# OMPL_LIBRARIES, which also need Boost serialization, filesystem and system): wrap it once in
# ompl::ompl. Included after find_package(ompl) and find_package(Boost COMPONENTS serialization
# filesystem system), by the build (CfplanDependencies.cmake) and, installed, by the package
# config for its component sampling_ompl.
if(NOT TARGET ompl::ompl)
  add_library(ompl::ompl INTERFACE IMPORTED)
  set_target_properties(ompl::ompl PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${OMPL_LIBRARIES};Boost::serialization;Boost::filesystem;Boost::system")
endif()
