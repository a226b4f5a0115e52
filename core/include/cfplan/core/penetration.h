#pragma once
/// @file
/// Local and global penetration tests (paper §3; DESIGN.md). Both classify triangle pairs with
/// cfplan's own exact predicates (touching within tolerance, or crossing); FCL only proposes
/// candidate pairs for the global test.

#include <optional>

#include <Eigen/Geometry>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_pair.h"

namespace cfplan {

/// An overlap of A and B deeper than the contact tolerance: how deep, and where.
///
/// Tolerance policy: triangle pairs that cross by a tenth of the contact tolerance (TrianglesCross)
/// are candidates; the overlap there is measured at the features where two polyhedral surfaces
/// overlap deepest: a vertex of one part inside the other (its distance to the other's surface,
/// signed by pseudonormals), or two edges passing through each other (the distance between
/// them). A and B penetrate when that depth exceeds the contact tolerance, so a configuration
/// moved by less than the tolerance into contact stays touching, and one moved by more overlaps,
/// whatever the shape of the parts there.
struct Penetration {
  /// Depth [model units], > the pair's contact tolerance: the translation that would undo the
  /// overlap at the deepest feature found.
  double depth = 0.0;
  /// The features: a vertex of A inside B (b is the face of B nearest it), a vertex of B inside
  /// A (a is the face of A nearest it), or an edge of each passing through the other. When one
  /// part contains the other without crossing it, the contained part's element is unset (index -1).
  ElementRef a, b;
  /// The deepest point, in B.
  Eigen::Vector3d p_B = Eigen::Vector3d::Zero();
};

/// True when A and B penetrate through uA or uB of some PC of `cf`, or through an element
/// directly connected to uA or uB (the faces incident to any vertex of uA's or uB's closure).
/// Every triangle of those faces of A is classified against every triangle of those faces of B
/// (ClassifyTrianglePair, triangle_contact.h); any crossing is a local penetration. The PCs
/// need not hold at X_BA.
/// @throws InputError when X_BA is not a rigid transform or a PC names an element out of range.
bool HasLocalPenetration(const ContactPair& pair, const ContactFormation& cf,
                         const Eigen::Isometry3d& X_BA);

/// The local penetration of HasLocalPenetration: the first one found, or with `deepest` the
/// deepest over the CF's stars; std::nullopt when there is none.
std::optional<Penetration> FindLocalPenetration(const ContactPair& pair, const ContactFormation& cf,
                                                const Eigen::Isometry3d& X_BA,
                                                bool deepest = false);

/// True when the interiors of A and B overlap anywhere (boundary crossing or containment).
/// Candidate triangle pairs are those whose FCL bounding volumes come within the contact
/// tolerance; each is classified exactly. Without a crossing, a sample point (vertex or triangle
/// centroid) of each part off the other's surface decides containment by winding number.
/// @throws InputError when X_BA is not a rigid transform.
bool HasGlobalOverlap(const ContactPair& pair, const Eigen::Isometry3d& X_BA);

/// The deepest overlap of A and B anywhere (the penetration HasGlobalOverlap detects), or
/// std::nullopt when they do not overlap.
/// @throws InputError when X_BA is not a rigid transform.
std::optional<Penetration> FindPenetration(const ContactPair& pair, const Eigen::Isometry3d& X_BA);

}  // namespace cfplan
