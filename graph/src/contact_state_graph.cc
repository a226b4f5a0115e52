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

namespace cfplan {

const char* StepKindName(StepKind kind) {
  switch (kind) {
    case StepKind::kDrop: return "drop";
    case StepKind::kReplace: return "replace";
    case StepKind::kAdd: return "add";
    case StepKind::kRaise: return "raise";
  }
  return "?";
}

bool IsTightening(StepKind kind) { return kind == StepKind::kAdd || kind == StepKind::kRaise; }

const char* GraphBoundName(GraphBound bound) {
  switch (bound) {
    case GraphBound::kNone: return "none";
    case GraphBound::kMaxNodes: return "max-nodes";
    case GraphBound::kMaxDepth: return "max-depth";
    case GraphBound::kTimeLimit: return "time-limit";
  }
  return "?";
}

const char* UnseededReasonName(UnseededReason reason) {
  switch (reason) {
    case UnseededReason::kOutsideRegion: return "outside-region";
    case UnseededReason::kImpossibleByConstruction: return "impossible-by-construction";
    case UnseededReason::kBudgetSpent: return "budget-spent";
    case UnseededReason::kNoMargin: return "no-margin";
  }
  return "?";
}

bool RegionOfInterest::Contains(const Eigen::Isometry3d& X_BA) const {
  const Eigen::Vector3d p = X_BA.translation();
  if (box && !box->contains(p)) return false;
  if (!(distance > 0.0)) return true;
  for (const Eigen::Vector3d& c : centres) {
    if ((p - c).norm() <= distance) return true;
  }
  return false;
}

bool RegionOfInterest::Reaches(const Eigen::AlignedBox3d& box_B, double reach) const {
  if (box && box->exteriorDistance(box_B) > reach) return false;
  if (!(distance > 0.0)) return true;
  for (const Eigen::Vector3d& c : centres) {
    if (box_B.exteriorDistance(c) <= distance + reach) return true;
  }
  return false;
}

std::optional<CfId> ContactStateGraph::Find(const ContactFormation& cf) const {
  const auto it = index_.find(cf);
  if (it == index_.end()) return std::nullopt;
  return it->second;
}

CfId ContactStateGraph::AddNode(CfNode node) {
  const CfId id(num_nodes());
  const bool inserted = index_.emplace(node.cf, id).second;
  CFPLAN_DEMAND(inserted, "CF already in the graph");
  nodes_.push_back(std::move(node));
  return id;
}

bool ContactStateGraph::Joined(CfId i, CfId j) const {
  return joined_.count({std::min(i, j), std::max(i, j)}) > 0;
}

bool ContactStateGraph::AddEdge(const CfEdge& edge) {
  CFPLAN_DEMAND(edge.parent >= 0 && edge.parent < num_nodes() && edge.child >= 0 &&
                    edge.child < num_nodes() && edge.parent != edge.child,
                "edge between invalid nodes");
  if (!joined_.insert({std::min(edge.parent, edge.child), std::max(edge.parent, edge.child)})
           .second) {
    return false;
  }
  edges_.push_back(edge);
  return true;
}

void ContactStateGraph::AddRoles(CfId i, unsigned roles) {
  CFPLAN_DEMAND(i >= 0 && i < num_nodes(), "no node ", i);
  nodes_[i].roles |= roles;
  nodes_[i].goal = (nodes_[i].roles & kGoalRoot) != 0;
}

std::vector<CfId> ContactStateGraph::Neighbours(CfId i) const {
  std::vector<CfId> out;
  for (const CfEdge& e : edges_) {
    if (e.parent == i) out.push_back(e.child);
    if (e.child == i) out.push_back(e.parent);
  }
  std::sort(out.begin(), out.end());
  return out;
}

namespace {

struct VertexLabel {
  std::string label, cf, seed, dof;
  bool goal = false;
};
struct EdgeLabel {
  std::string label, from, to;
};
using ExportGraph =
    boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, VertexLabel, EdgeLabel>;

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
    v.label = n.cf.TypeSummary();
    v.label.append(line_break).append(v.cf).append(line_break).append("dof ").append(v.dof);
    v.seed = PoseToText(n.seed_X_BA);
    v.goal = n.goal;
  }
  for (const CfEdge& e : graph.edges()) {
    const auto [edge, added] = boost::add_edge(e.parent, e.child, g);
    (void)added;
    g[edge].label = StepKindName(e.kind);
    g[edge].from = e.kind == StepKind::kAdd ? "" : e.from.ToString();
    g[edge].to = e.kind == StepKind::kDrop ? "" : e.to.ToString();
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
