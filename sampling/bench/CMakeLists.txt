# Benchmark-only code shared by `cfplan bench sample` (apps/), apps/benchmarks/sampling_bench and
# the sampling tests: the paper's Table 2 examples (cfplan/bench/paper_examples.h) and the OMPL
# ProjectedStateSpace baseline (cfplan/bench/ompl_projected_sampling.h, which seeds OMPL's global
# generator on first call). Kept out of the installed library and of cfplan::cfplan.
add_library(cfplan_bench_support STATIC src/paper_examples.cc src/ompl_projected_sampling.cc)
target_include_directories(cfplan_bench_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cfplan_bench_support PUBLIC cfplan_core cfplan_sampling PRIVATE ompl::ompl)
