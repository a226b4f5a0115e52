#pragma once
// The Y step of the two-PC sampler (paper §3.2, rotate_1dof(2, ...)): A translated by d along v
// (on CP1, perpendicular to the contact line), then turned about a line through PC1 (r through
// c + d v) by the smallest angle that restores PC2. The Hybrid Method draws d and checks the
// result; these functions give the values of d worth drawing: those after which the rotation can
// restore PC2 at all, narrowed by conditions that every valid result meets (PC1's point or edge
// still on its face; the elements of both PCs not turned into the faces they touch). Internal to
// cfplan_sampling.

#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_constraints.h"
#include "cfplan/core/contact_pair.h"
#include "cfplan/core/random.h"
#include "contact_events.h"
#include "sampling_geometry.h"

namespace cfplan::sampling_internal {

// A closed interval [lo, hi] of a motion parameter (not necessarily containing 0).
struct Segment {
  double lo = 0.0;
  double hi = 0.0;
};

// Uniform over the union of disjoint segments (by length); their first point when the union has
// length 0, and 0 when there is none.
double UniformInUnion(const std::vector<Segment>& parts, RandomGenerator& rng);

// The constraint of `pc` that a guarded rotation restores: a signed distance that vanishes when
// the PC's contact is restored (point and line PCs; for a line PC its first constraint, an end
// of the line). nullopt for plane PCs, which a guarded rotation never restores.
std::optional<ContactConstraint> RestoringConstraint(const ContactPair& pair,
                                                     const PrincipalContact& pc);

// The root of f nearest to 0 (the guarded rotation's angle); nullopt when f has no root.
std::optional<double> SmallestRestoringAngle(const TrigTerms& f);

// pc2's restoring equation at the translation d: f0 + d df (every coefficient is affine in d).
struct AffineRestoring {
  TrigTerms f0, df;
  // The d at which t is a root (nullopt when no d, or every d, makes it one).
  std::optional<double> TranslationWithRoot(double t) const;
};

// One Y step's motion from X_BA: translation by d along unit v_B, then the guarded rotation
// about unit r_B through c_B + d v_B that restores pc2 (its RestoringConstraint, `restoring`,
// whose equation in d is `affine`). Made by MakeGuardedRestoration.
struct GuardedRestoration {
  const ContactPair* pair = nullptr;
  const PrincipalContact* pc2 = nullptr;
  std::optional<ContactConstraint> restoring;
  std::optional<AffineRestoring> affine;
  Eigen::Isometry3d X_BA = Eigen::Isometry3d::Identity();
  Eigen::Vector3d v_B = Eigen::Vector3d::UnitX();
  Eigen::Vector3d r_B = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d c_B = Eigen::Vector3d::Zero();

  // The restoring constraint as f(t) = a cos t + b sin t + c under the rotation by t after the
  // translation by d; nullopt for a plane PC.
  std::optional<TrigTerms> Equation(double d) const;
  // The rotation angle after the translation by d; nullopt when no rotation restores pc2.
  std::optional<double> Angle(double d) const;
  // A's pose after the translation by d and the rotation; nullopt as for Angle.
  std::optional<Eigen::Isometry3d> Pose(double d) const;
};

// The Y step's motion, with pc2's restoring constraint and its equation in d computed once.
GuardedRestoration MakeGuardedRestoration(const ContactPair& pair, const PrincipalContact& pc2,
                                          const Eigen::Isometry3d& X_BA, const Eigen::Vector3d& v_B,
                                          const Eigen::Vector3d& r_B, const Eigen::Vector3d& c_B);

// The parts of iv holding the translations d after which the rotation can restore pc2 at all
// (every coefficient of pc2's restoring equation is affine in d, so this is a quadratic
// inequality, solved exactly). A d outside them never gives a valid sample.
std::vector<Segment> RestorableTranslations(const GuardedRestoration& y, const Interval& iv);

// The parts of `restorable` left after removing translations whose result cannot be valid:
// PC1's point (v-f) or edge (e-f), which the rotation keeps in place, off its face; or an edge
// of a vertex, or a face of an edge, of either PC (A's element on B's face, or B's on A's) turned
// into the face it touches. Each condition changes only where the rotation angle crosses one of
// finitely many values (found exactly), so each piece between them is kept or dropped by its
// midpoint. Resampling within the result accepts exactly the values it would accept within
// `restorable`, with fewer tries.
std::vector<Segment> ValidRestorations(const GuardedRestoration& y, const PrincipalContact& pc1,
                                       const PolyhedronTables& tables_B,
                                       const std::vector<Segment>& restorable);

}  // namespace cfplan::sampling_internal
