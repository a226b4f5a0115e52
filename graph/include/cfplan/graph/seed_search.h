#pragma once
/// @file
/// Seeds for the neighbours of a CF (DESIGN.md, "Contact-state graph", step 2): a configuration
/// that satisfies exactly the neighbour CF with no penetration, found by a small motion from a
/// configuration of the parent CF and verified by contact identification.

#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_pair.h"
#include "cfplan/core/random.h"

namespace cfplan {

/// Budget and step sizes of a seed search.
struct SeedSearchOptions {
  /// Configurations of the parent CF to start from besides its seed (drawn by SampleContacts
  /// from the seed), for neighbours that no small motion from the seed reaches (e.g. a face
  /// resting on the far rim of another), >= 0.
  int parent_samples = 32;
  /// Perturbed and projected tries per start configuration, >= 1.
  int tries_per_start = 24;
  /// Perturbation sizes: translations from min_step to max_step times A's bounding-box diagonal,
  /// rotations from min_step to max_step radians, log-uniformly; 0 < min_step <= max_step.
  double min_step = 1e-3;
  double max_step = 0.2;
  /// Require global validity (no overlap anywhere) of the seed.
  bool globally_valid = false;
};

/// Outcome of a seed search.
struct SeedSearchResult {
  /// A valid configuration of the target CF, when one was found.
  std::optional<Eigen::Isometry3d> seed;
  /// Candidate configurations judged by identification.
  int tries = 0;
};

/// Searches a configuration of `target` near configurations of `parent`: each start (the parent's
/// seed, then samples of the parent CF) is perturbed by a random twist about A's centre, projected
/// onto `target`'s contact equations (ProjectOntoContactFormation; none for the empty CF) and
/// judged by CheckConfiguration. Deterministic for a given generator state.
/// @throws InputError when `parent_seed` does not satisfy `parent`, an element does not exist or
///   an option is out of range.
SeedSearchResult FindNeighbourSeed(const ContactPair& pair, const ContactFormation& parent,
                                   const Eigen::Isometry3d& parent_seed,
                                   const ContactFormation& target, RandomGenerator& rng,
                                   const SeedSearchOptions& options = {});

/// The starts FindNeighbourSeed uses for `parent`: its seed, then `options.parent_samples`
/// samples of the parent CF drawn from it.
/// @throws InputError as FindNeighbourSeed.
std::vector<Eigen::Isometry3d> SeedSearchStarts(const ContactPair& pair,
                                                const ContactFormation& parent,
                                                const Eigen::Isometry3d& parent_seed,
                                                RandomGenerator& rng,
                                                const SeedSearchOptions& options = {});

/// FindNeighbourSeed from given start configurations (e.g. SeedSearchStarts, computed once for
/// all the neighbours of one parent).
SeedSearchResult FindSeedNear(const ContactPair& pair, const std::vector<Eigen::Isometry3d>& starts,
                              const ContactFormation& target, RandomGenerator& rng,
                              const SeedSearchOptions& options = {});

}  // namespace cfplan
