#include "cfplan/core/projection.h"

#include <Eigen/SVD>

#include "cfplan/core/contact_constraints.h"

namespace cfplan {

Eigen::Isometry3d ApplyTwist(const Eigen::Isometry3d& X_BA, const Eigen::Matrix<double, 6, 1>& xi,
                             const Eigen::Vector3d& o_B, double scale) {
  const Eigen::Vector3d w = xi.tail<3>() / scale;
  const double angle = w.norm();
  const Eigen::Matrix3d R = angle > 0.0 ? Eigen::AngleAxisd(angle, w / angle).toRotationMatrix()
                                        : Eigen::Matrix3d::Identity();
  Eigen::Isometry3d Y = Eigen::Isometry3d::Identity();
  Y.linear() = Eigen::Quaterniond(R * X_BA.linear()).normalized().toRotationMatrix();
  Y.translation() = o_B + xi.head<3>() + R * (X_BA.translation() - o_B);
  return Y;
}

std::optional<Eigen::Isometry3d> ProjectOntoContactFormation(const ContactPair& pair,
                                                             const ContactFormation& cf,
                                                             const Eigen::Isometry3d& X_BA) {
  constexpr int kMaxIterations = 30;
  // Rotations scaled by A's size, so that the twist's columns are all lengths.
  const double scale = pair.moving().diagonal();
  const double stop = kProjectionResidualFactor * pair.tolerances().length;
  Eigen::Isometry3d X = X_BA;
  for (int it = 0; it <= kMaxIterations; ++it) {
    const Eigen::VectorXd r = ContactConstraintResiduals(pair, cf, X);
    if (r.size() == 0 || r.lpNorm<Eigen::Infinity>() <= stop) return X;
    if (it == kMaxIterations) break;
    const Eigen::Vector3d o = X * pair.moving().bounding_box().center();
    Eigen::Matrix<double, Eigen::Dynamic, 6> J = ContactConstraintJacobian(pair, cf, X, o);
    J.rightCols<3>() /= scale;
    // Thin U and V need a dynamic column count (Eigen asserts it in builds without NDEBUG).
    const Eigen::MatrixXd J_dynamic = J;
    const Eigen::Matrix<double, 6, 1> step =
        J_dynamic.jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(-r);
    X = ApplyTwist(X, step, o, scale);
  }
  return std::nullopt;
}

}  // namespace cfplan
