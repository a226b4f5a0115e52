// Issue 10's "What must show": every bundled compliant scenario (the cube from the floor into the
// L's corner, the AGH square peg from the block's top into its hole, the tight Factory 8 mm peg
// from the plate into its blind hole, the blind-hole peg) planned compliant as `cfplan plan
// --compliant` plans it, for seeds 0-49, and each peg also from a start tilted on one bottom edge
// on the plate. Every plan's dense path is re-checked by contact identification
// (PlanIsSound: every pose identified as its claimed CF, no local penetration, no overlap, every
// step within the resolution, no pose without contact outside the named guarded motions), and
// each pose of a compliant segment is also identified as the segment's CF or, at the segment's
// ends, as a CF that contains it (the transition's). Seeds run in parallel (CFPLAN_TEST_THREADS,
// default: every core); each plan runs on one thread and its CPU time is printed (the 10 s
// target is measured by `cfplan bench plan` and scripts/plan_sweep.sh, not asserted here).
// ctest runs all 50 seeds of the cheaper cases and the first few of the costly ones (see
// kCases); CFPLAN_PLAN_SEEDS="first-last" sets the range (scripts/plan_sweep.sh: 0-49 for all).

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <ostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "cfplan/core/identification.h"
#include "cfplan/core/parallel_for.h"
#include "cfplan/core/scenario.h"
#include "cfplan/core/validity.h"
#include "cfplan/planning/contact_planner.h"
#include "test_utilities/planning_fixtures.h"
#include "test_utilities/sanitizer.h"

namespace cfplan {
namespace {

// Seeds of the issue: 0-49.
constexpr int kFirstSeed = 0;
constexpr int kLastSeed = 49;

std::string ScenarioPath(const std::string& name) {
  return std::string(CFPLAN_DATA_DIR) + "/scenarios/" + name + ".yaml";
}

// The standing pose X turned by `angle` [rad] about the line through p_B along y: the peg
// rotates about its bottom edge at p_B (which stays where it is).
Eigen::Isometry3d TiltedAboutEdge(const Eigen::Isometry3d& X, const Eigen::Vector3d& p_B,
                                  double angle) {
  const Eigen::Isometry3d turn = Eigen::Translation3d(p_B) *
                                 Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY()) *
                                 Eigen::Translation3d(-p_B);
  return turn * X;
}

Eigen::Isometry3d Translated(double x, double y, double z) {
  return Eigen::Isometry3d(Eigen::Translation3d(x, y, z));
}

// The tilted starts, from the decimal dimensions in the scenario files' comments.
// AGH peg (half-side 14.1421, length 100, origin at its centre) standing at x = 15.5 on the
// block's top z = 25 (the scenario's 22 would put its +x bottom edge at 36.1421, beyond the
// block's side x = 30): its +x bottom edge x = 29.6421 lies on the top face; the -x side (over
// the hole) is lifted by 0.1 rad.
Eigen::Isometry3d AghTiltedStart() {
  return TiltedAboutEdge(Translated(15.5, 0, 75), Eigen::Vector3d(29.6421, 0, 25), 0.1);
}
// Factory tight peg (8.0 x 7.0 mm, origin at its bottom centre) at the scenario's x = 0.0083 on
// the top z = 0.008992: its +x bottom edge x = 0.0123 lies on the plate (25 mm wide: x <= 0.0125);
// the -x side (towards the hole) is lifted by 0.1 rad.
Eigen::Isometry3d FactoryTiltedStart() {
  return TiltedAboutEdge(Translated(0.0083, 0, 0.008992), Eigen::Vector3d(0.0123, 0, 0.008992),
                         0.1);
}
// Blind-hole peg (side 19.8, origin at its bottom centre) at the scenario's (51, 25.35) on the
// top z = 20.1: its -x bottom edge x = 41.1 lies on the top face (the hole ends at x = 40.6);
// the +x side is lifted by 0.1 rad.
Eigen::Isometry3d BlindTiltedStart() {
  return TiltedAboutEdge(Translated(51, 25.35, 20.1), Eigen::Vector3d(41.1, 25.35, 20.1), -0.1);
}

struct Case {
  const char* name;
  const char* scenario;
  // Replaces the scenario's start; null: the scenario's.
  Eigen::Isometry3d (*start)();
  // Seeds 0..ctest_seeds-1 run by default (ctest): all 50 of the cheapest case, 10 of those
  // that take a second or so per plan, five of the tilted AGH and blind-hole pegs, one or two of
  // the Factory peg; scripts/plan_sweep.sh runs all 50 of every case (CFPLAN_PLAN_SEEDS=0-49).
  // Cases of fewer than 10 seeds are skipped under the sanitizers.
  int ctest_seeds;
};

const Case kCases[] = {
    {"CubeFloorToCorner", "cube_on_l", nullptr, 50},
    {"AghPegOnBlock", "agh_4gon_on_block", nullptr, 10},
    {"AghPegTiltedOnBlock", "agh_4gon_on_block", &AghTiltedStart, 5},
    {"FactoryTightBlind", "factory_8mm_tight_blind", nullptr, 2},
    {"FactoryTightBlindTilted", "factory_8mm_tight_blind", &FactoryTiltedStart, 1},
    {"BlindHolePeg", "blind_hole_peg", nullptr, 10},
    {"BlindHolePegTilted", "blind_hole_peg", &BlindTiltedStart, 5},
};

// Test names and messages show the case's name, not its bytes.
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

// The seed range: CFPLAN_PLAN_SEEDS="first-last" (the issue's: 0-49), else the case's ctest
// seeds (under the sanitizers, which run ~10 times slower, seed 0 of the cheaper cases only).
std::pair<int, int> Seeds(const Case& c) {
  int first = kFirstSeed, last = kLastSeed;
  if (const char* text = std::getenv("CFPLAN_PLAN_SEEDS")) {
    if (std::sscanf(text, "%d-%d", &first, &last) != 2 || first < 0 || last < first) {
      ADD_FAILURE() << "CFPLAN_PLAN_SEEDS='" << text << "' is not first-last";
    }
    return {first, last};
  }
  if (testing::SanitizerBuild()) return {kFirstSeed, kFirstSeed};
  return {kFirstSeed, kFirstSeed + c.ctest_seeds - 1};
}

int Threads() {
  if (const char* text = std::getenv("CFPLAN_TEST_THREADS")) return std::max(1, std::atoi(text));
  return std::max(1u, std::thread::hardware_concurrency());
}

double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Identification of every pose of each compliant segment: the segment's CF inside; at its ends
// (transition configurations, where one CF is left for the next) that CF or another CF of the
// plan's sequence: the neighbouring segment's, or a more constrained CF passed through at that
// one pose (e.g. f-e+f-f between an f-e and an f-f segment). PlanIsSound has also checked that
// every pose of the segment lies on the segment's contact equations.
::testing::AssertionResult SegmentsIdentified(const ContactPair& pair, const PlanResult& plan) {
  for (std::size_t k = 0; k < plan.segments.size(); ++k) {
    const PlanSegment& s = plan.segments[k];
    if (s.kind != SegmentKind::kCompliant) continue;
    for (int i = s.first; i <= s.last; ++i) {
      const ContactFormation cf = Identify(pair, plan.path[i].X_BA).cf;
      const bool end = i == s.first || i == s.last;
      const bool in_sequence =
          std::find(plan.cf_sequence.begin(), plan.cf_sequence.end(), cf) != plan.cf_sequence.end();
      if (cf == s.cf || (end && in_sequence)) continue;
      return ::testing::AssertionFailure()
             << "segment " << k << " (" << s.cf.ToString() << "): pose " << i
             << " is identified as '" << cf.ToString() << "'";
    }
  }
  return ::testing::AssertionSuccess();
}

// One seed's outcome, judged on the worker thread, reported on the main one.
struct SeedOutcome {
  bool ok = false;
  std::string failure;
  double cpu_seconds = 0.0;
  std::size_t poses = 0;
  std::size_t cfs = 0;
};

SeedOutcome PlanAndJudge(const ContactPair& pair, const Scenario& scenario,
                         const Eigen::Isometry3d& X_start, const Eigen::Isometry3d& X_goal,
                         std::uint64_t seed) {
  // As `cfplan plan --compliant --seed S --time-budget 0` (command_plan.cc), on this thread
  // only: no wall-clock budget (the CLI's 120 s), so that the outcome depends on the seed alone,
  // not on the machine's load; the 1000 CF sequences bound the search.
  PlannerOptions options;
  options.compliant = true;
  options.time_budget_seconds = 0.0;
  options.roadmap.path.check_global = true;
  options.roadmap.path.resolution = DefaultPathResolution(pair);
  GrowingGraphOptions graph_options;
  graph_options.graph.threads = 1;
  SeedOutcome outcome;
  const double t0 = ThreadCpuSeconds();
  RandomGenerator rng(seed);
  const GrowingGraphPlan grown =
      PlanWithGrowingGraph(pair, X_start, X_goal, rng, graph_options, options);
  outcome.cpu_seconds = ThreadCpuSeconds() - t0;
  const PlanResult& plan = grown.plan;
  std::ostringstream why;
  why << scenario.name << " seed " << seed << ": ";
  if (!plan.ok()) {
    why << PlanStatusName(plan.status) << ": " << plan.message;
    outcome.failure = why.str();
    return outcome;
  }
  const PathResolution& r = options.roadmap.path.resolution;
  const ::testing::AssertionResult sound =
      testing::PlanIsSound(pair, testing::ClaimsOf(plan), X_start, X_goal, r.max_translation_step,
                           r.max_rotation_step, /*check_global=*/true, /*compliant=*/true);
  const ::testing::AssertionResult identified = SegmentsIdentified(pair, plan);
  if (!sound || !identified) {
    why << (sound ? identified.message() : sound.message());
    outcome.failure = why.str();
    return outcome;
  }
  outcome.ok = true;
  outcome.poses = plan.path.size();
  outcome.cfs = plan.cf_sequence.size();
  return outcome;
}

class CompliantScenario : public ::testing::TestWithParam<Case> {};

TEST_P(CompliantScenario, EverySeedGivesASoundCompliantPlan) {
  const Case& c = GetParam();
  const Scenario scenario = LoadScenario(ScenarioPath(c.scenario));
  ASSERT_TRUE(scenario.compliant || std::string(c.scenario) == "cube_on_l")
      << c.scenario << " is not marked compliant";
  const ContactPair pair = ScenarioContactPair(scenario);
  const Eigen::Isometry3d X_start = c.start ? c.start() : *scenario.start.X_BA;
  const Eigen::Isometry3d X_goal = *scenario.goal.X_BA;
  if (c.start) {
    // Tilted on one bottom edge: exactly one e-f PC, a valid configuration.
    const ContactFormation start_cf = Identify(pair, X_start).cf;
    ASSERT_EQ(start_cf.TypeSummary(), "e-f") << start_cf.ToString();
    ASSERT_TRUE(IsValidConfiguration(pair, start_cf, X_start, true));
  }
  if (testing::SanitizerBuild() && std::getenv("CFPLAN_PLAN_SEEDS") == nullptr &&
      c.ctest_seeds < 10) {
    GTEST_SKIP() << c.name << ": too slow under the sanitizers (scripts/plan_sweep.sh runs it)";
  }
  const std::pair<int, int> seeds = Seeds(c);
  const int first = seeds.first, last = seeds.second;
  std::vector<SeedOutcome> outcomes(last - first + 1);
  ParallelFor(static_cast<int>(outcomes.size()), Threads(), [&](int i, int) {
    outcomes[i] = PlanAndJudge(pair, scenario, X_start, X_goal, first + i);
    std::printf("%s seed %d: %s, %.3f s CPU, %zu poses, %zu CFs\n", c.name, first + i,
                outcomes[i].ok ? "sound" : "FAILED", outcomes[i].cpu_seconds, outcomes[i].poses,
                outcomes[i].cfs);
    std::fflush(stdout);
  });

  int solved = 0;
  std::vector<double> seconds;
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    const SeedOutcome& o = outcomes[i];
    seconds.push_back(o.cpu_seconds);
    EXPECT_TRUE(o.ok) << o.failure;
    solved += o.ok ? 1 : 0;
  }
  std::sort(seconds.begin(), seconds.end());
  std::printf("%s: %d/%zu seeds %d-%d solved and sound; CPU s per plan: median %.3f, max %.3f\n",
              c.name, solved, outcomes.size(), first, last, seconds[seconds.size() / 2],
              seconds.back());
  EXPECT_EQ(solved, static_cast<int>(outcomes.size()));
}

INSTANTIATE_TEST_SUITE_P(Issue10, CompliantScenario, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return std::string(info.param.name);
                         });

}  // namespace
}  // namespace cfplan
