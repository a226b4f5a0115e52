#pragma once
// Private to cfplan_core: whether one closed part contains the other when their boundaries do not
// cross (the last step of the global overlap test, core/src/penetration.cc).

#include <optional>

#include <Eigen/Geometry>

#include "cfplan/core/polyhedron.h"

namespace cfplan::internal {

// The first sample point of `inner` (placed by X_inner) that is off the surface of `outer`
// (placed by X_outer), when it lies inside `outer`, in outer's frame. Without boundary crossings,
// the boundary of `inner` is inside, outside or on that of `outer`, so one such point decides.
std::optional<Eigen::Vector3d> ClearPointInside(const Polyhedron& inner,
                                                const Eigen::Isometry3d& X_inner,
                                                const Polyhedron& outer,
                                                const Eigen::Isometry3d& X_outer, double tol);

}  // namespace cfplan::internal
