cfplan_add_module(NAME sampling
  PUBLIC_DEPS cfplan_core
  PRIVATE_DEPS ompl::ompl)

# cfplan_bench_support: benchmark-only code (bench/), not installed.
add_subdirectory(bench)
