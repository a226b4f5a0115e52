#include "cfplan/core/dof.h"

#include <vector>

#include <Eigen/SVD>
#include <spdlog/spdlog.h>

#include "cfplan/core/contact_geometry.h"
#include "cfplan/core/error.h"

namespace cfplan {
namespace {

// One point constraint: the contact normal n_B at the point p_B, both in B.
struct PointConstraint {
  Eigen::Vector3d p_B;
  Eigen::Vector3d n_B;
};

std::vector<PointConstraint> PointConstraints(const ContactPair& pair, const ContactFormation& cf,
                                              const Eigen::Isometry3d& X_BA) {
  std::vector<PointConstraint> constraints;
  for (const PrincipalContact& pc : cf.pcs()) {
    const std::optional<ContactRegion> region = TouchingRegion(pair, pc, X_BA);
    CFPLAN_THROW_UNLESS(region.has_value(), "PC ", pc.ToString(), " of CF '", cf.ToString(),
                        "' does not touch at the given pose (",
                        ContactTypeName(pc.type()), " region expected)");
    const int expected = ConstraintCount(pc.contact_class());
    const int count = static_cast<int>(region->points_B.size());
    // A plane PC's overlap polygon has at least 3 vertices; lines 2 ends; points 1.
    CFPLAN_DEMAND(pc.contact_class() == ContactClass::kPlane ? count >= expected
                                                             : count == expected,
                  "PC ", pc.ToString(), ": contact region has ", count, " points");
    for (const Eigen::Vector3d& p_B : region->points_B) constraints.push_back({p_B, region->n_B});
  }
  return constraints;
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

Eigen::Matrix<double, Eigen::Dynamic, 6> Rows(const std::vector<PointConstraint>& constraints,
                                              const Eigen::Vector3d& p_BO, double scale) {
  Eigen::Matrix<double, Eigen::Dynamic, 6> J(static_cast<int>(constraints.size()), 6);
  for (int i = 0; i < J.rows(); ++i) {
    const PointConstraint& c = constraints[i];
    J.row(i).head<3>() = c.n_B.transpose();
    J.row(i).tail<3>() = ((c.p_B - p_BO).cross(c.n_B) / scale).transpose();
  }
  return J;
}

}  // namespace

Eigen::Matrix<double, Eigen::Dynamic, 6> ConstraintJacobian(const ContactPair& pair,
                                                            const ContactFormation& cf,
                                                            const Eigen::Isometry3d& X_BA) {
  return Rows(PointConstraints(pair, cf, X_BA), Eigen::Vector3d::Zero(),
              pair.tolerances().scale);
}

DegreesOfFreedom ComputeDof(const ContactPair& pair, const ContactFormation& cf,
                            const Eigen::Isometry3d& X_BA) {
  const std::vector<PointConstraint> constraints = PointConstraints(pair, cf, X_BA);
  DegreesOfFreedom dof;
  if (constraints.empty()) return dof;
  // The rank does not depend on the reference point of the twist; taking the centroid of the
  // contact points keeps the moment columns of the size of the contact region, whatever the
  // distance of B's origin.
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const PointConstraint& c : constraints) centroid += c.p_B;
  centroid /= static_cast<double>(constraints.size());
  const Eigen::Matrix<double, Eigen::Dynamic, 6> J =
      Rows(constraints, centroid, pair.tolerances().scale);
  const double threshold = pair.tolerances().rank;
  const int rank = NumericalRank(J, threshold);
  const int normal_rank = NumericalRank(J.leftCols<3>(), threshold);
  dof.total = 6 - rank;
  dof.translational = 3 - normal_rank;
  dof.rotational = dof.total - dof.translational;
  spdlog::trace("ComputeDof '{}': {} rows, rank {}, normal rank {}", cf.ToString(), J.rows(), rank,
                normal_rank);
  return dof;
}

}  // namespace cfplan
