# The command-line tool: parses arguments, calls the library, prints, sets exit codes.
file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(cfplan ${app_sources})
target_link_libraries(cfplan PRIVATE cfplan_all CLI11::CLI11 nlohmann_json::nlohmann_json)

if(CFPLAN_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
