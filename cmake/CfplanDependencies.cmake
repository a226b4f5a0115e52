# What the build needs (libraries, the cfplan tool, tests, benchmarks). All third-party
# dependencies come from Debian packages (see scripts/setup.sh and README.md). The installed
# package needs far less: cmake/cfplanConfig.cmake.in finds only what the exported libraries'
# link interfaces name.
# Beyond the mandated Eigen, Boost.Graph, OMPL, spdlog and GoogleTest (FCL, also on the list, is
# not used: the parts' own triangle hierarchies, core/src/triangle_bvh.h, do its job faster):
# - CGAL (header-only, Debian libcgal-dev 5.5): polygon-soup readers for OBJ, STL, OFF and PLY that
#   read text coordinates as double, as printed (assimp read them as float32); used by one .cc file;
# - yaml-cpp: scenario files, with line/column marks for error messages;
# - nlohmann-json: JSON output of every command (the cfplan tool and the tests only);
# - CLI11: subcommands, --help and option validation for the cfplan tool.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.71 REQUIRED COMPONENTS graph serialization filesystem system)
find_package(spdlog REQUIRED)
find_package(CGAL 5.5 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
# OMPL: the ValidStateSampler adapter (cfplan::sampling_ompl), the benchmark baseline
# (cfplan_bench_support) and `cfplan bench plan`.
find_package(ompl REQUIRED)
# std::thread for the graph generator's worker threads.
find_package(Threads REQUIRED)

include(CfplanOmplTarget)
