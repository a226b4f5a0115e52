// WidenSeedMargin: a seed pushed away from the nearest contact that is not part of its CF.

#include <algorithm>
#include <cmath>

#include "cfplan/core/error.h"
#include "cfplan/core/pose.h"
#include "cfplan/core/projection.h"
#include "cfplan/core/validity.h"
#include "cfplan/sampling/contact_sampler.h"
#include "cfplan/sampling/seed_search.h"

namespace cfplan {
namespace {

// Largest push: a rotation [rad], and a translation relative to A's bounding-box diagonal.
constexpr double kMaxPushRotation = 0.5;
constexpr double kMaxPushTranslation = 0.25;
// Motions tried per push, best first, and shorter steps tried per motion (a quarter each).
constexpr int kMotionsPerPush = 3;
constexpr int kShorterSteps = 2;

// The direction in B that separates the nearest pair: from B's point to A's point, or the
// face's normal when the two points coincide.
std::optional<Eigen::Vector3d> SeparatingDirection(const ContactPair& pair,
                                                   const ContactClearance& c,
                                                   const Eigen::Isometry3d& X_BA) {
  const Eigen::Vector3d u = c.p_A_B - c.p_B;
  if (u.norm() > 0.0) return u.normalized();
  if (c.b.kind == ElementKind::kFace) return pair.fixed().face(c.b.face()).n_P;
  if (c.a.kind == ElementKind::kFace) {
    return Eigen::Vector3d(-(X_BA.linear() * pair.moving().face(c.a.face()).n_P));
  }
  return std::nullopt;
}

// The free motions ordered by how fast they separate the nearest pair (relative to the fastest
// point of A), keeping those that separate it at all.
std::vector<RigidMotion> PushMotions(const GuardedMotions& motions, const ContactFormation& cf,
                                     const Eigen::Isometry3d& X_BA, const ContactClearance& c,
                                     const Eigen::Vector3d& u) {
  const ContactPair& pair = motions.pair();
  const Eigen::Vector3d centre = X_BA * pair.moving().bounding_box().center();
  std::vector<std::pair<double, RigidMotion>> rated;
  for (const RigidMotion& m : motions.FreeMotions(cf, X_BA)) {
    double rate = 0.0, speed = 1.0;
    if (m.kind == RigidMotion::Kind::kTranslation) {
      rate = u.dot(m.direction_B);
    } else {
      rate = u.dot(m.direction_B.cross(c.p_A_B - m.point_B));
      const Eigen::Vector3d x = centre - m.point_B;
      speed = (x - x.dot(m.direction_B) * m.direction_B).norm() + 0.5 * pair.moving().diagonal();
    }
    if (rate > 0.0) rated.emplace_back(rate / speed, m);
  }
  std::stable_sort(rated.begin(), rated.end(),
                   [](const auto& x, const auto& y) { return x.first > y.first; });
  std::vector<RigidMotion> out;
  for (const auto& [quality, m] : rated) out.push_back(m);
  return out;
}

// One push from `seed`; true when it moved the seed to a valid configuration with more margin.
bool Push(const GuardedMotions& motions, const ContactFormation& cf, bool global,
          WidenedSeed* seed) {
  const ContactPair& pair = motions.pair();
  const std::optional<Eigen::Vector3d> u = SeparatingDirection(pair, seed->clearance, seed->X_BA);
  if (!u) return false;
  const std::vector<RigidMotion> order = PushMotions(motions, cf, seed->X_BA, seed->clearance, *u);
  for (std::size_t i = 0; i < order.size() && static_cast<int>(i) < kMotionsPerPush; ++i) {
    const RigidMotion& m = order[i];
    const double limit = m.kind == RigidMotion::Kind::kRotation
                             ? kMaxPushRotation
                             : kMaxPushTranslation * pair.moving().diagonal();
    double amount = 0.5 * motions.FreeRange(cf, seed->X_BA, m, limit).hi;
    for (int k = 0; k <= kShorterSteps; ++k, amount *= 0.25) {
      if (!(amount > 0.0)) break;
      const std::optional<Eigen::Isometry3d> P =
          ProjectOntoContactFormation(pair, cf, m.Apply(seed->X_BA, amount));
      if (!P || !IsValidConfiguration(pair, cf, *P, global)) continue;
      const ContactClearance clearance = motions.NearestOtherContact(cf, *P);
      if (clearance.distance <= seed->clearance.distance) continue;
      seed->X_BA = *P;
      seed->clearance = clearance;
      ++seed->pushes;
      return true;
    }
  }
  return false;
}

}  // namespace

WidenedSeed WidenSeedMargin(const GuardedMotions& motions, const ContactFormation& cf,
                            const Eigen::Isometry3d& X_BA, RandomGenerator& rng,
                            const SeedMarginOptions& options) {
  CFPLAN_THROW_UNLESS(options.wanted_tolerances > 0.0, "seed margin: wanted_tolerances ",
                      options.wanted_tolerances, " must be positive");
  CFPLAN_THROW_UNLESS(options.max_pushes >= 0 && options.samples >= 0 && options.sample_tries >= 1,
                      "seed margin: max_pushes and samples must be >= 0, sample_tries >= 1");
  const ContactPair& pair = motions.pair();
  CFPLAN_THROW_UNLESS(IsValidConfiguration(pair, cf, X_BA, options.globally_valid),
                      "seed margin: the pose ", PoseToText(X_BA),
                      " is not a valid configuration of CF '", cf.ToString(), "'");
  const double wanted = options.wanted_tolerances * pair.tolerances().length;
  WidenedSeed out;
  out.X_BA = X_BA;
  out.clearance = motions.NearestOtherContact(cf, X_BA);
  for (int i = 0; i < options.max_pushes && out.clearance.distance < wanted; ++i) {
    if (!Push(motions, cf, options.globally_valid, &out)) break;
  }
  if (out.clearance.distance >= wanted || options.samples == 0 || cf.empty()) return out;
  SampleOptions request;
  request.cf = cf;
  request.seed_X_BA = out.X_BA;
  request.count = options.samples;
  request.globally_valid = options.globally_valid;
  request.max_tries_per_sample = options.sample_tries;
  request.max_hybrid_iterations = options.sample_tries;
  const SampleResult samples = SampleContacts(pair, request, rng);
  for (const Eigen::Isometry3d& X : samples.samples) {
    const ContactClearance clearance = motions.NearestOtherContact(cf, X);
    if (clearance.distance > out.clearance.distance) {
      out.X_BA = X;
      out.clearance = clearance;
      out.sampled = true;
    }
  }
  return out;
}

}  // namespace cfplan
