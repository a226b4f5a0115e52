// The Y step of the two-PC sampler (sampling/src/guarded_restoration.h, private to
// cfplan_sampling) draws its translation from ValidRestorations, the restorable translations
// narrowed by conditions every valid result meets. Tested white-box on the paper's hybrid
// examples with a Y step ({v-f, e-f} and {v-f, v-f}, the cube in the L's corner), at many
// configurations of the CF: on a fine grid over the restorable translations, every translation
// whose result identification accepts lies in the narrowed set (only invalid ones are removed),
// and most of what is removed was invalid where the grid looked.

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "cfplan/bench/paper_examples.h"
#include "cfplan/core/random.h"
#include "cfplan/core/validity.h"
#include "cfplan/sampling/contact_sampler.h"
#include "guarded_restoration.h"
#include "paper_sampler.h"
#include "test_utilities/sanitizer.h"

namespace cfplan {
namespace {

using sampling_internal::Segment;

bool In(const std::vector<Segment>& parts, double d) {
  for (const Segment& p : parts) {
    if (d >= p.lo && d <= p.hi) return true;
  }
  return false;
}

double Length(const std::vector<Segment>& parts) {
  double total = 0.0;
  for (const Segment& p : parts) total += p.hi - p.lo;
  return total;
}

const PaperExample& Example(const std::vector<PaperExample>& examples, const std::string& name) {
  for (const PaperExample& e : examples) {
    if (e.name == name) return e;
  }
  ADD_FAILURE() << "no example " << name;
  return examples.front();
}

// Counts over the grid points of every configuration.
struct GridCounts {
  int valid = 0;          // results identification accepts
  int valid_dropped = 0;  // of those, outside the narrowed set (must stay 0)
  int kept = 0;           // grid points in the narrowed set
  int kept_valid = 0;     // of those, valid
  int dropped = 0;        // grid points outside it
};

// At `configurations` samples of the example's CF, the Y step prepared as the sampler does and
// `grid` translations spread over its restorable set, each judged by IsValidConfiguration.
GridCounts ScanYSteps(const PaperExample& e, int configurations, int grid) {
  SampleOptions request;
  request.cf = e.cf;
  request.seed_X_BA = e.seed_X_BA;
  request.count = configurations;
  request.strategy = SampleStrategy::kResample;
  RandomGenerator rng(11);
  const SampleResult samples = SampleContacts(*e.pair, request, rng);
  EXPECT_EQ(static_cast<int>(samples.samples.size()), configurations);
  PrincipalContact pc1 = e.cf[0], pc2 = e.cf[1];
  if (pc2.dof() < pc1.dof()) std::swap(pc1, pc2);
  sampling_internal::SamplerState state(*e.pair, request);
  GridCounts n;
  for (const Eigen::Isometry3d& X : samples.samples) {
    const sampling_internal::YStep y = sampling_internal::PrepareYStep(state, X, pc1, pc2);
    const std::vector<Segment> narrowed =
        sampling_internal::ValidRestorations(y.motion, pc1, state.tables_B, y.restorable);
    const double total = Length(y.restorable);
    for (int i = 0; i < grid; ++i) {
      // The i-th of `grid` evenly spread points of the union of the restorable segments.
      double u = (i + 0.5) / grid * total, d = 0.0;
      for (const Segment& p : y.restorable) {
        d = p.lo + u;
        if (u <= p.hi - p.lo) break;
        u -= p.hi - p.lo;
      }
      const std::optional<Eigen::Isometry3d> Y = y.motion.Pose(d);
      const bool valid = Y && IsValidConfiguration(*e.pair, e.cf, *Y);
      const bool kept = In(narrowed, d);
      n.valid += valid;
      n.valid_dropped += valid && !kept;
      n.kept += kept;
      n.kept_valid += kept && valid;
      n.dropped += !kept;
      if (valid && !kept) ADD_FAILURE() << "a valid translation d = " << d << " was dropped";
    }
  }
  return n;
}

void ExpectOnlyInvalidTranslationsDropped(const std::string& name) {
  SCOPED_TRACE(name);
  const std::vector<PaperExample> examples = PaperTable2Examples(CFPLAN_DATA_DIR);
  const GridCounts n = ScanYSteps(Example(examples, name), testing::SweepCount(150, 20), 200);
  EXPECT_EQ(n.valid_dropped, 0);
  EXPECT_GT(n.valid, 0);
  EXPECT_GT(n.dropped, 0) << "the narrowing removes something";
  // The narrowed set is mostly valid: resampling in it rarely needs a second draw.
  EXPECT_GT(static_cast<double>(n.kept_valid), 0.9 * n.kept);
  const int all = n.kept + n.dropped;
  EXPECT_GT(static_cast<double>(n.kept_valid) / n.kept, static_cast<double>(n.valid) / all)
      << "a draw from the narrowed set is valid more often than one from the restorable set";
}

TEST(GuardedRestoration, VertexAndEdgeInTheCornerDropOnlyInvalidTranslations) {
  ExpectOnlyInvalidTranslationsDropped("{v-f, e-f}");
}

TEST(GuardedRestoration, TwoVerticesInTheCornerDropOnlyInvalidTranslations) {
  ExpectOnlyInvalidTranslationsDropped("{v-f, v-f}");
}

}  // namespace
}  // namespace cfplan
