#pragma once
// Test fixtures for contact geometry and identification: small models with known geometry built
// through Polyhedron::FromPolygons, element look-up by geometry (so tests do not depend on
// element numbering), and poses that realise each contact type.

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_pair.h"
#include "cfplan/core/polyhedron.h"

namespace cfplan::testing {

/// A prism: the 2-D polygon `loops` (outer counter-clockwise, holes clockwise, in the xy-plane)
/// extruded from z = z0 to z = z1 > z0.
Polyhedron MakePrism(const std::vector<std::vector<Eigen::Vector2d>>& loops, double z0, double z1,
                     const std::string& name);

/// The unit cube [0, 1]^3.
Polyhedron MakeUnitCube();

/// The L-shaped block of the contact tests: profile (0,0) (3,0) (3,1) (1,1) (1,3) (0,3) in the
/// xy-plane extruded over z in [0, 2]. "Up" is +y: the floor's top face is y = 1 (x in [1, 3]),
/// the wall's face is x = 1 (y in [1, 3]), the reflex (concave) edge is x = 1, y = 1. The end
/// caps z = 0 and z = 2 are non-convex L-shaped faces.
Polyhedron MakeLBlock();

/// A block [0,4] x [0,4] x [0,1] with a square through-hole [1.5, 2.5]^2 along z (genus 1):
/// its top face z = 1 has a hole.
Polyhedron MakeHoleBlock();

/// The face of P with outward normal n (within 1e-9) whose plane contains `point`.
/// Fails the test (returns -1) when there is none.
int FindFace(const Polyhedron& P, const Eigen::Vector3d& n, const Eigen::Vector3d& point);
/// The vertex of P at `point` (within 1e-9), or -1.
int FindVertex(const Polyhedron& P, const Eigen::Vector3d& point);
/// The edge of P joining the vertices at p and q, or -1.
int FindEdge(const Polyhedron& P, const Eigen::Vector3d& p, const Eigen::Vector3d& q);

/// A rotation taking unit direction `from` to unit direction `to`, then spinning by `spin`
/// [rad] about `to`.
Eigen::Matrix3d RotationTaking(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                               double spin = 0.0);

/// The pose X_BA with rotation R that takes the point p_A of A to the point p_B of B.
Eigen::Isometry3d PoseTaking(const Eigen::Matrix3d& R, const Eigen::Vector3d& p_A,
                             const Eigen::Vector3d& p_B);

/// A principal contact from raw indices: e.g. Pc(ElementRef::Face(2), ElementRef::Face(5)).
inline PrincipalContact Pc(ElementRef a, ElementRef b) { return PrincipalContact{a, b}; }

}  // namespace cfplan::testing
