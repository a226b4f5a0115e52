#pragma once
/// @file
/// Private helper of mesh import: self-intersection test on merged planar faces.

#include <string>
#include <vector>

#include <Eigen/Core>

namespace cfplan {
namespace internal {

/// Throws InputError naming `name` and the two faces when an edge of one face crosses the
/// interior of another face that shares no vertex with it (brute force over face pairs with
/// overlapping bounding boxes; meant for the few faces left after merging).
/// @param points vertex positions.
/// @param faces per face its loops (outer first) of indices into `points`.
/// @param normals per face its unit outward normal; the face's plane passes through its vertices.
/// @param tolerance length [model units]: crossings within this of a boundary or a plane are
///        touching, not crossing.
void ThrowIfSelfIntersecting(const std::vector<Eigen::Vector3d>& points,
                             const std::vector<std::vector<std::vector<int>>>& faces,
                             const std::vector<Eigen::Vector3d>& normals, const std::string& name,
                             double tolerance);

}  // namespace internal
}  // namespace cfplan
