#include "cfplan/planning/hybrid_control.h"

#include <Eigen/SVD>

#include "cfplan/core/contact_constraints.h"
#include "cfplan/core/error.h"
#include "cfplan/core/pose.h"
#include "cfplan/planning/planning_tolerances.h"

namespace cfplan {

HybridControlDirections ComputeHybridControlDirections(const ContactPair& pair,
                                                       const ContactFormation& cf,
                                                       const Eigen::Isometry3d& X_BA) {
  CFPLAN_THROW_UNLESS(!cf.empty(), "hybrid control directions: the CF is empty (no contact)");
  CFPLAN_THROW_UNLESS(IsRigidTransform(X_BA),
                      "hybrid control directions: the pose is not a rigid transform");
  HybridControlDirections d;
  d.o_B = X_BA * pair.moving().bounding_box().center();
  d.constrained = ContactConstraintJacobian(pair, cf, X_BA, d.o_B);
  // In scaled coordinates (v, r ω) every column has a length unit, so the SVD's threshold and
  // the orthonormality of the free basis do not depend on the parts' size.
  const double r = 0.5 * pair.moving().diagonal();
  Eigen::Matrix<double, Eigen::Dynamic, 6> scaled = d.constrained;
  scaled.rightCols<3>() /= r;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(scaled, Eigen::ComputeFullV);
  const Eigen::VectorXd& sigma = svd.singularValues();
  const double largest = sigma.size() > 0 ? sigma(0) : 0.0;
  for (Eigen::Index i = 0; i < sigma.size(); ++i) {
    if (sigma(i) > kHybridRankTolerance * largest) ++d.rank;
  }
  const int free_count = 6 - d.rank;
  d.free.resize(free_count, 6);
  const Eigen::MatrixXd& V = svd.matrixV();
  for (int k = 0; k < free_count; ++k) {
    Eigen::Matrix<double, 6, 1> twist = V.col(d.rank + k);
    twist.tail<3>() /= r;  // back from r ω to ω
    d.free.row(k) = twist.transpose();
  }
  // Translational dofs: the free pure translations, 3 - rank of the force columns.
  Eigen::JacobiSVD<Eigen::MatrixXd> forces(d.constrained.leftCols<3>());
  const Eigen::VectorXd& fs = forces.singularValues();
  int force_rank = 0;
  for (Eigen::Index i = 0; i < fs.size(); ++i) {
    if (fs(i) > kHybridRankTolerance * (fs.size() > 0 ? fs(0) : 0.0)) ++force_rank;
  }
  d.dof.total = free_count;
  d.dof.translational = 3 - force_rank;
  d.dof.rotational = d.dof.total - d.dof.translational;
  return d;
}

}  // namespace cfplan
