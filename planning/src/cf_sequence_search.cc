#include "cfplan/planning/cf_sequence_search.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/astar_search.hpp>

#include "cfplan/core/error.h"

namespace cfplan {
namespace {

using Graph =
    boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                          boost::property<boost::edge_weight_t, double>>;
using GraphVertex = Graph::vertex_descriptor;

// Thrown by the visitor to end the search when the goal is examined (Boost.Graph's idiom).
struct GoalReached {};

class StopAtGoal : public boost::default_astar_visitor {
 public:
  explicit StopAtGoal(GraphVertex goal) : goal_(goal) {}
  void examine_vertex(GraphVertex u, const Graph&) const {
    if (u == goal_) throw GoalReached{};
  }

 private:
  GraphVertex goal_;
};

class DistanceToGoal : public boost::astar_heuristic<Graph, double> {
 public:
  explicit DistanceToGoal(std::vector<double> h) : h_(std::move(h)) {}
  double operator()(GraphVertex u) const { return h_[u]; }

 private:
  std::vector<double> h_;
};

std::pair<CfId, CfId> Key(CfId a, CfId b) { return {std::min(a, b), std::max(a, b)}; }

}  // namespace

CfSequenceSearch::CfSequenceSearch(const ContactStateGraph& graph, const PoseMetric& metric,
                                   const CfSequenceCost& cost)
    : graph_(graph), metric_(metric), cost_(cost) {
  for (const double value : {cost.distance_weight, cost.pc_change_cost, cost.failure_penalty}) {
    CFPLAN_THROW_UNLESS(value >= 0.0 && std::isfinite(value), "CF sequence cost: distance_weight ",
                        cost.distance_weight, ", pc_change_cost ", cost.pc_change_cost,
                        " and failure_penalty ", cost.failure_penalty, " must be finite and >= 0");
  }
  configurations_.reserve(graph.num_nodes());
  for (const CfNode& node : graph.nodes()) configurations_.push_back(node.seed_X_BA);
}

void CfSequenceSearch::SetConfiguration(CfId node, const Eigen::Isometry3d& X_BA) {
  CFPLAN_THROW_UNLESS(node >= 0 && node < graph_.num_nodes(), "CF sequence search: node ", node,
                      " is not in the graph (", graph_.num_nodes(), " nodes)");
  configurations_[node] = X_BA;
}

void CfSequenceSearch::Penalise(CfId a, CfId b) { ++failures_[Key(a, b)]; }

int CfSequenceSearch::Failures(CfId a, CfId b) const {
  const auto found = failures_.find(Key(a, b));
  return found == failures_.end() ? 0 : found->second;
}

double CfSequenceSearch::EdgeCost(CfId a, CfId b) const {
  const double r = metric_.bounding_radius();
  return cost_.distance_weight * metric_.Distance(configurations_[a], configurations_[b]) +
         r * (cost_.pc_change_cost + cost_.failure_penalty * Failures(a, b));
}

double CfSequenceSearch::SequenceCost(const std::vector<CfId>& nodes) const {
  double total = 0.0;
  for (std::size_t i = 1; i < nodes.size(); ++i) total += EdgeCost(nodes[i - 1], nodes[i]);
  return total;
}

std::optional<std::vector<CfId>> CfSequenceSearch::Find(CfId from, CfId to) const {
  const int n = graph_.num_nodes();
  CFPLAN_THROW_UNLESS(from >= 0 && from < n && to >= 0 && to < n, "CF sequence search: nodes ",
                      from, " and ", to, " must be in the graph (", n, " nodes)");
  if (from == to) return std::vector<CfId>{from};
  Graph g(n);
  for (const CfEdge& e : graph_.edges())
    boost::add_edge(e.parent, e.child, EdgeCost(e.parent, e.child), g);
  std::vector<double> h(n);
  for (int v = 0; v < n; ++v) {
    h[v] = cost_.distance_weight * metric_.Distance(configurations_[v], configurations_[to]);
  }
  std::vector<GraphVertex> predecessor(n);
  for (int v = 0; v < n; ++v) predecessor[v] = v;
  std::vector<double> distance(n, std::numeric_limits<double>::infinity());
  try {
    boost::astar_search(g, static_cast<GraphVertex>(from), DistanceToGoal(std::move(h)),
                        boost::predecessor_map(predecessor.data())
                            .distance_map(distance.data())
                            .visitor(StopAtGoal(static_cast<GraphVertex>(to))));
  } catch (const GoalReached&) {
    std::vector<CfId> path{to};
    while (path.back() != from) path.push_back(CfId(static_cast<int>(predecessor[path.back()])));
    std::reverse(path.begin(), path.end());
    return path;
  }
  return std::nullopt;  // the search ended without examining the goal: not connected
}

}  // namespace cfplan
