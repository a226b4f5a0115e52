#pragma once
// Private to cfplan_planning: the undirected weighted graph both levels of the planner search
// (the CF graph with unit lengths, a CF roadmap with pose distances), and its shortest path.

#include <optional>
#include <vector>

#include <boost/graph/adjacency_list.hpp>

namespace cfplan::planning_internal {

using WeightedGraph =
    boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                          boost::property<boost::edge_weight_t, double>>;

// The vertices of a shortest path from `from` to `to` (both included; Boost.Graph Dijkstra), or
// nullopt when `to` is not reached.
std::optional<std::vector<int>> ShortestPath(const WeightedGraph& graph, int from, int to);

}  // namespace cfplan::planning_internal
