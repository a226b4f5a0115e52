#pragma once
/// @file
/// Named constants of the planning module (STYLE.md §9), kept here rather than in
/// core/tolerances.h because only the planner uses them.

namespace cfplan {

/// Default resolution of compliant local paths: the largest translation step of A's reference
/// point (its bounding-box centre) between consecutive waypoints, relative to A's bounding-box
/// diagonal. The largest rotation step [rad] is the same length divided by A's bounding radius,
/// so that no point of A moves much more than this per step.
inline constexpr double kDefaultRelativePathResolution = 0.02;

/// How many times a step between two projected waypoints that exceeds the resolution is halved
/// (each half projected and checked again) before the local path is declared a failure.
inline constexpr int kDefaultMaxSubdivisionDepth = 6;

/// An endpoint of a compliant path in a neighbour CF must also satisfy the path's own contact
/// equations within this many contact tolerances (it lies on the boundary of the path's CF).
inline constexpr double kEndpointResidualFactor = 1e3;

}  // namespace cfplan
