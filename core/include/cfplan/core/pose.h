#pragma once
/// @file
/// The one pose type of cfplan, `Eigen::Isometry3d` (CONTRIBUTING.md, Conventions: poses), and its
/// text/array form
/// `[x, y, z, qw, qx, qy, qz]` used by the CLI and every file (DESIGN.md, Interfaces).

#include <array>
#include <string>

#include <Eigen/Geometry>

namespace cfplan {

/// A pose as seven numbers: translation then unit quaternion (w first).
using PoseArray = std::array<double, 7>;

/// Builds a pose from `[x, y, z, qw, qx, qy, qz]`.
/// @param values seven finite numbers; the quaternion must have norm within 1e-6 of 1 and is then
///        normalised exactly.
/// @param what names the value in error messages (a key, an option).
/// @throws InputError naming `what` when a number is not finite or the quaternion is not unit.
Eigen::Isometry3d PoseFromArray(const PoseArray& values, const std::string& what = "pose");

/// Parses `"x,y,z,qw,qx,qy,qz"` (commas and/or spaces) into a pose; each number as in
/// number_text.h (the grammar of scenario files too).
/// @throws InputError naming `what` (and `what[i]` for a bad number) and the offending text.
Eigen::Isometry3d ParsePose(const std::string& text, const std::string& what = "pose");

/// `[x, y, z, qw, qx, qy, qz]` of a pose, with qw >= 0 (the canonical one of ±q).
PoseArray PoseToArray(const Eigen::Isometry3d& X);

/// PoseToArray as text, `x,y,z,qw,qx,qy,qz`, with round-trip precision (ParsePose reads it back).
std::string PoseToText(const Eigen::Isometry3d& X);

/// True when `X` is a finite rigid transform (rotation orthonormal within 1e-9, det +1).
bool IsRigidTransform(const Eigen::Isometry3d& X);

}  // namespace cfplan
