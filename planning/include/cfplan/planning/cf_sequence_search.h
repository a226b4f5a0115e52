#pragma once
/// @file
/// The high level of the two-level planner (DESIGN.md, "Planning"): the cheapest CF sequence
/// through a contact-state graph, by Boost.Graph A*. An edge costs the distance between its two
/// CFs' representative configurations (PoseMetric::Distance: translation of A's bounding-box
/// centre + A's bounding radius × rotation angle), plus a cost per PC change, plus a penalty for
/// each time a segment across it failed (a penalty, not a deletion: a later attempt may cross
/// it again from another transition). The heuristic is the distance from a CF's representative
/// configuration to the goal's, which never overestimates (the metric obeys the triangle
/// inequality and the other terms are non-negative), so A* returns a cheapest sequence.

#include <map>
#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "cfplan/graph/contact_state_graph.h"
#include "cfplan/planning/compliant_path.h"
#include "cfplan/planning/planning_tolerances.h"

namespace cfplan {

/// How CF sequences are priced; lengths relative to A's bounding radius r_A, so the same values
/// suit parts of any size.
struct CfSequenceCost {
  /// Weight of the distance between consecutive CFs' configurations (dimensionless), >= 0.
  double distance_weight = 1.0;
  /// Cost of one PC change, i.e. one edge (each edge adds, drops, raises or replaces one PC),
  /// times r_A, >= 0.
  double pc_change_cost = kDefaultRelativePcChangeCost;
  /// Penalty added to an edge each time a segment across it failed, times r_A, >= 0.
  double failure_penalty = kDefaultRelativeFailurePenalty;
};

/// A* over a contact-state graph with penalties (see the file comment). The graph must outlive
/// the search.
class CfSequenceSearch {
 public:
  /// @param metric the planner's metric (gives r_A).
  /// @param cost the prices; @throws InputError when a field is negative or not finite.
  CfSequenceSearch(const ContactStateGraph& graph, const PoseMetric& metric,
                   const CfSequenceCost& cost = {});

  /// Replaces node `node`'s representative configuration (its seed by default), e.g. by the
  /// start or goal configuration of a query.
  /// @throws InputError when `node` is out of range.
  void SetConfiguration(CfId node, const Eigen::Isometry3d& X_BA);

  /// The cheapest sequence of nodes from `from` to `to` (both included), or std::nullopt when
  /// they are not connected. @throws InputError when a node is out of range.
  std::optional<std::vector<CfId>> Find(CfId from, CfId to) const;

  /// Adds one failure to the edge between nodes a and b (in either order).
  void Penalise(CfId a, CfId b);
  /// Failures recorded on the edge between a and b.
  int Failures(CfId a, CfId b) const;
  /// The cost of the edge between a and b [model units] with its current penalty.
  double EdgeCost(CfId a, CfId b) const;
  /// The sum of EdgeCost along `nodes`.
  double SequenceCost(const std::vector<CfId>& nodes) const;

  /// The plain-int spellings of 0.1.0, kept until 1.0.
  [[deprecated("pass a CfId")]] void SetConfiguration(int node, const Eigen::Isometry3d& X_BA) {
    SetConfiguration(CfId(node), X_BA);
  }
  [[deprecated("pass CfIds")]] std::optional<std::vector<int>> Find(int from, int to) const {
    const std::optional<std::vector<CfId>> ids = Find(CfId(from), CfId(to));
    if (!ids) return std::nullopt;
    return std::vector<int>(ids->begin(), ids->end());
  }
  [[deprecated("pass CfIds")]] void Penalise(int a, int b) { Penalise(CfId(a), CfId(b)); }
  [[deprecated("pass CfIds")]] int Failures(int a, int b) const {
    return Failures(CfId(a), CfId(b));
  }
  [[deprecated("pass CfIds")]] double EdgeCost(int a, int b) const {
    return EdgeCost(CfId(a), CfId(b));
  }

 private:
  const ContactStateGraph& graph_;
  PoseMetric metric_;
  CfSequenceCost cost_;
  std::vector<Eigen::Isometry3d> configurations_;
  std::map<std::pair<CfId, CfId>, int> failures_;  // keyed (lower, higher)
};

}  // namespace cfplan
