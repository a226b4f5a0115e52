#pragma once
/// @file
/// Named constants of the planning module (CONTRIBUTING.md, Conventions, "Named tolerances"),
/// kept here rather than in core/tolerances.h because only the planner uses them.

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

namespace cfplan {

/// Two candidate directions of a guarded or escape motion whose unit vectors have a cosine
/// above this are the same direction (the second is not tried).
inline constexpr double kDirectionDuplicateCosine = 1.0 - 1e-9;

/// Longest guarded or escape translation, as a multiple of A's and B's bounding-box diagonals
/// together (dimensionless): beyond it, nothing can be met.
inline constexpr double kGuardedReachFactor = 1.0;

/// Default cost of one PC change (one edge of the contact-state graph) in a CF sequence,
/// relative to A's bounding radius (dimensionless): how much longer a sequence's seed-to-seed
/// distance may be to save one contact change.
inline constexpr double kDefaultRelativePcChangeCost = 0.5;

/// Default penalty added to an edge of the contact-state graph each time a segment across it
/// failed, relative to A's bounding radius (dimensionless).
inline constexpr double kDefaultRelativeFailurePenalty = 2.0;

/// The free directions of a CF (the null space of its contact-constraint rows) are computed
/// with the rotation columns scaled by A's bounding radius; singular values below this times
/// the largest count as zero (as kDefaultRankTolerance for dofs).
inline constexpr double kHybridRankTolerance = 1e-9;

}  // namespace cfplan
