#pragma once
// Test fixtures for contact geometry and identification: element look-up by geometry (so tests
// do not depend on element numbering), pose builders, and a catalogue of poses of the paper cube
// (data/models/paper/cube.obj, side 20 centred at the origin) against the paper L-shape
// (data/models/paper/l_shape.obj: floor x in [0,80] z in [0,20], wall x in [0,20] z in [0,80],
// y in [0,80]) that realise every contact type, each with the CF it was built for.

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_pair.h"
#include "cfplan/core/polyhedron.h"

namespace cfplan::testing {

/// An extrusion: the 2-D polygon `loops` (outer counter-clockwise, holes clockwise, in the
/// xy-plane) extruded from z = z0 to z = z1 > z0, built with Polyhedron::FromPolygons.
Polyhedron MakeExtrusion(const std::vector<std::vector<Eigen::Vector2d>>& loops, double z0,
                         double z1, const std::string& name);

/// A block [0,80] x [0,80] x [0,20] with a square through-hole [30,50]^2 along z (genus 1):
/// its top face z = 20 and bottom face z = 0 have a hole.
Polyhedron MakeHoleBlock();

/// The face of P with outward normal n (within 1e-9) whose plane contains `point`, or an invalid
/// index (and a test failure) when there is none.
FaceIndex FindFace(const Polyhedron& P, const Eigen::Vector3d& n, const Eigen::Vector3d& point);
/// The vertex of P at `point` (within 1e-9), or an invalid index (and a test failure).
VertexIndex FindVertex(const Polyhedron& P, const Eigen::Vector3d& point);
/// The edge of P joining the vertices at p and q, or an invalid index (and a test failure).
EdgeIndex FindEdge(const Polyhedron& P, const Eigen::Vector3d& p, const Eigen::Vector3d& q);

/// Element refs found by geometry.
ElementRef FaceAt(const Polyhedron& P, const Eigen::Vector3d& n, const Eigen::Vector3d& point);
ElementRef VertexAt(const Polyhedron& P, const Eigen::Vector3d& point);
ElementRef EdgeAt(const Polyhedron& P, const Eigen::Vector3d& p, const Eigen::Vector3d& q);

/// A rotation taking unit direction `from` to unit direction `to`, then spinning by `spin`
/// [rad] about `to`.
Eigen::Matrix3d RotationTaking(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                               double spin = 0.0);

/// The pose X_BA with rotation R that takes the point p_A of A to the point p_B of B.
Eigen::Isometry3d PoseTaking(const Eigen::Matrix3d& R, const Eigen::Vector3d& p_A,
                             const Eigen::Vector3d& p_B);

/// X_BA moved by `d` along B's axis direction (pre-multiplied translation).
Eigen::Isometry3d Shifted(const Eigen::Isometry3d& X_BA, const Eigen::Vector3d& d);

/// The pose of A translated to p_B, unrotated.
Eigen::Isometry3d PoseAt(const Eigen::Vector3d& p_B);

/// A pose with the CF (and degenerate contacts) it was built to realise.
struct ContactCase {
  std::string name;
  Eigen::Isometry3d X_BA = Eigen::Isometry3d::Identity();
  ContactFormation cf;
  std::vector<Contact> degenerate;
};

/// The paper cube (A) and L-shape (B) as a contact pair.
ContactPair CubeLShapePair();

/// One case per contact type for the cube (A) against the L-shape (B), plus two-PC cases:
/// "f-f floor", "f-f floor + f-f wall", "e-f", "v-f", "e-e-c", "f-e", "f-v", "v-v", "v-e",
/// "e-v", "e-e-t", "v-f non-convex end cap", "none".
/// @param A the cube, @param B the L-shape (element indices are looked up by geometry).
std::vector<ContactCase> CubeLShapeCases(const Polyhedron& A, const Polyhedron& B);

}  // namespace cfplan::testing
