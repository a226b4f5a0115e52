#pragma once
// Private to cfplan_planning: the undirected weighted graph a CF roadmap is searched in (pose
// distances; its vertices are the roadmap's nodes), and its shortest path.

#include <optional>
#include <vector>

#include <boost/graph/adjacency_list.hpp>

#include "cfplan/planning/cf_roadmap.h"

namespace cfplan::planning_internal {

using WeightedGraph =
    boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                          boost::property<boost::edge_weight_t, double>>;

// The vertices of a shortest path from `from` to `to` (both included; Boost.Graph Dijkstra), or
// nullopt when `to` is not reached.
std::optional<std::vector<RoadmapNodeId>> ShortestPath(const WeightedGraph& graph,
                                                       RoadmapNodeId from, RoadmapNodeId to);

}  // namespace cfplan::planning_internal
