#include "cfplan/core/dof.h"
#include "cfplan/core/logging.h"

#include <vector>

#include <spdlog/spdlog.h>
#include <Eigen/SVD>

#include "cfplan/core/contact_constraints.h"
#include "cfplan/core/contact_geometry.h"
#include "cfplan/core/error.h"

namespace cfplan {
namespace {

// Checks that every PC of `cf` touches at X_BA with a region of its type, and returns the
// centroid of the regions' points (a reference point of the twist that keeps the Jacobian's
// moment columns of the size of the contact region).
Eigen::Vector3d CheckTouchingAndCentroid(const ContactPair& pair, const ContactFormation& cf,
                                         const Eigen::Isometry3d& X_BA) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int count = 0;
  for (const PrincipalContact& pc : cf.pcs()) {
    const std::optional<ContactRegion> region = TouchingRegion(pair, pc, X_BA);
    CFPLAN_THROW_UNLESS(region.has_value(), "PC ", pc.ToString(), " of CF '", cf.ToString(),
                        "' does not touch at the given pose (", ContactTypeName(pc.type()),
                        " region expected)");
    for (const Eigen::Vector3d& p_B : region->points_B) sum += p_B;
    count += static_cast<int>(region->points_B.size());
  }
  return count > 0 ? Eigen::Vector3d(sum / count) : Eigen::Vector3d::Zero();
}

// Rank of M by SVD: singular values above relative_threshold times the largest.
int NumericalRank(const Eigen::MatrixXd& M, double relative_threshold) {
  if (M.rows() == 0) return 0;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(M);
  const Eigen::VectorXd& sigma = svd.singularValues();
  if (sigma.size() == 0 || !(sigma(0) > 0.0)) return 0;
  int rank = 0;
  for (int i = 0; i < sigma.size(); ++i) rank += sigma(i) > relative_threshold * sigma(0);
  return rank;
}

}  // namespace

Eigen::Matrix<double, Eigen::Dynamic, 6> ConstraintJacobian(const ContactPair& pair,
                                                            const ContactFormation& cf,
                                                            const Eigen::Isometry3d& X_BA) {
  CheckTouchingAndCentroid(pair, cf, X_BA);
  Eigen::Matrix<double, Eigen::Dynamic, 6> J =
      ContactConstraintJacobian(pair, cf, X_BA, Eigen::Vector3d::Zero());
  J.rightCols<3>() /= pair.tolerances().scale;
  return J;
}

DegreesOfFreedom ComputeDof(const ContactPair& pair, const ContactFormation& cf,
                            const Eigen::Isometry3d& X_BA) {
  DegreesOfFreedom dof;
  if (cf.empty()) return dof;
  // The rank does not depend on the reference point of the twist; the centroid of the contact
  // regions keeps the moment columns of the size of the contact region, whatever the distance of
  // B's origin.
  const Eigen::Vector3d centroid = CheckTouchingAndCentroid(pair, cf, X_BA);
  Eigen::Matrix<double, Eigen::Dynamic, 6> J = ContactConstraintJacobian(pair, cf, X_BA, centroid);
  J.rightCols<3>() /= pair.tolerances().scale;
  const double threshold = pair.tolerances().rank;
  const int rank = NumericalRank(J, threshold);
  const int normal_rank = NumericalRank(J.leftCols<3>(), threshold);
  dof.total = 6 - rank;
  dof.translational = 3 - normal_rank;
  dof.rotational = dof.total - dof.translational;
  Logger().trace("ComputeDof '{}': {} rows, rank {}, normal rank {}", cf.ToString(), J.rows(), rank,
                 normal_rank);
  return dof;
}

}  // namespace cfplan
