// The Y step of the two-PC sampler (sampling/src/guarded_restoration.h, private to
// cfplan_sampling) draws its translation from ValidRestorations, the restorable translations
// narrowed by conditions every valid result meets. Tested white-box on the paper's hybrid
// examples with a Y step ({v-f, e-f} and {v-f, v-f}, the cube in the L's corner), at many
// configurations of the CF: on a fine grid over the restorable translations, every translation
// whose result identification accepts lies in the narrowed set (only invalid ones are removed),
// and most of what is removed was invalid where the grid looked; and the same on the CFs with a Y
// step in the contact-state graphs of two bundled assembly scenarios.

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "cfplan/bench/paper_examples.h"
#include "cfplan/core/identification.h"
#include "cfplan/core/penetration.h"
#include "cfplan/core/random.h"
#include "cfplan/core/scenario.h"
#include "cfplan/core/validity.h"
#include "cfplan/graph/contact_state_graph.h"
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

// The restorable translations' union, sampled at `grid` evenly spread points.
std::vector<double> Grid(const std::vector<Segment>& parts, int grid) {
  const double total = Length(parts);
  std::vector<double> out;
  for (int i = 0; i < grid; ++i) {
    double u = (i + 0.5) / grid * total, d = 0.0;
    for (const Segment& p : parts) {
      d = p.lo + u;
      if (u <= p.hi - p.lo) break;
      u -= p.hi - p.lo;
    }
    out.push_back(d);
  }
  return out;
}

// Counts over the grid points of every configuration.
struct GridCounts {
  int valid = 0;                      // results identification accepts
  int valid_dropped = 0;              // of those, outside the narrowed set
  int valid_dropped_overlapping = 0;  // of those, where the parts overlap (FindPenetration)
  int kept = 0;                       // grid points in the narrowed set
  int kept_valid = 0;                 // of those, valid
  int dropped = 0;                    // grid points outside it
};

// At `configurations` samples of the CF from its seed, the Y step prepared as the sampler does
// and `grid` translations spread over its restorable set, each judged by IsValidConfiguration.
GridCounts ScanYSteps(const ContactPair& pair, const ContactFormation& cf,
                      const Eigen::Isometry3d& seed, int configurations, int grid) {
  SampleOptions request;
  request.cf = cf;
  request.seed_X_BA = seed;
  request.count = configurations;
  request.strategy = SampleStrategy::kResample;
  // The samples are only where the Y step is looked at: a small hybrid budget, as the planner's
  // roadmaps use, keeps the narrow CFs of the tight peg cheap to sample.
  request.max_hybrid_iterations = 8;
  RandomGenerator rng(11);
  const SampleResult samples = SampleContacts(pair, request, rng);
  EXPECT_EQ(static_cast<int>(samples.samples.size()), configurations) << cf.ToString();
  PrincipalContact pc1 = cf[0], pc2 = cf[1];
  if (pc2.dof() < pc1.dof()) std::swap(pc1, pc2);
  sampling_internal::SamplerState state(pair, request);
  GridCounts n;
  for (const Eigen::Isometry3d& X : samples.samples) {
    const sampling_internal::YStep y = sampling_internal::PrepareYStep(state, X, pc1, pc2);
    const std::vector<Segment> narrowed =
        sampling_internal::ValidRestorations(y.motion, pc1, state.tables_B, y.restorable);
    for (const double d : Grid(y.restorable, grid)) {
      const std::optional<Eigen::Isometry3d> Y = y.motion.Pose(d);
      const bool valid = Y && IsValidConfiguration(pair, cf, *Y);
      const bool kept = In(narrowed, d);
      n.valid += valid;
      n.valid_dropped += valid && !kept;
      n.kept += kept;
      n.kept_valid += kept && valid;
      n.dropped += !kept;
      // A dropped translation that the local check accepts must give a configuration where the
      // parts overlap after all (the keep-out conditions are the paper's local penetration; this
      // test found an edge piercing the Factory blind hole's thin floor that penetration.cc then
      // missed).
      if (valid && !kept) {
        if (HasGlobalOverlap(pair, *Y)) {
          ++n.valid_dropped_overlapping;
        } else {
          ADD_FAILURE() << cf.ToString() << ": a valid translation d = " << d << " was dropped";
        }
      }
    }
  }
  return n;
}

void ExpectOnlyInvalidTranslationsDropped(const std::string& name) {
  SCOPED_TRACE(name);
  const std::vector<PaperExample> examples = PaperTable2Examples(CFPLAN_DATA_DIR);
  const PaperExample& e = Example(examples, name);
  const GridCounts n = ScanYSteps(*e.pair, e.cf, e.seed_X_BA, testing::SweepCount(150, 20), 200);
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

// The two-PC CFs with a Y step (a point PC with a point or line PC, or two parallel line PCs)
// in the contact-state graph of a bundled assembly scenario, grown from its goal: on a grid at
// samples of each, no valid translation is dropped (but where the local check misses an overlap).
void ExpectNoValidTranslationDroppedInGraph(const std::string& scenario_file, int max_nodes) {
  // Fewer under the sanitizers, where each check of a Factory part costs some 50 times more.
  const int max_scanned_cfs = testing::SweepCount(16, 2);
  SCOPED_TRACE(scenario_file);
  const Scenario scenario =
      LoadScenario(std::string(CFPLAN_DATA_DIR) + "/scenarios/" + scenario_file);
  const ContactPair pair = ScenarioContactPair(scenario);
  const Eigen::Isometry3d goal = *scenario.goal.X_BA;
  RandomGenerator rng(3);
  GraphOptions options;
  options.max_nodes = max_nodes;
  const GraphResult result =
      GenerateContactStateGraph(pair, {GoalCf{Identify(pair, goal).cf, goal}}, rng, options);
  SampleOptions request;
  sampling_internal::SamplerState state(pair, request);
  int scanned = 0, valid = 0;
  for (const CfNode& node : result.graph.nodes()) {
    if (node.cf.size() != 2 || scanned == max_scanned_cfs) continue;
    PrincipalContact pc1 = node.cf[0], pc2 = node.cf[1];
    if (pc2.dof() < pc1.dof()) std::swap(pc1, pc2);
    const sampling_internal::TwoPcKind kind =
        sampling_internal::ClassifyTwoPc(state, node.seed_X_BA, pc1, pc2);
    if (kind != sampling_internal::TwoPcKind::kPointLine &&
        kind != sampling_internal::TwoPcKind::kTwoPoints &&
        kind != sampling_internal::TwoPcKind::kTwoParallelLines) {
      continue;
    }
    SCOPED_TRACE(node.cf.ToString());
    const GridCounts n = ScanYSteps(pair, node.cf, node.seed_X_BA, testing::SweepCount(6, 2),
                                    testing::SweepCount(40, 10));
    EXPECT_EQ(n.valid_dropped, n.valid_dropped_overlapping);
    ++scanned;
    valid += n.valid;
  }
  EXPECT_EQ(scanned, max_scanned_cfs) << "CFs with a Y step";
  EXPECT_GT(valid, 0);
}

TEST(GuardedRestoration, BlindHolePegGraphDropsOnlyInvalidTranslations) {
  ExpectNoValidTranslationDroppedInGraph("blind_hole_peg.yaml", testing::SweepCount(120, 30));
}

TEST(GuardedRestoration, FactoryTightPegGraphDropsOnlyInvalidTranslations) {
  ExpectNoValidTranslationDroppedInGraph("factory_8mm_tight_blind.yaml",
                                         testing::SweepCount(120, 30));
}

}  // namespace
}  // namespace cfplan
