find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  # bench_support.cc: model files and pose sets shared with `cfplan bench core`.
  add_executable(${name} ${src} ${PROJECT_SOURCE_DIR}/apps/bench_support.cc)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/apps)
  target_link_libraries(${name} PRIVATE cfplan_all benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE CFPLAN_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
endforeach()
# sampling_bench: the paper's Table 2 examples and the OMPL baseline (sampling/bench/).
target_link_libraries(sampling_bench PRIVATE cfplan_bench_support)
