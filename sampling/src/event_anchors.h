#pragma once
// The anchor filter of the contact-event search (contact_events.h, EventContext::anchors): an
// event that only slides an anchored PC's region across a convex edge of its elements creates no
// new contact and is skipped. One test per event kind, at the event point. Internal to
// cfplan_sampling.

#include <Eigen/Geometry>

#include "contact_events.h"

namespace cfplan::sampling_internal {

// A's vertex va reaching B's face fb at q_B (in B).
bool SkipVertexAFaceB(const EventContext& ctx, int va, int fb, const Eigen::Vector3d& q_B);
// B's vertex vb reaching A's face fa at q_A (in A).
bool SkipVertexBFaceA(const EventContext& ctx, int vb, int fa, const Eigen::Vector3d& q_A);
// A's edge ea reaching B's edge eb at q_B (in B), A at X_BA.
bool SkipEdgeEdge(const EventContext& ctx, int ea, int eb, const Eigen::Vector3d& q_B,
                  const Eigen::Isometry3d& X_BA);

}  // namespace cfplan::sampling_internal
