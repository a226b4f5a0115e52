#include "cfplan/sampling/guarded_motion.h"

#include <cmath>

#include <Eigen/SVD>

#include "cfplan/core/dof.h"
#include "cfplan/core/error.h"
#include "cfplan/sampling/sampling_tolerances.h"
#include "contact_events.h"
#include "sampling_geometry.h"

namespace cfplan {

std::vector<Eigen::Vector3d> FreeTranslationDirections(const ContactPair& pair,
                                                       const ContactFormation& cf,
                                                       const Eigen::Isometry3d& X_BA) {
  std::vector<Eigen::Vector3d> out;
  if (cf.empty()) {
    for (int i = 0; i < 3; ++i) out.push_back(Eigen::Vector3d::Unit(i));
    return out;
  }
  // The force columns of the constraint rows are the contact normals.
  const Eigen::MatrixXd N = ConstraintJacobian(pair, cf, X_BA).leftCols(3);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(N, Eigen::ComputeFullV);
  const Eigen::VectorXd& sigma = svd.singularValues();
  const double threshold = pair.tolerances().rank * (sigma.size() > 0 ? sigma(0) : 0.0);
  int rank = 0;
  for (int i = 0; i < sigma.size(); ++i) rank += sigma(i) > threshold;
  for (int i = rank; i < 3; ++i) out.push_back(svd.matrixV().col(i).normalized());
  return out;
}

std::optional<GuardedStop> GuardedTranslation(const ContactPair& pair, const ContactFormation& cf,
                                              const Eigen::Isometry3d& X_BA,
                                              const Eigen::Vector3d& v_B, double max_distance) {
  CFPLAN_THROW_UNLESS(std::abs(v_B.norm() - 1.0) <= 1e-9, "guarded translation: direction ",
                      v_B.transpose(), " is not a unit vector");
  CFPLAN_THROW_UNLESS(max_distance > 0.0, "guarded translation: max_distance ", max_distance,
                      " must be positive");
  for (const PrincipalContact& pc : cf.pcs()) {
    CheckElementExists(pair.moving(), pc.a, "A");
    CheckElementExists(pair.fixed(), pc.b, "B");
  }
  using namespace sampling_internal;
  const PolyhedronTables tables_A = BuildTables(pair.moving());
  const PolyhedronTables tables_B = BuildTables(pair.fixed());
  EventContext events;
  events.pair = &pair;
  events.tables_A = &tables_A;
  events.tables_B = &tables_B;
  events.on_element_tol = kEventOnElementFactor * pair.tolerances().length;
  // The CF's own element pairs touch throughout: anchored, so that their contact regions do not
  // count as new contacts; every other event stops the motion (the strict range).
  for (const PrincipalContact& pc : cf.pcs()) events.AddAnchor(pc);
  const TranslationIntervals range = FreeTranslationIntervals(events, X_BA, v_B, max_distance);
  const double d = range.strict.hi;
  if (d >= max_distance || d <= pair.tolerances().length) return std::nullopt;
  GuardedStop stop;
  stop.X_BA = X_BA;
  stop.X_BA.translation() += d * v_B;
  stop.distance = d;
  return stop;
}

}  // namespace cfplan
