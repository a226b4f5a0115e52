# All third-party dependencies come from Debian packages (see scripts/setup.sh and README.md).
# Beyond the mandated Eigen, Boost.Graph, OMPL, FCL, spdlog and GoogleTest:
# - CGAL (header-only, Debian libcgal-dev 5.5): polygon-soup readers for OBJ, STL, OFF and PLY that
#   read text coordinates as double, as printed (assimp read them as float32); used by one .cc file;
# - yaml-cpp: scenario files, with line/column marks for error messages;
# - nlohmann-json: JSON output of every command;
# - CLI11: subcommands, --help and option validation for the cfplan tool.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.71 REQUIRED COMPONENTS graph serialization filesystem system)
find_package(fcl REQUIRED)
find_package(spdlog REQUIRED)
find_package(CGAL 5.5 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(ompl REQUIRED)

# OMPL 1.5.2's package config defines no imported target: wrap it once.
if(NOT TARGET ompl::ompl)
  add_library(ompl::ompl INTERFACE IMPORTED)
  set_target_properties(ompl::ompl PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${OMPL_LIBRARIES};Boost::serialization;Boost::filesystem;Boost::system")
endif()

