# The OMPL ValidStateSampler adapter of the contact sampler (cfplan/sampling/ompl_sampling.h).
# Not part of cfplan::cfplan; installed in its own export set (cmake/CfplanInstall.cmake).
cfplan_add_module(NAME sampling_ompl
  PUBLIC_DEPS cfplan_sampling
  PRIVATE_DEPS ompl::ompl)
