#pragma once
/// @file
/// Seeds for the neighbours of a CF (DESIGN.md, "Contact-state graph", step 4): a configuration
/// that contact identification confirms is exactly the neighbour CF with no penetration, found
/// first by the motion that realises the neighbour by construction (ConstructNeighbourSeed),
/// then by a random search near configurations of the parent (FindSeedNear), and finally pushed
/// away from the nearest other contact (WidenSeedMargin) so that it lies inside its CF.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_pair.h"
#include "cfplan/core/random.h"
#include "cfplan/sampling/guarded_motion.h"

namespace cfplan {

/// Budget and step sizes of a random seed search.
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

/// How a construction ended.
enum class ConstructionOutcome {
  kRealised,    ///< a valid configuration of the target was constructed
  kNotOneStep,  ///< the target is not one relaxation step from the parent (nothing to construct)
  kNoMotion,    ///< no motion keeps the target's PCs while it separates the parent's removed PC
  kApart,       ///< the new PC's elements are apart, and no slide that keeps the parent brings
                ///< them together
  kBlocked,     ///< such a motion exists, but another contact stops it where it starts
  kRejected,    ///< the motion's end is not a valid configuration of the target
};

/// "realised", "not-one-step", "no-motion", "apart", "blocked", "rejected".
const char* ConstructionOutcomeName(ConstructionOutcome outcome);

/// Options of ConstructNeighbourSeed.
struct SeedConstructionOptions {
  /// Largest rotation [rad] and translation (times A's bounding-box diagonal) of the separating
  /// motion; the motion goes half way to the next contact event, at most this far.
  double max_rotation = 0.8;
  double max_translation = 0.25;
  /// Shorter motions tried (each a quarter of the previous) when the end is not valid, >= 0.
  int shorter_tries = 3;
  /// Require global validity (no overlap anywhere) of the constructed seed.
  bool globally_valid = true;
};
using SeedConstructionParams [[deprecated("use SeedConstructionOptions")]] =
    SeedConstructionOptions;

/// A constructed seed, or why there is none.
struct ConstructedSeed {
  /// A configuration of the target that CheckConfiguration accepts (outcome kRealised).
  std::optional<Eigen::Isometry3d> seed;
  ConstructionOutcome outcome = ConstructionOutcome::kNotOneStep;
  /// What stopped the construction, in words (empty when realised).
  std::string detail;
};

/// The motion that realises a less constrained neighbour `target` of `parent` by construction
/// (DESIGN.md step 4): `target` is `parent` with one PC p removed (dropped) or replaced by a PC q
/// of lower dimension. When q's elements do not touch at X_parent they are first brought together
/// by a translation that keeps `parent` (an edge slid to the middle of the face, or to cross the
/// edge it replaces p by), then A moves by the motion that keeps every PC of `target` exactly and
/// lifts p's other contact points: the rotation about the edge that stays for f-f -> e-f / f-e,
/// the pivot about the vertex or crossing point that stays for e-f -> v-f / e-e-c and f-e -> f-v
/// / e-e-c, the translation or rotation that keeps the remaining PCs for a dropped PC. The
/// motion goes half way to its next contact event (exact event search), at most
/// `options.max_rotation` / `max_translation`; its end, projected onto `target`'s contact
/// equations, is judged by CheckConfiguration.
/// @param X_parent a valid configuration of `parent`.
/// @throws InputError when an element does not exist.
ConstructedSeed ConstructNeighbourSeed(const GuardedMotions& motions,
                                       const ContactFormation& parent,
                                       const Eigen::Isometry3d& X_parent,
                                       const ContactFormation& target,
                                       const SeedConstructionOptions& options = {});

/// Options of WidenSeedMargin.
struct SeedMarginOptions {
  /// The margin wanted, in contact tolerances: pushes stop once the nearest other contact is at
  /// least this far, > 0.
  double wanted_tolerances = 1e4;
  /// Pushes (each along the free motion that best separates the nearest pair), >= 0.
  int max_pushes = 6;
  /// Samples of the CF drawn from the seed when the pushes fall short; the one with the largest
  /// margin is kept, >= 0.
  int samples = 8;
  /// Candidates (and hybrid iterations) the sampler tries per such sample, >= 1.
  int sample_tries = 20;
  /// Require global validity of the widened seed.
  bool globally_valid = true;
};
using SeedMarginParams [[deprecated("use SeedMarginOptions")]] = SeedMarginOptions;

/// A seed moved inside its CF.
struct WidenedSeed {
  /// The configuration (the input when nothing better was found).
  Eigen::Isometry3d X_BA = Eigen::Isometry3d::Identity();
  /// Its nearest contact not in the CF.
  ContactClearance clearance;
  /// Pushes applied, and whether a sample replaced the pushed seed.
  int pushes = 0;
  bool sampled = false;
};

/// Moves X_BA, a valid configuration of `cf`, away from the nearest contact that is not part of
/// `cf` (GuardedMotions::NearestOtherContact): along the free motion (FreeMotions) whose
/// velocity best separates the nearest pair, half way to that motion's next contact event, while
/// CheckConfiguration accepts the result and the margin grows; then, if still short of the
/// wanted margin, the best of `options.samples` samples of `cf`. Deterministic for a given
/// generator state (the generator is used by the sampling only).
/// @throws InputError when X_BA is not a valid configuration of `cf`.
WidenedSeed WidenSeedMargin(const GuardedMotions& motions, const ContactFormation& cf,
                            const Eigen::Isometry3d& X_BA, RandomGenerator& rng,
                            const SeedMarginOptions& options = {});

}  // namespace cfplan
