#pragma once
/// @file
/// Discovery of locally most constrained (LMC) CFs by guarded motions (DESIGN.md, "Contact-state
/// graph", step 1): from a configuration, A translates along a random direction that keeps its
/// contacts until a new contact appears, and again from there, until no free translation is left.
/// Gives the generator goal CFs when the goal pose itself has no contact (e.g. a peg seated in a
/// hole with clearance) and further goals next to a given one.

#include <vector>

#include <Eigen/Geometry>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_pair.h"
#include "cfplan/core/random.h"
#include "cfplan/graph/contact_state_graph.h"

namespace cfplan {

/// Budget of a discovery.
struct LmcSearchOptions {
  /// Independent walks from the start configuration, >= 1.
  int walks = 16;
  /// Guarded translations kept per walk at most, >= 1.
  int max_steps = 8;
  /// Directions tried per step before the walk ends, >= 1.
  int directions_per_step = 4;
  /// Longest guarded translation, as a multiple of the sum of A's and B's bounding-box
  /// diagonals, > 0.
  double max_distance = 1.0;
};

/// What the walks found.
struct LmcSearchResult {
  /// The CFs the walks ended in (non-empty, unique, in the order first found), each with the
  /// configuration reached (a valid configuration of it).
  std::vector<GoalCf> cfs;
  /// paths[i]: the guarded motion that reached cfs[i], as the configurations where its
  /// translations started and stopped (the start first, cfs[i].seed_X_BA last). Every straight
  /// segment between consecutive poses is free of new contacts by construction (a planner may
  /// follow it backwards from the CF to a start or goal without contact).
  std::vector<std::vector<Eigen::Isometry3d>> paths;
  /// Guarded translations performed, and those whose stop was kept (a valid configuration of a
  /// CF holding every PC of the walk's current CF).
  int motions = 0;
  int kept = 0;
};

/// Runs `options.walks` walks from X_BA, a valid configuration of `cf` (the empty CF for a pose
/// without contact, which must then not overlap B anywhere). Each step draws a unit direction
/// uniformly from the CF's free translations (FreeTranslationDirections) and moves by
/// GuardedTranslation; the stop is kept when contact identification finds a valid configuration of
/// a CF containing every PC of the current one (a new PC gained), and becomes the current state;
/// otherwise another direction is drawn (up to `directions_per_step`). A walk ends when its CF has
/// no free translation left, after `max_steps` kept steps, or when no direction tried gains a PC.
/// Only translations are guarded: an LMC found here may keep rotational freedom.
/// Deterministic for a given generator state.
/// @throws InputError when X_BA is not a valid configuration of `cf` or an option is out of range.
LmcSearchResult DiscoverLmcCfs(const ContactPair& pair, const ContactFormation& cf,
                               const Eigen::Isometry3d& X_BA, RandomGenerator& rng,
                               const LmcSearchOptions& options = {});

}  // namespace cfplan
