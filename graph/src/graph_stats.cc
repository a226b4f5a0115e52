#include "cfplan/graph/graph_stats.h"

#include <limits>
#include <numeric>
#include <vector>

namespace cfplan {
namespace {

// Connected components by union-find.
int Components(const ContactStateGraph& graph) {
  std::vector<int> parent(graph.num_nodes());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const CfEdge& e : graph.edges()) parent[find(e.parent)] = find(e.child);
  int count = 0;
  for (int i = 0; i < graph.num_nodes(); ++i) count += find(i) == i;
  return count;
}

}  // namespace

GraphStats SummariseGraph(const GraphResult& result, double margin_threshold) {
  const ContactStateGraph& graph = result.graph;
  GraphStats s;
  s.nodes = graph.num_nodes();
  s.edges = graph.num_edges();
  s.smallest_margin = std::numeric_limits<double>::infinity();
  for (CfId i(0); i < graph.num_nodes(); ++i) {
    const CfNode& n = graph.nodes()[i];
    ++s.by_dof[{n.dof.total, n.dof.translational, n.dof.rotational}];
    ++s.by_types[n.cf.TypeSummary()];
    ++s.by_depth[n.depth];
    if (n.margin < s.smallest_margin || !s.smallest_margin_node.is_valid()) {
      s.smallest_margin = n.margin;
      s.smallest_margin_node = i;
    }
    s.margins_below += n.margin < margin_threshold;
  }
  for (const CfEdge& e : graph.edges()) ++s.edges_by_kind[StepKindName(e.kind)];
  for (const UnseededCandidate& u : result.unseeded_candidates) {
    ++s.unseeded_by_reason[UnseededReasonName(u.reason)];
  }
  s.components = Components(graph);
  return s;
}

}  // namespace cfplan
