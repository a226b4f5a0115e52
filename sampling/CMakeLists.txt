cfplan_add_module(NAME sampling
  PUBLIC_DEPS cfplan_core)

# cfplan::sampling_ompl: the OMPL ValidStateSampler adapter (ompl/), installed as the package's
# optional component sampling_ompl, so that only its users need OMPL.
add_subdirectory(ompl)
# cfplan_bench_support: benchmark-only code (bench/), not installed.
add_subdirectory(bench)
