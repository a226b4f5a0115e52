#pragma once
/// @file
/// Named tolerances of the sampling module (CONTRIBUTING.md, Conventions, "Named tolerances").
/// Kept here rather than in core/tolerances.h because only the sampler uses them.

namespace cfplan {

/// Two contact planes are parallel when the sine of their angle is below this (dimensionless).
/// Looser than the contact angular tolerance because the planes come from sampled poses whose
/// rotations carry round-off from long sampling chains.
inline constexpr double kParallelContactPlaneSine = 1e-6;

/// A contact event (vertex reaching a face, edge reaching an edge) counts when its point lies
/// within this many contact tolerances of the element: event roots are computed in closed form
/// but lose digits near tangency, and counting a near miss only shrinks the sampled range.
inline constexpr double kEventOnElementFactor = 1e3;

/// Projection sampler: initial random perturbation, translation relative to A's bounding-box
/// diagonal and rotation [rad].
inline constexpr double kProjectionInitialTranslation = 0.05;
inline constexpr double kProjectionInitialRotation = 0.1;

}  // namespace cfplan
