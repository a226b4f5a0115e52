#pragma once
/// @file
/// Local and global penetration tests (paper §3; DESIGN.md). Both classify triangle pairs with
/// cfplan's own exact predicates (touching within tolerance, or crossing); FCL only proposes
/// candidate pairs for the global test.

#include <Eigen/Geometry>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_pair.h"

namespace cfplan {

/// True when A and B penetrate through uA or uB of some PC of `cf`, or through an element
/// directly connected to uA or uB (the faces incident to any vertex of uA's or uB's closure).
/// Every triangle of those faces of A is classified against every triangle of those faces of B
/// (ClassifyTrianglePair, triangle_contact.h); any crossing is a local penetration. The PCs
/// need not hold at X_BA.
/// @throws InputError when X_BA is not a rigid transform or a PC names an element out of range.
bool HasLocalPenetration(const ContactPair& pair, const ContactFormation& cf,
                         const Eigen::Isometry3d& X_BA);

/// True when the interiors of A and B overlap anywhere (boundary crossing or containment).
/// Candidate triangle pairs are those whose FCL bounding volumes come within the contact
/// tolerance; each is classified exactly. Without a crossing, a sample point (vertex or triangle
/// centroid) of each part off the other's surface decides containment by winding number.
/// @throws InputError when X_BA is not a rigid transform.
bool HasGlobalOverlap(const ContactPair& pair, const Eigen::Isometry3d& X_BA);

}  // namespace cfplan
