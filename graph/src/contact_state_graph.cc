#include "cfplan/graph/contact_state_graph.h"

#include <algorithm>
#include <deque>
#include <map>
#include <sstream>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/graphml.hpp>
#include <boost/graph/graphviz.hpp>
#include <boost/property_map/dynamic_property_map.hpp>

#include "cfplan/core/error.h"
#include "cfplan/core/logging.h"
#include "cfplan/core/pose.h"
#include "cfplan/core/validity.h"

namespace cfplan {

std::optional<int> ContactStateGraph::Find(const ContactFormation& cf) const {
  const auto it = index_.find(cf);
  if (it == index_.end()) return std::nullopt;
  return it->second;
}

int ContactStateGraph::AddNode(CfNode node) {
  const bool inserted = index_.emplace(node.cf, num_nodes()).second;
  CFPLAN_DEMAND(inserted, "CF already in the graph");
  nodes_.push_back(std::move(node));
  return num_nodes() - 1;
}

bool ContactStateGraph::Joined(int i, int j) const {
  for (const CfEdge& e : edges_) {
    if ((e.parent == i && e.child == j) || (e.parent == j && e.child == i)) return true;
  }
  return false;
}

bool ContactStateGraph::AddEdge(const CfEdge& edge) {
  CFPLAN_DEMAND(edge.parent >= 0 && edge.parent < num_nodes() && edge.child >= 0 &&
                    edge.child < num_nodes() && edge.parent != edge.child,
                "edge between invalid nodes");
  if (Joined(edge.parent, edge.child)) return false;
  edges_.push_back(edge);
  return true;
}

std::vector<int> ContactStateGraph::Neighbours(int i) const {
  std::vector<int> out;
  for (const CfEdge& e : edges_) {
    if (e.parent == i) out.push_back(e.child);
    if (e.child == i) out.push_back(e.parent);
  }
  std::sort(out.begin(), out.end());
  return out;
}

GraphResult GenerateContactStateGraph(const ContactPair& pair, const std::vector<GoalCf>& goals,
                                      RandomGenerator& rng, const GraphOptions& options) {
  CFPLAN_THROW_UNLESS(options.max_nodes >= 1, "max_nodes ", options.max_nodes, " must be >= 1");
  GraphResult result;
  ContactStateGraph& graph = result.graph;
  std::deque<int> queue;
  // Merge: goals (and later every neighbour) with the same canonical CF are one node.
  for (const GoalCf& goal : goals) {
    CFPLAN_THROW_UNLESS(!goal.cf.empty(), "a goal CF must have at least one PC");
    const ValidityReport report = CheckConfiguration(pair, goal.cf, goal.seed_X_BA);
    CFPLAN_THROW_UNLESS(report.valid, "goal seed does not satisfy CF '", goal.cf.ToString(),
                        "': identified '", report.identified.cf.ToString(), "'");
    if (graph.Find(goal.cf)) continue;  // a repeated goal
    if (graph.num_nodes() >= options.max_nodes) {
      result.truncated = true;
      break;
    }
    queue.push_back(graph.AddNode(
        {goal.cf, ComputeDof(pair, goal.cf, goal.seed_X_BA), goal.seed_X_BA, true}));
  }
  // Divide: breadth-first over less-constrained neighbours.
  int processed = 0;
  while (!queue.empty()) {
    const int parent = queue.front();
    queue.pop_front();
    const CfNode node = graph.nodes()[parent];
    const std::vector<Relaxation> relaxations =
        LessConstrainedNeighbours(pair.moving(), pair.fixed(), node.cf);
    std::vector<Eigen::Isometry3d> starts;  // sampled on the first unseen neighbour only
    for (const Relaxation& r : relaxations) {
      ++result.candidates;
      CfEdge edge{parent, -1, r.kind, r.from, r.to};
      const std::optional<int> known = graph.Find(r.cf);
      if (known && graph.Joined(parent, *known)) continue;
      if (!known && graph.num_nodes() >= options.max_nodes) {
        result.truncated = true;
        continue;
      }
      // A neighbour, known or new, is joined only when realisable near this parent.
      if (starts.empty()) {
        starts = SeedSearchStarts(pair, node.cf, node.seed_X_BA, rng, options.seed_search);
      }
      const SeedSearchResult seed = FindSeedNear(pair, starts, r.cf, rng, options.seed_search);
      if (!seed.seed) {
        ++result.unseeded;
        continue;
      }
      if (known) {
        edge.child = *known;
      } else {
        edge.child = graph.AddNode({r.cf, ComputeDof(pair, r.cf, *seed.seed), *seed.seed, false});
        queue.push_back(edge.child);
      }
      graph.AddEdge(edge);
    }
    ++processed;
    if (options.on_progress) options.on_progress(processed, graph.num_nodes());
  }
  Logger().debug("contact-state graph: {} CFs, {} edges, {} candidates, {} without a seed{}",
                 graph.num_nodes(), graph.num_edges(), result.candidates, result.unseeded,
                 result.truncated ? " (truncated)" : "");
  return result;
}

namespace {

struct VertexLabel {
  std::string label, cf, seed, dof;
  bool goal = false;
};
struct EdgeLabel {
  std::string label, from, to;
};
using ExportGraph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS,
                                          VertexLabel, EdgeLabel>;

// `line_break` separates the label's lines ("\\n" for GraphViz).
ExportGraph ToBoost(const ContactStateGraph& graph, const std::string& line_break,
                    boost::dynamic_properties* dp) {
  ExportGraph g(graph.num_nodes());
  for (int i = 0; i < graph.num_nodes(); ++i) {
    const CfNode& n = graph.nodes()[i];
    VertexLabel& v = g[i];
    v.cf = n.cf.ToString();
    v.dof = std::to_string(n.dof.total) + " (" + std::to_string(n.dof.translational) + "t" +
            std::to_string(n.dof.rotational) + "r)";
    v.label = n.cf.TypeSummary() + line_break + v.cf + line_break + "dof " + v.dof;
    v.seed = PoseToText(n.seed_X_BA);
    v.goal = n.goal;
  }
  for (const CfEdge& e : graph.edges()) {
    const auto [edge, added] = boost::add_edge(e.parent, e.child, g);
    (void)added;
    g[edge].label = RelaxationKindName(e.kind);
    g[edge].from = e.from.ToString();
    g[edge].to = e.kind == RelaxationKind::kReplacePc ? e.to.ToString() : "";
  }
  dp->property("label", boost::get(&VertexLabel::label, g));
  dp->property("cf", boost::get(&VertexLabel::cf, g));
  dp->property("dof", boost::get(&VertexLabel::dof, g));
  dp->property("seed", boost::get(&VertexLabel::seed, g));
  dp->property("goal", boost::get(&VertexLabel::goal, g));
  dp->property("label", boost::get(&EdgeLabel::label, g));
  dp->property("from", boost::get(&EdgeLabel::from, g));
  dp->property("to", boost::get(&EdgeLabel::to, g));
  return g;
}

}  // namespace

std::string ContactStateGraphToDot(const ContactStateGraph& graph) {
  boost::dynamic_properties dp;
  const ExportGraph g = ToBoost(graph, "\\n", &dp);
  dp.property("node_id", boost::get(boost::vertex_index, g));
  std::ostringstream out;
  boost::write_graphviz_dp(out, g, dp);
  return out.str();
}

std::string ContactStateGraphToGraphMl(const ContactStateGraph& graph) {
  boost::dynamic_properties dp;
  const ExportGraph g = ToBoost(graph, "; ", &dp);
  std::ostringstream out;
  boost::write_graphml(out, g, dp, true);
  return out.str();
}

}  // namespace cfplan
