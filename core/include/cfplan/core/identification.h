#pragma once
/// @file
/// Contact identification: given a pose, the CF that holds there and any degenerate contacts
/// (DESIGN.md, Vocabulary). The independent judge of the sampler's and the graph's outputs.

#include <vector>

#include <Eigen/Geometry>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_pair.h"

namespace cfplan {

/// The contacts found at a pose.
struct Identification {
  /// The principal contacts: every touching element pair of a non-degenerate type that is not
  /// dominated by another touching pair (a pair whose elements contain both of its elements).
  ContactFormation cf;
  /// Degenerate contacts (e-e-t, e-v, v-e, v-v) that are not dominated, sorted.
  std::vector<Contact> degenerate;
};

/// Identifies the contacts between A (at X_BA) and B.
/// @param X_BA pose of A in B. @pre IsRigidTransform(X_BA).
Identification Identify(const ContactPair& pair, const Eigen::Isometry3d& X_BA);

/// True when PC `pc` holds at X_BA: its elements touch with a region of its type, and no other
/// touching pair dominates it (paper §2.1: neither element is a boundary element of another
/// contacting element of that contact).
bool PrincipalContactHolds(const ContactPair& pair, const PrincipalContact& pc,
                           const Eigen::Isometry3d& X_BA);

}  // namespace cfplan
