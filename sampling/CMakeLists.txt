cfplan_add_module(NAME sampling
  PUBLIC_DEPS cfplan_core
  PRIVATE_DEPS ompl::ompl)
