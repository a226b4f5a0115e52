# All third-party dependencies come from Debian packages (see scripts/setup.sh and README.md).
# Beyond the mandated Eigen, Boost.Graph, OMPL, FCL, spdlog and GoogleTest:
# - assimp: one maintained reader for OBJ, ASCII/binary STL, OFF and PLY (no hand-written parsers);
# - yaml-cpp: scenario files, with line/column marks for error messages;
# - nlohmann-json: JSON output of every command;
# - CLI11: subcommands, --help and option validation for the cfplan tool.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.71 REQUIRED COMPONENTS graph serialization filesystem system)
find_package(fcl REQUIRED)
find_package(spdlog REQUIRED)
find_package(assimp REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(ompl REQUIRED)
# std::thread for the graph generator's worker threads.
find_package(Threads REQUIRED)

# OMPL 1.5.2's package config defines no imported target: wrap it once.
if(NOT TARGET ompl::ompl)
  add_library(ompl::ompl INTERFACE IMPORTED)
  set_target_properties(ompl::ompl PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${OMPL_LIBRARIES};Boost::serialization;Boost::filesystem;Boost::system")
endif()

# assimp 5.2 exports the target assimp::assimp.
if(NOT TARGET assimp::assimp)
  add_library(assimp::assimp INTERFACE IMPORTED)
  set_target_properties(assimp::assimp PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${ASSIMP_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${ASSIMP_LIBRARIES}")
endif()
