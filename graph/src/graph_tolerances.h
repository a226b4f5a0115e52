#pragma once
/// @file
/// Named tolerances of the graph module, internal to it (as sampling_tolerances.h and
/// planning_tolerances.h are for theirs).

namespace cfplan {

/// LMC walks draw a direction as normal deviates times an orthonormal basis: a draw whose norm
/// is below this (dimensionless; about 1 on average) has no direction to normalise and is drawn
/// again.
inline constexpr double kRandomDirectionMinNorm = 1e-9;

}  // namespace cfplan
