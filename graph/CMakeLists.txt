cfplan_add_module(NAME graph
  PUBLIC_DEPS cfplan_core cfplan_sampling
  PRIVATE_DEPS Boost::graph)
