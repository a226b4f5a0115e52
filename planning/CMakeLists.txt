cfplan_add_module(NAME planning
  PUBLIC_DEPS cfplan_core cfplan_sampling cfplan_graph
  PRIVATE_DEPS Boost::graph)
