#pragma once
/// @file
/// The seed search moved to the sampling module (DESIGN.md layout: sampling holds guarded motions
/// and the seed search, used by the graph and the planner); this header keeps the old include
/// path working.

#include "cfplan/sampling/seed_search.h"
