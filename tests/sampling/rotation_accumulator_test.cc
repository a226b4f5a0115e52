// The rotation search's accumulator (sampling/src/event_motions.h, private to cfplan_sampling):
// the event-free interval it collects from a · cos t + b · sin t + c = 0 equations is the one
// bounded by the nearest root on each side of 0, whatever the order the equations come in; in
// particular the equations it drops before solving them (BeyondNearest: no root nearer than the
// nearest events found on both sides) never hold a nearer root.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "cfplan/core/constants.h"
#include "cfplan/core/contact_constraints.h"
#include "cfplan/core/random.h"
#include "event_motions.h"

namespace cfplan::sampling_internal {
namespace {

// The nearest root above and below 0 of each equation, solved by angles (atan2 and acos), not by
// the accumulator's algebra; the interval (-pi, pi) bounded by them.
Interval ReferenceInterval(const std::vector<TrigTerms>& equations) {
  double hi = 2.0 * kPi, lo = -2.0 * kPi;
  for (const TrigTerms& f : equations) {
    const double R = std::hypot(f.a, f.b);
    if (R == 0.0 || std::abs(f.c) > R) continue;
    const double phi = std::atan2(f.b, f.a), delta = std::acos(-f.c / R);
    for (double t : {phi + delta, phi - delta}) {
      t = std::remainder(t, 2.0 * kPi);  // in [-pi, pi]
      if (t > 0.0) hi = std::min(hi, t);
      if (t < 0.0) lo = std::max(lo, t);
      if (t > 0.0) lo = std::max(lo, t - 2.0 * kPi);  // the same event, a turn below
      if (t < 0.0) hi = std::min(hi, t + 2.0 * kPi);
    }
  }
  if (hi >= 2.0 * kPi && lo <= -2.0 * kPi) return {-kPi, kPi};
  return {lo, hi};
}

// Equations of vertices on faces, as the search writes them: many never vanish (a vertex circling
// far from a plane), some vanish near 0, some far.
std::vector<TrigTerms> RandomEquations(RandomGenerator& rng, int n) {
  std::vector<TrigTerms> out;
  for (int i = 0; i < n; ++i) {
    TrigTerms f;
    const double R = rng.Uniform(0.5, 40.0), phi = rng.Uniform(-kPi, kPi);
    f.a = R * std::cos(phi);
    f.b = R * std::sin(phi);
    // c beyond R (no root) a third of the time; else roots anywhere on the circle.
    f.c = rng.Uniform01() < 1.0 / 3.0
              ? (R + rng.Uniform(0.01, 20.0)) * (rng.Uniform01() < 0.5 ? -1 : 1)
              : rng.Uniform(-0.999, 0.999) * R;
    // Not touching at t = 0 (the search's existing contacts are not events).
    if (std::abs(f.a + f.c) < 1e-3) continue;
    out.push_back(f);
  }
  return out;
}

TEST(RotationAccumulator, GivesTheNearestRootOnEachSideInAnyOrder) {
  RandomGenerator rng(20261225);
  int bounded = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::vector<TrigTerms> equations = RandomEquations(rng, 60);
    const Interval expected = ReferenceInterval(equations);
    for (int order = 0; order < 3; ++order) {
      if (order > 0) std::shuffle(equations.begin(), equations.end(), rng);
      RotationAccumulator acc(1e-9);
      for (const TrigTerms& f : equations)
        acc.AddRoots(f, [](const RootDirection&) { return true; });
      const Interval found = acc.Result();
      EXPECT_NEAR(found.hi, expected.hi, 1e-9) << "trial " << trial << " order " << order;
      EXPECT_NEAR(found.lo, expected.lo, 1e-9) << "trial " << trial << " order " << order;
      if (found.hi < 0.5 && found.lo > -0.5) ++bounded;
    }
  }
  // Most intervals end near 0 on both sides, where the pruning drops the later equations.
  EXPECT_GT(bounded, 600);
}

}  // namespace
}  // namespace cfplan::sampling_internal
