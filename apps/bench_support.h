#pragma once
// Shared by `cfplan bench core`, `cfplan bench sample` and apps/benchmarks/core_bench.cc: the
// model files and the pose sets that the core benchmarks measure, a baseline measured in the same
// process, and generated parts of growing size for the scale rows.

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_pair.h"
#include "cfplan/core/mesh_generators.h"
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

/// A generated mesh, by name.
struct GeneratedMesh {
  std::string name;
  std::function<TriangleSoup()> generate;
};

/// Parts of about 100, 1k and 10k faces for the scale rows, in two families of three: convex
/// icospheres (every triangle its own face), then tori (genus 1, every planar quad a face).
std::vector<GeneratedMesh> ScaleMeshes();

/// A generated part A on a slab B (top face at z = 0, B's face 5): resting on its first vertex
/// (the pose turns the vertex's direction from the centre to -z, so it is the unique lowest
/// point), flat on its first face, and lifted three part sizes clear of the slab.
struct PartOnSlab {
  ContactPair pair;
  Eigen::Isometry3d on_vertex_X_BA, on_face_X_BA, free_X_BA;
  /// The CFs of the two contact poses: A.v0-B.f5 and A.f0-B.f5.
  ContactFormation on_vertex_cf, on_face_cf;
};
PartOnSlab MakePartOnSlab(const GeneratedMesh& mesh);

}  // namespace cfplan::app
