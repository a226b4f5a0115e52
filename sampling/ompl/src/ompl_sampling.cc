#include "cfplan/sampling/ompl_sampling.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/ValidStateSampler.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include "cfplan/core/error.h"
#include "cfplan/core/validity.h"

namespace cfplan {
namespace {

namespace ob = ompl::base;

Eigen::Isometry3d FromSe3(const ob::State* state) {
  const auto* s = state->as<ob::SE3StateSpace::StateType>();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(s->getX(), s->getY(), s->getZ());
  const auto& r = s->rotation();
  X.linear() = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
  return X;
}

void ToSe3(const Eigen::Isometry3d& X, ob::State* state) {
  auto* s = state->as<ob::SE3StateSpace::StateType>();
  s->setXYZ(X.translation().x(), X.translation().y(), X.translation().z());
  const Eigen::Quaterniond q(X.linear());
  s->rotation().w = q.w();
  s->rotation().x = q.x();
  s->rotation().y = q.y();
  s->rotation().z = q.z();
}

class ContactValidStateSampler final : public ob::ValidStateSampler {
 public:
  ContactValidStateSampler(const ob::SpaceInformation* si, const ContactPair& pair,
                           const SampleOptions& request, std::uint64_t seed)
      : ob::ValidStateSampler(si), pair_(pair), request_(request), rng_(seed),
        last_(request.seed_X_BA) {
    name_ = "cfplan_contact";
    request_.count = 1;
  }

  bool sample(ob::State* state) override { return DrawFrom(last_, state); }

  bool sampleNear(ob::State* state, const ob::State* near, double) override {
    const Eigen::Isometry3d X = FromSe3(near);
    if (CheckConfiguration(pair_, request_.cf, X, request_.globally_valid).valid)
      return DrawFrom(X, state);
    return DrawFrom(last_, state);
  }

 private:
  bool DrawFrom(const Eigen::Isometry3d& from, ob::State* state) {
    request_.seed_X_BA = from;
    const SampleResult result = SampleContacts(pair_, request_, rng_);
    if (result.samples.empty()) return false;
    last_ = result.samples.front();
    ToSe3(last_, state);
    return true;
  }

  const ContactPair& pair_;
  SampleOptions request_;
  RandomGenerator rng_;
  Eigen::Isometry3d last_;
};

}  // namespace

std::shared_ptr<ob::ValidStateSampler> MakeContactValidStateSampler(const ob::SpaceInformation* si,
                                                                    const ContactPair& pair,
                                                                    const SampleOptions& request,
                                                                    std::uint64_t seed) {
  CFPLAN_THROW_UNLESS(
      si != nullptr && dynamic_cast<const ob::SE3StateSpace*>(si->getStateSpace().get()),
      "the contact ValidStateSampler needs an SE3StateSpace");
  CFPLAN_THROW_UNLESS(!request.cf.empty(), "the contact ValidStateSampler needs a non-empty CF");
  return std::make_shared<ContactValidStateSampler>(si, pair, request, seed);
}

}  // namespace cfplan
