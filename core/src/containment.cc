#include "containment.h"

#include <array>
#include <cmath>
#include <vector>

#include "cfplan/core/constants.h"
#include "cfplan/core/triangle_contact.h"

namespace cfplan::internal {
namespace {

// Solid angle of triangle (a, b, c) seen from the origin, signed by orientation (Van Oosterom
// and Strackee, 1983).
double SolidAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const double la = a.norm(), lb = b.norm(), lc = c.norm();
  const double numerator = a.dot(b.cross(c));
  const double denominator = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
  return 2.0 * std::atan2(numerator, denominator);
}

// Where q (in B's frame) lies relative to the closed polyhedron P placed by X: on its surface
// (within tol), or inside or outside by the winding number (sum of solid angles / 4 pi).
enum class PointLocation { kOnSurface, kInside, kOutside };

PointLocation Locate(const Eigen::Vector3d& q, const Polyhedron& P, const Eigen::Isometry3d& X,
                     const Eigen::AlignedBox3d& box, double tol) {
  if (box.exteriorDistance(q) > tol) return PointLocation::kOutside;
  double solid_angle = 0.0;
  for (const Face& face : P.faces()) {
    for (const auto& t : face.triangles) {
      const std::array<Eigen::Vector3d, 3> p = {X * P.vertex(t[0]).p_P, X * P.vertex(t[1]).p_P,
                                                X * P.vertex(t[2]).p_P};
      if (PointTriangleDistance(q, p) <= tol) return PointLocation::kOnSurface;
      solid_angle += SolidAngle(p[0] - q, p[1] - q, p[2] - q);
    }
  }
  // The winding number of a closed oriented surface is an integer: 1 inside, 0 outside.
  return solid_angle > 2.0 * kPi ? PointLocation::kInside : PointLocation::kOutside;
}

// Sample points of P placed by X: its vertices and the centroids of its face triangles.
std::vector<Eigen::Vector3d> SamplePoints(const Polyhedron& P, const Eigen::Isometry3d& X) {
  std::vector<Eigen::Vector3d> points;
  for (const Vertex& v : P.vertices()) points.push_back(X * v.p_P);
  for (const Face& face : P.faces()) {
    for (const auto& t : face.triangles) {
      points.push_back(X * ((P.vertex(t[0]).p_P + P.vertex(t[1]).p_P + P.vertex(t[2]).p_P) / 3.0));
    }
  }
  return points;
}

}  // namespace

std::optional<Eigen::Vector3d> ClearPointInside(const Polyhedron& inner,
                                                const Eigen::Isometry3d& X_inner,
                                                const Polyhedron& outer,
                                                const Eigen::Isometry3d& X_outer, double tol) {
  Eigen::AlignedBox3d box;
  for (const Vertex& v : outer.vertices()) box.extend(X_outer * v.p_P);
  for (const Eigen::Vector3d& q : SamplePoints(inner, X_inner)) {
    const PointLocation location = Locate(q, outer, X_outer, box, tol);
    if (location == PointLocation::kOnSurface) continue;
    if (location == PointLocation::kOutside) return std::nullopt;
    return X_outer.inverse(Eigen::Isometry) * q;
  }
  return std::nullopt;
}

}  // namespace cfplan::internal
