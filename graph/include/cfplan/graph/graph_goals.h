#pragma once
/// @file
/// The goal CFs a contact-state graph is grown from, as `cfplan graph` and the Python bindings'
/// `Scenario.graph` choose them (DESIGN.md, "Contact-state graph", step 1): the goal CF, and the
/// CFs that guarded motions from the goal pose reach (always when the goal pose has no contact,
/// e.g. a peg seated in its hole with clearance).

#include <vector>

#include "cfplan/core/contact_pair.h"
#include "cfplan/core/random.h"
#include "cfplan/graph/contact_state_graph.h"
#include "cfplan/graph/lmc_discovery.h"

namespace cfplan {

/// Options of FindGraphGoals.
struct GraphGoalsOptions {
  /// Guarded-motion walks from the goal pose, >= 0; -1 (the default): 16 when the goal CF is
  /// empty (no contact), else 0.
  int lmc_walks = -1;
  /// Budget of each walk (its `walks` is replaced by the walks chosen above).
  LmcSearchOptions lmc;
};

/// The goals and how they were found.
struct GraphGoals {
  /// The goal CF (unless empty) first, then each CF the walks reached that is not yet a goal.
  std::vector<GoalCf> goals;
  /// Walks run (0: none, `lmc` is empty).
  int walks = 0;
  /// What the walks found.
  LmcSearchResult lmc;
};

/// The goals for `goal` (its CF may be empty when its pose has no contact).
/// @param goal the goal CF with a valid configuration of it (or the empty CF and a free pose).
/// @param rng consumed by the walks only; deterministic for a given generator state.
/// @throws InputError when no goal results (a goal pose without contact from which no walk
///         reached a contact, naming the pose), and as DiscoverLmcCfs.
GraphGoals FindGraphGoals(const ContactPair& pair, const GoalCf& goal, RandomGenerator& rng,
                          const GraphGoalsOptions& options = {});

}  // namespace cfplan
