#pragma once
/// @file
/// Test helpers of the penetration/dof area: find polyhedron elements by geometry (so that tests
/// never hard-code element indices) and build poses.

#include <array>
#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "cfplan/core/contact.h"
#include "cfplan/core/polyhedron.h"
#include "cfplan/core/triangle_contact.h"

namespace cfplan {
namespace testing {
/// Helpers of the penetration/dof tests (nested to stay apart from other areas' fixtures).
namespace penetration {

/// Geometric comparison tolerance of these helpers [model units].
inline constexpr double kFixtureTolerance = 1e-6;

/// The face of P with outward normal n_P that contains the point p_P; fails the test if none.
inline ElementRef FaceAt(const Polyhedron& P, const Eigen::Vector3d& n_P,
                         const Eigen::Vector3d& p_P) {
  for (FaceIndex f(0); f < P.num_faces(); ++f) {
    const Face& face = P.face(f);
    if ((face.n_P - n_P.normalized()).norm() >= kFixtureTolerance) continue;
    for (const auto& t : face.triangles) {
      const std::array<Eigen::Vector3d, 3> p = {P.vertex(t[0]).p_P, P.vertex(t[1]).p_P,
                                                P.vertex(t[2]).p_P};
      if (PointTriangleDistance(p_P, p) < kFixtureTolerance) return ElementRef::Face(f);
    }
  }
  ADD_FAILURE() << "no face of " << P.name() << " with normal " << n_P.transpose() << " through "
                << p_P.transpose();
  return ElementRef::Face(FaceIndex());
}

/// The vertex of P at p_P; fails the test if none.
inline ElementRef VertexAt(const Polyhedron& P, const Eigen::Vector3d& p_P) {
  for (VertexIndex v(0); v < P.num_vertices(); ++v) {
    if ((P.vertex(v).p_P - p_P).norm() < kFixtureTolerance) {
      return ElementRef::Vertex(v);
    }
  }
  ADD_FAILURE() << "no vertex of " << P.name() << " at " << p_P.transpose();
  return ElementRef::Vertex(VertexIndex());
}

/// The edge of P joining the vertices at p0 and p1; fails the test if none.
inline ElementRef EdgeBetween(const Polyhedron& P, const Eigen::Vector3d& p0,
                              const Eigen::Vector3d& p1) {
  const ElementRef v0 = VertexAt(P, p0);
  const ElementRef v1 = VertexAt(P, p1);
  if (!v0.is_valid() || !v1.is_valid()) return ElementRef::Edge(EdgeIndex());
  const EdgeIndex e = P.FindEdge(v0.vertex(), v1.vertex());
  if (!e.is_valid()) {
    ADD_FAILURE() << "no edge of " << P.name() << " between " << p0.transpose() << " and "
                  << p1.transpose();
  }
  return ElementRef::Edge(e);
}

/// A pose: rotation R then translation t (x -> R x + t).
inline Eigen::Isometry3d MakePose(const Eigen::Matrix3d& R, const Eigen::Vector3d& t) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = t;
  return X;
}

/// Rotation by `angle` [rad] about the unit axis.
inline Eigen::Matrix3d Rotation(double angle, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

/// X followed by a rotation of `angle` about the line through p_B with direction axis_B (in B).
inline Eigen::Isometry3d RotatedAbout(const Eigen::Isometry3d& X, double angle,
                                      const Eigen::Vector3d& p_B, const Eigen::Vector3d& axis_B) {
  const Eigen::Isometry3d turn = Eigen::Translation3d(p_B) *
                                 Eigen::AngleAxisd(angle, axis_B.normalized()) *
                                 Eigen::Translation3d(-p_B);
  return turn * X;
}

}  // namespace penetration
}  // namespace testing
}  // namespace cfplan
