#pragma once
/// @file
/// The contact-state graph and its divide-and-merge generator (DESIGN.md, "Contact-state graph"):
/// nodes are CFs with their dofs and a seed configuration, edges join a CF to the
/// less-constrained neighbours found from it.

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_pair.h"
#include "cfplan/core/dof.h"
#include "cfplan/core/random.h"
#include "cfplan/graph/relaxation.h"
#include "cfplan/graph/seed_search.h"

namespace cfplan {

/// A node: a CF, its dofs at the seed, and the seed (a valid configuration of the CF).
struct CfNode {
  ContactFormation cf;
  DegreesOfFreedom dof;
  Eigen::Isometry3d seed_X_BA = Eigen::Isometry3d::Identity();
  /// True for the goal CFs the generator started from.
  bool goal = false;
};

/// An edge from a CF (`parent`) to a less-constrained neighbour (`child`).
struct CfEdge {
  int parent = 0;
  int child = 0;
  RelaxationKind kind = RelaxationKind::kDropPc;
  /// The parent's PC dropped or replaced, and its replacement (kReplacePc).
  PrincipalContact from, to;
};

/// A contact-state graph: nodes unique by CF (canonical form), at most one edge per node pair.
class ContactStateGraph {
 public:
  /// Index of the node of `cf`, or nullopt.
  std::optional<int> Find(const ContactFormation& cf) const;
  /// Adds a node (its CF must be new); returns its index.
  int AddNode(CfNode node);
  /// True when nodes i and j are joined by an edge.
  bool Joined(int i, int j) const;
  /// Adds the edge unless the two nodes are already joined; returns whether it was added.
  bool AddEdge(const CfEdge& edge);
  const std::vector<CfNode>& nodes() const { return nodes_; }
  const std::vector<CfEdge>& edges() const { return edges_; }
  int num_nodes() const { return static_cast<int>(nodes_.size()); }
  int num_edges() const { return static_cast<int>(edges_.size()); }
  /// Indices of the nodes joined to node i, ascending.
  std::vector<int> Neighbours(int i) const;

 private:
  std::vector<CfNode> nodes_;
  std::vector<CfEdge> edges_;
  std::map<ContactFormation, int> index_;  // node of each CF
};

/// A CF the generator starts from, with a valid configuration of it.
struct GoalCf {
  ContactFormation cf;
  Eigen::Isometry3d seed_X_BA = Eigen::Isometry3d::Identity();
};

/// Options of the generator.
struct GraphOptions {
  /// Stop growing once the graph has this many nodes, >= 1 (the result says it was cut).
  int max_nodes = 1000;
  /// How seeds of neighbours are searched.
  SeedSearchOptions seed_search;
  /// Called after each CF's neighbours were examined, with the CFs examined so far and the CFs
  /// in the graph so far (equal once the growth ends; e.g. for a progress bar). May be empty.
  std::function<void(int examined, int known)> on_progress;
};

/// The generator's result.
struct GraphResult {
  ContactStateGraph graph;
  /// True when max_nodes stopped the growth.
  bool truncated = false;
  /// Neighbour candidates examined, and those without a seed found (not realised).
  int candidates = 0;
  int unseeded = 0;
};

/// Divide and merge: grows each goal CF's relaxation graph breadth-first (a candidate neighbour
/// is joined when FindSeedNear finds a valid configuration of it near the parent's seed or
/// samples; for a new CF that configuration becomes its seed), merging CFs with the same
/// canonical form into one node.
/// Deterministic for a given generator state.
/// @throws InputError when a goal's seed does not satisfy its CF or an option is out of range.
GraphResult GenerateContactStateGraph(const ContactPair& pair, const std::vector<GoalCf>& goals,
                                      RandomGenerator& rng, const GraphOptions& options = {});

/// GraphViz DOT of the graph (Boost's writer): node labels are the CFs' type summaries and dofs,
/// with the canonical CF and seed pose as attributes; edge labels are the relaxation kinds.
std::string ContactStateGraphToDot(const ContactStateGraph& graph);

/// GraphML of the graph (Boost's writer), with the same attributes as the DOT output.
std::string ContactStateGraphToGraphMl(const ContactStateGraph& graph);

}  // namespace cfplan
