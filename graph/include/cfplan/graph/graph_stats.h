#pragma once
/// @file
/// Summary counts of a contact-state graph (`cfplan graph --stats`): CFs by dof and by PC types,
/// edges by step, unseeded candidates by reason, the smallest seed margin, connectivity.

#include <map>
#include <string>
#include <tuple>

#include "cfplan/graph/contact_state_graph.h"

namespace cfplan {

/// The counts of one graph.
struct GraphStats {
  int nodes = 0;
  int edges = 0;
  /// CFs by dofs (total, translational, rotational).
  std::map<std::tuple<int, int, int>, int> by_dof;
  /// CFs by the PC types of their CF (ContactFormation::TypeSummary, e.g. "e-f+f-f").
  std::map<std::string, int> by_types;
  /// Edges by step kind (StepKindName).
  std::map<std::string, int> edges_by_kind;
  /// Unseeded candidates by reason (UnseededReasonName).
  std::map<std::string, int> unseeded_by_reason;
  /// The smallest seed margin [model units] and its node (invalid for an empty graph).
  double smallest_margin = 0.0;
  CfId smallest_margin_node;
  /// Seeds whose margin is below `margin_threshold` (the argument of SummariseGraph).
  int margins_below = 0;
  /// Connected components (1 for a connected graph, 0 for an empty one).
  int components = 0;
  /// CFs by breadth-first depth.
  std::map<int, int> by_depth;
};

/// The counts of `result`.
/// @param margin_threshold margins below this count in `margins_below` [model units], e.g. 100
///        contact tolerances.
GraphStats SummariseGraph(const GraphResult& result, double margin_threshold);

}  // namespace cfplan
