#pragma once
/// @file
/// Valid contact configurations (paper §3): every PC of the CF holds, no other PC holds, and there
/// is no local penetration; globally valid when, in addition, A and B overlap nowhere.

#include <Eigen/Geometry>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_pair.h"
#include "cfplan/core/identification.h"

namespace cfplan {

/// The verdict on one configuration for one CF, from contact identification.
struct ValidityReport {
  /// What identification found at the pose.
  Identification identified;
  /// identified.cf == the requested CF.
  bool cf_matches = false;
  /// No local penetration through the requested CF's elements.
  bool locally_valid = false;
  /// No overlap anywhere (only computed when asked; false otherwise).
  bool globally_valid = false;
  /// cf_matches && no degenerate contact (e-e-t, e-v, v-e, v-v: "no other contact holds")
  /// && locally_valid (&& globally_valid when asked).
  bool valid = false;
};

/// Checks X_BA against `cf` with contact identification and the penetration tests.
/// @param check_global also test for overlap anywhere (FCL candidates, exact classification).
ValidityReport CheckConfiguration(const ContactPair& pair, const ContactFormation& cf,
                                  const Eigen::Isometry3d& X_BA, bool check_global = false);

/// CheckConfiguration(pair, cf, X_BA, check_global).valid, stopping at the first failed test
/// (local penetration, then identification, then global overlap: a penetrating candidate is
/// rejected without an identification); for samplers' inner loops. Like CheckConfiguration, it
/// throws for a CF naming an element the parts do not have.
bool IsValidConfiguration(const ContactPair& pair, const ContactFormation& cf,
                          const Eigen::Isometry3d& X_BA, bool check_global = false);

}  // namespace cfplan
