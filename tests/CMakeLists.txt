find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB test_utility_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_utilities/*.cc)
add_library(cfplan_test_utilities STATIC ${test_utility_sources})
target_include_directories(cfplan_test_utilities PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cfplan_test_utilities PUBLIC cfplan_all GTest::gtest GTest::gmock nlohmann_json::nlohmann_json)
target_compile_definitions(cfplan_test_utilities PUBLIC
  CFPLAN_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  CFPLAN_BINARY="$<TARGET_FILE:cfplan>")

# One test executable per module: tests/<module>/*_test.cc.
foreach(module core sampling graph planning apps)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cc)
  if(sources)
    add_executable(${module}_tests ${sources})
    target_link_libraries(${module}_tests PRIVATE cfplan_test_utilities GTest::gtest_main)
    if(module STREQUAL "apps")
      add_dependencies(${module}_tests cfplan)
    endif()
    gtest_discover_tests(${module}_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${module})
  endif()
endforeach()
# White-box tests of private units: cfplan_core's acceleration structures (core/src/*.h) and the
# sampler's event search (sampling/src/contact_events.h).
target_include_directories(core_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
target_include_directories(sampling_tests PRIVATE ${PROJECT_SOURCE_DIR}/sampling/src)
# tests/sampling/ompl_sampling_test.cc: the OMPL adapter and the benchmark baseline, through OMPL's
# own headers (the only test source that includes them); two_pc_test.cc: the paper's examples.
target_link_libraries(sampling_tests PRIVATE cfplan_sampling_ompl cfplan_bench_support ompl::ompl)

# `cfplan view` (CLI, headless Chromium, page sizes) and the Python bindings (pytest).
add_subdirectory(viewer)
if(TARGET cfplan_python)
  add_subdirectory(python)
endif()
# Fuzz targets' inputs, and the replay of their committed corpus and regressions.
add_subdirectory(fuzz)

# find_package(cfplan) from an installed tree, in a separate consumer project.
if(NOT CFPLAN_SANITIZE)
  add_test(NAME cmake_consumer
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
            -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/cmake_consumer
            -DWORK_DIR=${PROJECT_BINARY_DIR}/cmake_consumer
            -DDATA_DIR=${PROJECT_SOURCE_DIR}/data -DVERSION=${PROJECT_VERSION}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake_consumer/run.cmake)
  set_tests_properties(cmake_consumer PROPERTIES LABELS install TIMEOUT 600)
endif()
