#include "weighted_graph.h"

#include <algorithm>
#include <limits>

#include <boost/graph/dijkstra_shortest_paths.hpp>

namespace cfplan::planning_internal {

std::optional<std::vector<RoadmapNodeId>> ShortestPath(const WeightedGraph& graph,
                                                       RoadmapNodeId from, RoadmapNodeId to) {
  using Vertex = WeightedGraph::vertex_descriptor;
  const std::size_t n = boost::num_vertices(graph);
  std::vector<Vertex> predecessor(n);
  std::vector<double> distance(n, std::numeric_limits<double>::infinity());
  boost::dijkstra_shortest_paths(
      graph, static_cast<Vertex>(from),
      boost::predecessor_map(predecessor.data()).distance_map(distance.data()));
  // Boost marks unreached vertices by predecessor == itself (and distance DBL_MAX).
  if (to != from && predecessor[to] == static_cast<Vertex>(to)) return std::nullopt;
  std::vector<RoadmapNodeId> path{to};
  while (path.back() != from) {
    path.push_back(RoadmapNodeId(static_cast<int>(predecessor[path.back()])));
  }
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace cfplan::planning_internal
