#pragma once
// Inputs of `cfplan view`: the JSON files written by `cfplan plan`, `cfplan graph` and
// `cfplan sample`, read back and checked against the scenario's parts. Every error names the
// file and the key (`plan.json: waypoints[3].pose[4]: ...`) and is thrown before anything is
// written.

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_pair.h"
#include "cfplan/core/dof.h"

namespace cfplan::app {

/// One configuration of A with the CF that holds there ("" for none).
struct ViewFrame {
  /// Canonical CF text, "" for no contact.
  std::string cf;
  /// Pose of A in B.
  Eigen::Isometry3d X_BA = Eigen::Isometry3d::Identity();
};

/// A plan (`cfplan plan --out`): its dense `path` when the file has one, else its `waypoints`
/// (consecutive ones within the resolution), in order.
struct ViewPlan {
  /// The file, for messages.
  std::string path;
  std::vector<ViewFrame> frames;
  /// The CF sequence (texts, "" for free space).
  std::vector<std::string> cf_sequence;
};

/// One node of a contact-state graph.
struct ViewGraphNode {
  /// The CF and its seed configuration.
  ViewFrame seed;
  /// PC types, e.g. "e-f+f-f".
  std::string types;
  DegreesOfFreedom dof;
  /// A goal CF of the generator.
  bool goal = false;
};

/// An edge of a contact-state graph between node indices.
struct ViewGraphEdge {
  int parent = 0;
  int child = 0;
  /// "drop" or "replace".
  std::string kind;
};

/// A contact-state graph (`cfplan graph --out`).
struct ViewGraph {
  std::string path;
  std::vector<ViewGraphNode> nodes;
  std::vector<ViewGraphEdge> edges;
};

/// Samples of one CF (`cfplan sample --out`).
struct ViewSamples {
  std::string path;
  std::string cf;
  std::vector<Eigen::Isometry3d> poses;
};

/// Reads a plan file. Each waypoint's CF must name elements of the pair's parts and hold at its
/// pose (so a plan made for another scenario's meshes is refused).
/// @throws InputError naming the file and key: unreadable file, bad JSON, missing key, wrong
///         type, bad pose, bad CF, a CF that does not hold, no waypoints.
ViewPlan ReadViewPlan(const std::string& path, const ContactPair& pair);

/// Reads a graph file; each node's CF must hold at its seed, edges must join existing nodes.
/// @throws InputError as ReadViewPlan.
ViewGraph ReadViewGraph(const std::string& path, const ContactPair& pair);

/// Reads a samples file; the CF must hold at every sample.
/// @throws InputError as ReadViewPlan.
ViewSamples ReadViewSamples(const std::string& path, const ContactPair& pair);

}  // namespace cfplan::app
