#include "cfplan/core/pose.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "cfplan/core/error.h"
#include "cfplan/core/number_text.h"

namespace cfplan {
namespace {
// A quaternion read from a file is accepted when its norm is within this of 1; it is then
// normalised exactly. Files print quaternions with ~6-9 digits.
constexpr double kQuaternionNormTolerance = 1e-6;
// Orthonormality tolerance of a rotation matrix (dimensionless).
constexpr double kRotationTolerance = 1e-9;
}  // namespace

Eigen::Isometry3d PoseFromArray(const PoseArray& v, const std::string& what) {
  for (int i = 0; i < 7; ++i) {
    CFPLAN_THROW_UNLESS(std::isfinite(v[i]), what, "[", i, "] is not a finite number");
  }
  Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);
  const double norm = q.norm();
  CFPLAN_THROW_UNLESS(std::abs(norm - 1.0) <= kQuaternionNormTolerance, what,
                      ": quaternion [qw,qx,qy,qz] = [", v[3], ",", v[4], ",", v[5], ",", v[6],
                      "] is not unit (norm ", norm, ")");
  q.normalize();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = q.toRotationMatrix();
  X.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  return X;
}

Eigen::Isometry3d ParsePose(const std::string& text, const std::string& what) {
  std::string cleaned = text;
  for (char& c : cleaned) {
    if (c == ',' || c == '[' || c == ']') c = ' ';
  }
  std::istringstream in(cleaned);
  PoseArray values{};
  int count = 0;
  std::string token;
  while (in >> token) {
    CFPLAN_THROW_UNLESS(count < 7, what, ": expected 7 numbers x,y,z,qw,qx,qy,qz, got more in '",
                        text, "'");
    // The one number grammar of cfplan (number_text.h), as in scenario files.
    const double value = ParseReal(token, internal::StrCat(what, "[", count, "]"));
    values[count++] = value;
  }
  CFPLAN_THROW_UNLESS(count == 7, what, ": expected 7 numbers x,y,z,qw,qx,qy,qz, got ", count,
                      " in '", text, "'");
  return PoseFromArray(values, what);
}

PoseArray PoseToArray(const Eigen::Isometry3d& X) {
  Eigen::Quaterniond q(X.rotation());
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const Eigen::Vector3d t = X.translation();
  return {t.x(), t.y(), t.z(), q.w(), q.x(), q.y(), q.z()};
}

std::string PoseToText(const Eigen::Isometry3d& X) {
  std::ostringstream out;
  out.precision(std::numeric_limits<double>::max_digits10);
  const PoseArray values = PoseToArray(X);
  for (std::size_t i = 0; i < values.size(); ++i) out << (i ? "," : "") << values[i];
  return out.str();
}

bool IsRigidTransform(const Eigen::Isometry3d& X) {
  if (!X.matrix().allFinite()) return false;
  const Eigen::Matrix3d R = X.linear();
  return (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() <= kRotationTolerance &&
         R.determinant() > 0.0;
}

}  // namespace cfplan
