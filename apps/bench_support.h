#pragma once
// Shared by `cfplan bench core` and apps/benchmarks/core_bench.cc: the model files and the pose
// sets that the core benchmarks measure, and a baseline measured in the same process.

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "cfplan/core/contact_pair.h"
#include "cfplan/core/polyhedron.h"
#include "cfplan/core/scenario.h"

namespace cfplan::app {

/// A labelled pose of A in B.
struct LabelledPose {
  /// What the pose is, e.g. "start", "tilted on an edge".
  std::string label;
  /// ^B T_A.
  Eigen::Isometry3d X_BA;
};

/// Every mesh file (obj, stl, off, ply) under `data_dir`/models, sorted by path.
std::vector<std::string> ModelFiles(const std::string& data_dir);

/// The identification pose set of a scenario: its start and goal poses, a free pose (start lifted
/// clear of B), and, when the start pose holds a face-face PC, A tilted about an edge of that
/// face onto the edge (an e-f pose) and then about a vertex of that edge (a v-f pose). Derived
/// poses are kept only when Identify confirms the intended contact type.
std::vector<LabelledPose> IdentifyPoseSet(const ContactPair& pair, const Scenario& scenario);

/// Baseline work for ratios: transforms every vertex of A by X_BA and returns a checksum (so the
/// work cannot be optimised away).
double TransformVerticesBaseline(const Polyhedron& A, const Eigen::Isometry3d& X_BA);

}  // namespace cfplan::app
