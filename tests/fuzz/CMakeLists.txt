# Fuzzing (issue 13): the inputs of cfplan's parsers (fuzz_inputs.h), one libFuzzer executable
# per target with -DCFPLAN_FUZZ=ON (clang, ASan+UBSan; scripts/fuzz.sh builds and runs them),
# and a replay test of the committed corpus and regression inputs in every test build.
set(cfplan_fuzz_targets scenario mesh_obj mesh_stl_ascii mesh_stl_binary mesh_off mesh_ply cf pose)

add_library(cfplan_fuzz_inputs STATIC fuzz_inputs.cc)
target_link_libraries(cfplan_fuzz_inputs PUBLIC cfplan_core)
target_compile_definitions(cfplan_fuzz_inputs PRIVATE CFPLAN_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

if(CFPLAN_FUZZ)
  add_custom_target(cfplan_fuzz)
  foreach(target ${cfplan_fuzz_targets})
    add_executable(fuzz_${target} fuzz_target.cc)
    target_compile_definitions(fuzz_${target} PRIVATE CFPLAN_FUZZ_TARGET="${target}")
    target_link_libraries(fuzz_${target} PRIVATE cfplan_fuzz_inputs)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    add_dependencies(cfplan_fuzz fuzz_${target})
  endforeach()
endif()

if(CFPLAN_BUILD_TESTS)
  add_executable(fuzz_replay_tests fuzz_replay_test.cc)
  target_link_libraries(fuzz_replay_tests PRIVATE cfplan_fuzz_inputs GTest::gtest_main)
  target_compile_definitions(fuzz_replay_tests PRIVATE CFPLAN_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  gtest_discover_tests(fuzz_replay_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS fuzz)
endif()
