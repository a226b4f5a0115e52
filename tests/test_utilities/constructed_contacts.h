#pragma once
/// @file
/// A generator of constructed contact cases (issue: "a contact model you can trust"): for every PC
/// type and for B's element in every neighbourhood (face interior, outer boundary, hole rim,
/// concave edge, a vertex where concave and convex edges meet), poses of a convex part A whose
/// CF, dofs and validity are known by construction, plus copies displaced along the contact
/// normal by +-0.5 and +-2 contact tolerances.
///
/// "By construction": B's surface near the contact is described by hand from the models' printed
/// decimals as a convex region of free space (a *domain*) bounded by planar *patches* of B (a
/// face with its holes, or an edge or vertex under a supporting plane). A is rotated so that a
/// chosen element faces a patch, translated onto it, and kept strictly inside every other bound of
/// the domain. The contacts are then the elements of A lying in a patch's plane, clipped to the
/// patch, which the generator computes with its own 2-D geometry (plane_geometry.h), never with
/// the library's predicates.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_pair.h"

namespace cfplan::testing {

/// One constructed configuration and what must be found there.
struct ConstructedCase {
  /// "<type>/<neighbourhood>" of the PC under test, e.g. "e-f/hole rim", or "<types>/<where>"
  /// for a multi-PC family, e.g. "e-f+f-f/concave edge".
  std::string family;
  /// Index of the pair (A shape, B model) in ConstructedCaseGenerator::pairs().
  int pair = 0;
  Eigen::Isometry3d X_BA = Eigen::Isometry3d::Identity();
  /// Displacement along the primary contact normal, in contact tolerances (0, +-0.5, +-2).
  double displacement = 0.0;
  /// The CF that holds (empty when nothing touches); meaningless when `penetrating`.
  ContactFormation cf;
  /// Total dofs of `cf` (6 for the empty CF).
  int dof = 6;
  /// A and B overlap by more than the tolerance (locally, through the PC's elements).
  bool penetrating = false;
};

/// Builds the models and pairs once and generates cases from a seed.
class ConstructedCaseGenerator {
 public:
  ConstructedCaseGenerator();
  ~ConstructedCaseGenerator();

  /// About `per_family` base configurations per family and neighbourhood (each with its four
  /// displaced copies), deterministic for a seed.
  std::vector<ConstructedCase> Generate(int per_family, std::uint64_t seed) const;

  /// Pair i: "<A shape> on <B model>".
  const ContactPair& pair(int i) const;
  const std::string& pair_name(int i) const;
  int num_pairs() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace cfplan::testing
