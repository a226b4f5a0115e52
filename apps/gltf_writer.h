#pragma once
// glTF 2.0 binary (GLB) export of a scene for `cfplan view --gltf`: the fixed part B, and the
// moving part A animated along a plan (the format Blender and other tools open). cfplan's own
// small writer: one buffer, flat-shaded triangle meshes from the Polyhedron faces' exact
// triangulations, a linear translation/rotation animation.

#include <string>
#include <vector>

#include "cfplan/core/contact_pair.h"
#include "view_inputs.h"

namespace cfplan::app {

/// Options of SceneGlb.
struct GltfOptions {
  /// Seconds between consecutive frames of the animation, > 0.
  double seconds_per_frame = 1.0 / 30.0;
  /// Scenario units (m, cm, mm, in or ""), turned into the root node's scale to metres (glTF's
  /// unit); "" keeps model units.
  std::string units;
  /// Name of the scene (the scenario's name).
  std::string name = "cfplan";
};

/// The GLB file: nodes "<name>" (root, scale to metres) with children "B" (mesh) and "A" (mesh at
/// frames[0]); with two or more frames an animation "plan" moves A through every frame (LINEAR
/// samplers, quaternions made sign-continuous), its `extras.cfs` the frames' CFs.
/// @param frames A's configurations; at least one.
/// @returns the file's bytes.
std::string SceneGlb(const ContactPair& pair, const std::vector<ViewFrame>& frames,
                     const GltfOptions& options = {});

}  // namespace cfplan::app
