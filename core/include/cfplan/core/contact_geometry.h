#pragma once
/// @file
/// Geometry of one contact at a pose: whether two elements touch with a region of the PC's type,
/// and the contact plane and region (paper §2.1). All results are in B's frame.

#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_pair.h"

namespace cfplan {

/// Where and how a PC touches at a pose.
struct ContactRegion {
  /// Unit normal of the contact plane, pointing out of B (into A's side), in B.
  Eigen::Vector3d n_B;
  /// A point of the contact plane, in B.
  Eigen::Vector3d p_B;
  /// Region of contact in B: one point (point PC), the two ends of the contact segment (line
  /// PC), or the vertices of the overlap polygon (plane PC, outer boundary, counter-clockwise
  /// about n_B).
  std::vector<Eigen::Vector3d> points_B;
};

/// The region where element `a` of A and element `b` of B touch at X_BA, when they touch with a
/// region of exactly the contact type of their kinds (f-f: overlap of positive area; e-f/f-e:
/// segment of positive length inside the face; v-f/f-v: point strictly inside the face; e-e-c:
/// a single crossing point interior to both non-parallel edges). Principal-ness (domination by
/// another contacting pair) is not checked here.
/// @returns std::nullopt when they do not touch that way.
std::optional<ContactRegion> TouchingRegion(const ContactPair& pair, const PrincipalContact& pc,
                                            const Eigen::Isometry3d& X_BA);
// Tolerance policy and details (see predicates.h): "touch" compares distances with
// pair.tolerances().length; an f-f overlap counts when its area exceeds length × scale; an
// e-f/f-e segment counts when its part strictly inside the face (not along the face's boundary)
// is longer than the length tolerance. For an f-f overlap of several components (non-convex
// faces), points_B lists the outer boundary of each component in turn, largest first. For an
// e-f/f-e segment interrupted by a notch or a hole of the face, points_B holds its outermost ends.
// @throws InputError when an element index is out of range, pc's kinds are degenerate, or X_BA
//         is not a rigid transform.

/// The contact between element `a` of A and element `b` of B at X_BA, of any of the ten types
/// (principal and degenerate): e-e-t for parallel edges overlapping along a segment longer than
/// the length tolerance, e-v / v-e for a vertex strictly inside an edge, v-v for coincident
/// vertices; the principal types as in TouchingRegion. Domination is not checked here.
/// @returns std::nullopt when a and b do not touch with a region of a type of their kinds.
/// @throws InputError when an element index is out of range or X_BA is not rigid.
std::optional<Contact> ClassifyTouch(const ContactPair& pair, ElementRef a, ElementRef b,
                                     const Eigen::Isometry3d& X_BA);

}  // namespace cfplan
