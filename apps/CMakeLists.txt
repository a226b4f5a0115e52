# The command-line tool: parses arguments, calls the library, prints, sets exit codes.
# Commands register themselves (apps/command_registry.h): one file per command, globbed here.
file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(cfplan ${app_sources})
target_link_libraries(cfplan PRIVATE cfplan_all CLI11::CLI11 nlohmann_json::nlohmann_json)
# `cfplan bench sample`: the paper's Table 2 examples and the OMPL baseline (sampling/bench/).
target_link_libraries(cfplan PRIVATE cfplan_bench_support)
# Default of `cfplan bench --data` (the source tree's data folder).
target_compile_definitions(cfplan PRIVATE CFPLAN_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
# `cfplan view`: the browser viewer's files (apps/viewer/) embedded as generated source.
include(viewer/viewer_assets.cmake)

# `import cfplan`: the Python bindings (apps/python/).
if(CFPLAN_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(CFPLAN_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

# `cfplan bench plan` runs OMPL's RRTConnect beside cfplan (apps/bench_plan.cc).
target_link_libraries(cfplan PRIVATE ompl::ompl)
