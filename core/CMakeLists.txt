cfplan_add_module(NAME core
  PUBLIC_DEPS Eigen3::Eigen spdlog::spdlog
  PRIVATE_DEPS fcl assimp::assimp yaml-cpp Boost::boost)
