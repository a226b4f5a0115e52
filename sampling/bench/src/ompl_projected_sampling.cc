#include "cfplan/bench/ompl_projected_sampling.h"

#include <ctime>
#include <vector>

#include <ompl/base/ConstrainedSpaceInformation.h>
#include <ompl/base/Constraint.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/constraint/ProjectedStateSpace.h>
#include <ompl/util/RandomNumbers.h>
#include <Eigen/SVD>

#include "cfplan/core/contact_constraints.h"
#include "cfplan/core/validity.h"

namespace cfplan {
namespace {

namespace ob = ompl::base;

// Pose from the ambient vector (x, y, z, qw, qx, qy, qz); the quaternion is normalised.
Eigen::Isometry3d PoseOf(const Eigen::Ref<const Eigen::VectorXd>& x) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = x.head<3>();
  Eigen::Quaterniond q(x[3], x[4], x[5], x[6]);
  const double n = q.norm();
  if (n > 0.0) q.coeffs() /= n;
  X.linear() = q.toRotationMatrix();
  return X;
}

// The CF's independent contact equations (the residuals mixed by the fixed matrix P that keeps
// their rank at the seed) and |q|^2 - 1 = 0, over R^7.
class CfConstraint final : public ob::Constraint {
 public:
  CfConstraint(const ContactPair& pair, const ContactFormation& cf, const Eigen::MatrixXd& P)
      : ob::Constraint(7, static_cast<unsigned int>(P.rows()) + 1), pair_(pair), cf_(cf), P_(P) {}
  void function(const Eigen::Ref<const Eigen::VectorXd>& x,
                Eigen::Ref<Eigen::VectorXd> out) const override {
    const Eigen::VectorXd r = ContactConstraintResiduals(pair_, cf_, PoseOf(x));
    out.head(P_.rows()) = P_ * r;
    out[P_.rows()] = x.tail<4>().squaredNorm() - 1.0;
  }
  // OMPL's Newton projection (x -= J^+ f until |f| <= tolerance), with the pseudo-inverse taken
  // through a thin SVD: the packaged OMPL 1.5.2 build asserts inside Eigen's SVD solve here.
  bool project(Eigen::Ref<Eigen::VectorXd> x) const override {
    Eigen::VectorXd f(getCoDimension());
    Eigen::MatrixXd j(getCoDimension(), getAmbientDimension());
    function(x, f);
    for (unsigned int it = 0; f.squaredNorm() > getTolerance() * getTolerance(); ++it) {
      if (it >= getMaxIterations()) return false;
      jacobian(x, j);
      x -= j.jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(f);
      function(x, f);
    }
    return true;
  }

 private:
  const ContactPair& pair_;
  ContactFormation cf_;
  Eigen::MatrixXd P_;
};

}  // namespace

OmplProjectedSampling SampleWithOmplProjectedStateSpace(const ContactPair& pair,
                                                        const ContactFormation& cf,
                                                        const Eigen::Isometry3d& seed_X_BA,
                                                        int count, std::uint64_t seed) {
  static const bool seeded = [seed] {
    ompl::RNG::setSeed(seed == 0 ? 1 : seed);
    return true;
  }();
  (void)seeded;
  // Independent equations at the seed: the left singular vectors of the residual Jacobian.
  const Eigen::Quaterniond q0(seed_X_BA.linear());
  Eigen::VectorXd x0(7);
  x0 << seed_X_BA.translation(), q0.w(), q0.x(), q0.y(), q0.z();
  const Eigen::VectorXd r0 = ContactConstraintResiduals(pair, cf, seed_X_BA);
  Eigen::MatrixXd J(r0.size(), 7);
  const double h = 1e-6;
  for (int j = 0; j < 7; ++j) {
    Eigen::VectorXd xp = x0, xm = x0;
    xp[j] += h;
    xm[j] -= h;
    J.col(j) = (ContactConstraintResiduals(pair, cf, PoseOf(xp)) -
                ContactConstraintResiduals(pair, cf, PoseOf(xm))) /
               (2 * h);
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeFullU);
  const Eigen::VectorXd& sv = svd.singularValues();
  int rank = 0;
  for (int i = 0; i < sv.size(); ++i)
    if (sv[i] > pair.tolerances().rank * sv[0]) ++rank;
  const Eigen::MatrixXd P = svd.matrixU().leftCols(rank).transpose();

  auto ambient = std::make_shared<ob::RealVectorStateSpace>(7);
  ob::RealVectorBounds bounds(7);
  const Eigen::AlignedBox3d box = pair.fixed().bounding_box();
  const double margin = pair.moving().diagonal();
  for (int i = 0; i < 3; ++i) {
    bounds.setLow(i, box.min()[i] - margin);
    bounds.setHigh(i, box.max()[i] + margin);
  }
  for (int i = 3; i < 7; ++i) {
    bounds.setLow(i, -1.0);
    bounds.setHigh(i, 1.0);
  }
  ambient->setBounds(bounds);
  auto constraint = std::make_shared<CfConstraint>(pair, cf, P);
  constraint->setTolerance(pair.tolerances().length);
  auto space = std::make_shared<ob::ProjectedStateSpace>(ambient, constraint);
  auto si = std::make_shared<ob::ConstrainedSpaceInformation>(space);
  // The baseline's samples are judged by contact identification below, not by OMPL; an
  // accept-all checker keeps OMPL from warning that none is set.
  si->setStateValidityChecker([](const ob::State*) { return true; });
  si->setup();
  auto sampler = space->allocDefaultStateSampler();
  ob::State* state = space->allocState();

  OmplProjectedSampling out;
  out.codimension = rank + 1;
  std::vector<Eigen::Isometry3d> projected;
  auto cpu_seconds = [] {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  };
  const double start = cpu_seconds();
  for (int i = 0; i < count; ++i) {
    sampler->sampleUniform(state);
    ++out.samples;
    const auto* v = state->as<ob::ConstrainedStateSpace::StateType>();
    if (constraint->isSatisfied(*v)) projected.push_back(PoseOf(*v));
  }
  out.seconds = cpu_seconds() - start;
  space->freeState(state);
  out.projected = static_cast<std::int64_t>(projected.size());
  for (const Eigen::Isometry3d& X : projected)
    if (CheckConfiguration(pair, cf, X).valid) ++out.valid;
  return out;
}

}  // namespace cfplan
