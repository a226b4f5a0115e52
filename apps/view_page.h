#pragma once
// The page `cfplan view` writes: the scene as JSON (the parts' exact faces, triangulated by the
// library, and the plan, graph and samples) inlined with the viewer's scripts into one HTML file
// that opens from disk with no server and no network.

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "cfplan/core/contact_pair.h"
#include "cfplan/core/scenario.h"
#include "view_inputs.h"

namespace cfplan::app {

/// What the page shows besides the two parts.
struct ViewContent {
  /// A's pose when there is no plan (the scenario's start or goal pose, else identity).
  Eigen::Isometry3d X_BA = Eigen::Isometry3d::Identity();
  std::optional<ViewPlan> plan;
  std::optional<ViewGraph> graph;
  std::optional<ViewSamples> samples;
};

/// The scene document read by apps/viewer/src/*.js: `scenario` ({name, units, path}), `parts`
/// ({A, B}: each {name, vertices [x,y,z,...], faces [[triangle vertex indices...], ...],
/// normals [nx,ny,nz,...] per face, edges [v0,v1,...], convex [per edge]}), `pose` (A's pose
/// without a plan), `plan` (null or {file, cf_sequence, frames: [{cf, pose}]}), `graph` (null or
/// {file, nodes: [{cf, types, dof: [total, t, r], seed, goal}], edges: [[parent, child, kind]]}),
/// `samples` (null or {file, cf, poses}). Poses are [x, y, z, qw, qx, qy, qz].
nlohmann::json ViewerSceneJson(const Scenario& scenario, const ContactPair& pair,
                               const ViewContent& content);

/// The self-contained HTML page showing `scene` (ViewerSceneJson). The scene is inlined as a
/// JSON script element ("</" escaped), the vendored code and the viewer's scripts as scripts.
std::string ViewerHtml(const nlohmann::json& scene, const std::string& title);

}  // namespace cfplan::app
