// The two-level planner on the cube-on-L scenario: the scenario's slide into the corner, a plan
// that starts tilted on an edge (e-f -> f-f -> f-f + f-f), and the failure values and errors.
// Every plan is judged independently (planning_fixtures.h); graphs are capped at 60 CFs.

#include "cfplan/planning/contact_planner.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <gtest/gtest.h>

#include "cfplan/core/constants.h"
#include "cfplan/core/identification.h"
#include "cfplan/core/scenario.h"
#include "test_utilities/expect.h"
#include "test_utilities/planning_fixtures.h"

namespace cfplan {
namespace {

using testing::ClaimedWaypoint;
using testing::CubeOnLPair;
using testing::PathIsCompliant;
using testing::PoseAt;

// Small graphs keep the tests fast (the growth still joins the CFs it has).
constexpr int kMaxGraphNodes = 16;

PlannerOptions SmallPlanner() {
  PlannerOptions options;
  options.roadmap.initial_samples = 16;
  options.roadmap.growth_samples = 8;
  options.roadmap.max_samples = 48;
  options.time_budget_seconds = 0.0;  // deterministic: attempts only
  return options;
}

// Judges `plan` independently and checks that its CF sequence is a path in `graph` and that its
// waypoints follow that sequence.
// The AGH square peg and its hole (data/scenarios/agh_4gon.yaml).
Scenario AghScenario() {
  return LoadScenario(std::string(CFPLAN_DATA_DIR) + "/scenarios/agh_4gon.yaml");
}

// A plan over a small planning graph (kMaxGraphNodes CFs from the start and goal CFs).
struct SmallGraphPlan {
  GraphResult graph;
  PlanResult plan;
};
SmallGraphPlan PlanOverSmallGraph(const ContactPair& pair, const Eigen::Isometry3d& X_start,
                                  const Eigen::Isometry3d& X_goal, std::uint64_t seed) {
  RandomGenerator rng(seed);
  GraphOptions graph_options;
  graph_options.max_nodes = kMaxGraphNodes;
  SmallGraphPlan result;
  result.graph = GeneratePlanningGraph(pair, X_start, X_goal, rng, graph_options);
  result.plan = PlanContactMotion(pair, result.graph.graph, X_start, X_goal, rng, SmallPlanner());
  return result;
}

// Any plan, also with free motions (start or goal without contact): ends at the poses, every
// waypoint and step judged independently (global overlap included).
void ExpectCompliantPlanWithFreeMotion(const ContactPair& pair, const PlanResult& plan,
                                       const Eigen::Isometry3d& X_start,
                                       const Eigen::Isometry3d& X_goal, const PathResolution& r,
                                       bool compliant = false) {
  ASSERT_TRUE(plan.ok()) << PlanStatusName(plan.status) << ": " << plan.message;
  ASSERT_FALSE(plan.path.empty());
  EXPECT_TRUE(testing::PlanIsSound(pair, testing::ClaimsOf(plan), X_start, X_goal,
                                   r.max_translation_step, r.max_rotation_step, true, compliant));
}

void ExpectSoundPlan(const ContactPair& pair, const ContactStateGraph& graph,
                     const PlanResult& plan, const Eigen::Isometry3d& X_start,
                     const Eigen::Isometry3d& X_goal, const PathResolution& resolution) {
  ExpectCompliantPlanWithFreeMotion(pair, plan, X_start, X_goal, resolution);
  if (!plan.ok()) return;
  // The CF sequence is a path in the graph.
  ASSERT_EQ(plan.cf_sequence.size(), plan.node_sequence.size());
  for (std::size_t i = 0; i < plan.node_sequence.size(); ++i) {
    EXPECT_EQ(graph.nodes()[plan.node_sequence[i]].cf, plan.cf_sequence[i]);
    if (i > 0) {
      EXPECT_TRUE(graph.Joined(plan.node_sequence[i - 1], plan.node_sequence[i]));
    }
  }
  // Each waypoint's CF is one of the sequence's, visited in order.
  std::size_t at = 0;
  for (const PlanWaypoint& w : plan.path) {
    while (at < plan.cf_sequence.size() && plan.cf_sequence[at] != w.cf) ++at;
    ASSERT_LT(at, plan.cf_sequence.size())
        << "waypoint CF " << w.cf.ToString() << " out of the sequence's order";
  }
}

TEST(PlanContactMotion, CubeOnLSlidesIntoTheCorner) {
  const Scenario scenario = LoadScenario(testing::CubeOnLScenarioPath());
  const ContactPair pair = ScenarioContactPair(scenario);
  const Eigen::Isometry3d X_start = *scenario.start.X_BA;
  const Eigen::Isometry3d X_goal = *scenario.goal.X_BA;
  const auto [graph, plan] = PlanOverSmallGraph(pair, X_start, X_goal, 0);
  ExpectSoundPlan(pair, graph.graph, plan, X_start, X_goal, DefaultPathResolution(pair));
  EXPECT_EQ(plan.cf_sequence.size(), 2u);  // f-f on the floor, then f-f + f-f in the corner
  EXPECT_EQ(plan.cf_sequence.back().size(), 2);
}

TEST(PlanContactMotion, TurnedStartNextToTheWallGoesThroughTheRoadmap) {
  // Turned by 45 degrees, 1.9 from the wall: turning back while sliding straight into the
  // corner sweeps the cube into the wall, so the floor CF's roadmap must find the way.
  const ContactPair pair = CubeOnLPair();
  const Eigen::Isometry3d X_start = PoseAt(36, 10, 30, kPi / 4);
  const Eigen::Isometry3d X_goal = PoseAt(30, 40, 30);
  const ContactFormation floor = Identify(pair, X_start).cf;
  const CompliantPathRequest direct{floor, X_start, std::nullopt, X_goal,
                                    Identify(pair, X_goal).cf};
  ASSERT_FALSE(PlanCompliantPath(pair, direct).ok());
  const auto [graph, plan] = PlanOverSmallGraph(pair, X_start, X_goal, 3);
  ExpectSoundPlan(pair, graph.graph, plan, X_start, X_goal, DefaultPathResolution(pair));
  EXPECT_GT(plan.stats.roadmap_nodes, 0);
  EXPECT_GT(plan.stats.local_paths_checked, 0);
}

// The cube tilted by `angle` about y, resting on its bottom edge on the floor at (x, 40).
Eigen::Isometry3d TiltedOnEdge(const ContactPair& pair, double x, double angle) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY()).toRotationMatrix();
  double lowest = std::numeric_limits<double>::infinity();
  for (const Vertex& v : pair.moving().vertices())
    lowest = std::min(lowest, (X.linear() * v.p_P).z());
  X.translation() = Eigen::Vector3d(x, 40, 20 - lowest);
  return X;
}

TEST(PlanContactMotion, FromAnEdgeThroughTheFloorIntoTheCorner) {
  const ContactPair pair = CubeOnLPair();
  const Eigen::Isometry3d X_start = TiltedOnEdge(pair, 50, 0.3);
  const Eigen::Isometry3d X_goal = PoseAt(30, 40, 30);
  ASSERT_EQ(Identify(pair, X_start).cf.TypeSummary(), "e-f");
  const auto [graph, plan] = PlanOverSmallGraph(pair, X_start, X_goal, 2);
  ExpectSoundPlan(pair, graph.graph, plan, X_start, X_goal, DefaultPathResolution(pair));
  EXPECT_GE(plan.cf_sequence.size(), 3u);
}

TEST(PlanContactMotion, PegLeavesTheHoleWallForTheAssembledPoseWithClearance) {
  // The AGH square peg resting on the hole's +x wall; the goal (coaxial, clearance 0.35 per
  // side) has no contact: the plan ends with a free straight path.
  const Scenario scenario = AghScenario();
  const ContactPair pair = ScenarioContactPair(scenario);
  const Eigen::Isometry3d X_start = *scenario.start.X_BA;
  const Eigen::Isometry3d X_goal = *scenario.goal.X_BA;
  ASSERT_TRUE(Identify(pair, X_goal).cf.empty());
  const auto [graph, plan] = PlanOverSmallGraph(pair, X_start, X_goal, 0);
  ExpectCompliantPlanWithFreeMotion(pair, plan, X_start, X_goal, DefaultPathResolution(pair));
  ASSERT_EQ(plan.cf_sequence.size(), plan.node_sequence.size() + 1);
  EXPECT_TRUE(plan.cf_sequence.back().empty());
}

TEST(PlanContactMotion, PegOnThePlateBesideTheHoleIsInserted) {
  // The AGH square peg standing on the plate's top face, half over the hole and turned 30 deg
  // about its axis: no straight free path reaches the seated goal (it would cut the hole's rim),
  // so the free motion goes through an escape point of the goal (above the hole, on its axis).
  const Scenario scenario = AghScenario();
  const ContactPair pair = ScenarioContactPair(scenario);
  const Eigen::Isometry3d X_goal = *scenario.goal.X_BA;
  Eigen::Isometry3d X_start = Eigen::Isometry3d::Identity();
  X_start.linear() =
      Eigen::AngleAxisd(0.5235987755982988, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X_start.translation() = Eigen::Vector3d(-15, 5, 75);  // peg bottom (z = -50 in A) on z = 25
  const ContactFormation start_cf = Identify(pair, X_start).cf;
  ASSERT_EQ(start_cf.size(), 1);
  ASSERT_EQ(start_cf[0].type(), ContactType::kFaceFace);
  ASSERT_FALSE(PlanFreePath(pair, X_start, X_goal).ok());
  const auto [graph, plan] = PlanOverSmallGraph(pair, X_start, X_goal, 0);
  ExpectCompliantPlanWithFreeMotion(pair, plan, X_start, X_goal, DefaultPathResolution(pair));
  EXPECT_TRUE(plan.cf_sequence.back().empty());
  // The motion rises above the plate before it enters the hole.
  double highest = -1e9;
  for (const PlanWaypoint& w : plan.path) highest = std::max(highest, w.X_BA.translation().z());
  EXPECT_GT(highest, 75.0);
}

TEST(PlanWithGrowingGraph, GrowsTheGraphUntilACfSequenceExists) {
  // From tilted on an edge: a graph of the goal and start CFs only has no edge between them
  // (the e-f is no neighbour of the corner), so the graph must grow.
  const ContactPair pair = CubeOnLPair();
  const Eigen::Isometry3d X_start = TiltedOnEdge(pair, 50, 0.3);
  const Eigen::Isometry3d X_goal = PoseAt(30, 40, 30);
  GrowingGraphOptions graph_options;
  graph_options.first_nodes = 2;
  graph_options.growth_factor = 3;
  graph_options.graph.max_nodes = 18;
  RandomGenerator rng(6);
  const GrowingGraphPlan grown =
      PlanWithGrowingGraph(pair, X_start, X_goal, rng, graph_options, SmallPlanner());
  EXPECT_GE(grown.graphs, 2);
  EXPECT_LE(grown.graph.graph.num_nodes(), 18);
  ExpectSoundPlan(pair, grown.graph.graph, grown.plan, X_start, X_goal,
                  DefaultPathResolution(pair));
}

TEST(PlanContactMotion, SameSeedSamePlan) {
  const ContactPair pair = CubeOnLPair();
  const Eigen::Isometry3d X_start = TiltedOnEdge(pair, 50, 0.3);
  const Eigen::Isometry3d X_goal = PoseAt(30, 40, 30);
  std::vector<PlanResult> plans;
  for (int run = 0; run < 2; ++run) {
    RandomGenerator rng(5);
    GraphOptions graph_options;
    graph_options.max_nodes = kMaxGraphNodes;
    const GraphResult graph = GeneratePlanningGraph(pair, X_start, X_goal, rng, graph_options);
    plans.push_back(PlanContactMotion(pair, graph.graph, X_start, X_goal, rng, SmallPlanner()));
  }
  ASSERT_TRUE(plans[0].ok()) << plans[0].message;
  ASSERT_EQ(plans[0].path.size(), plans[1].path.size());
  EXPECT_EQ(plans[0].node_sequence, plans[1].node_sequence);
  for (std::size_t i = 0; i < plans[0].path.size(); ++i) {
    EXPECT_EQ(plans[0].path[i].X_BA.matrix(), plans[1].path[i].X_BA.matrix());
    EXPECT_EQ(plans[0].path[i].cf, plans[1].path[i].cf);
  }
}

TEST(PlanContactMotion, AFailedSegmentPenalisesItsEdgeAndTheSearchGoesOn) {
  // A hand-made graph: the floor f-f (start), the floor f-f + a vertical edge on the wall, and the
  // corner (goal). A wrong edge claims the floor CF is the more constrained end of a direct
  // floor-corner edge: no floor configuration leaves into the corner CF, so that segment fails,
  // the edge is penalised (not removed), and the longer sequence through the edge-on-wall CF,
  // now cheaper, is planned.
  const ContactPair pair = CubeOnLPair();
  const Eigen::Isometry3d X_start = PoseAt(50, 40, 30);
  const Eigen::Isometry3d X_goal = PoseAt(30, 40, 30);
  const double turn = 0.3;
  const Eigen::Isometry3d X_edge =
      PoseAt(20 + 10 * (std::cos(turn) + std::sin(turn)), 40, 30, turn);
  const ContactFormation floor = Identify(pair, X_start).cf;
  const ContactFormation edge_on_wall = Identify(pair, X_edge).cf;
  const ContactFormation corner = Identify(pair, X_goal).cf;
  ASSERT_EQ(edge_on_wall.TypeSummary(), "e-f+f-f");
  ContactStateGraph graph;
  const CfId g = graph.AddNode({corner, {}, X_goal, true});
  const CfId s = graph.AddNode({floor, {}, X_start, false});
  const CfId m = graph.AddNode({edge_on_wall, {}, X_edge, false});
  graph.AddEdge({s, g, StepKind::kDrop, {}, {}});  // wrong: s is not more constrained
  graph.AddEdge({g, m, StepKind::kReplace, {}, {}});
  graph.AddEdge({m, s, StepKind::kDrop, {}, {}});
  RandomGenerator rng(4);
  const PlanResult plan = PlanContactMotion(pair, graph, X_start, X_goal, rng, SmallPlanner());
  ExpectSoundPlan(pair, graph, plan, X_start, X_goal, DefaultPathResolution(pair));
  EXPECT_EQ(plan.stats.edges_penalised, 1);
  EXPECT_EQ(plan.stats.attempts, 2);
  EXPECT_EQ(plan.node_sequence, (std::vector<CfId>{s, m, g}));
  // Allowed one CF sequence, the same query stops after the failed one.
  ContactPlanner planner(pair, SmallPlanner());
  RandomGenerator one_rng(4);
  const PlanResult one = planner.Plan(graph, X_start, X_goal, one_rng, 1);
  EXPECT_EQ(one.status, PlanStatus::kBudgetExhausted) << one.message;
  EXPECT_EQ(one.stats.attempts, 1);
  CFPLAN_EXPECT_THROWS_MESSAGE(planner.Plan(graph, X_start, X_goal, one_rng, 0), "max_attempts 0");
}

TEST(PlanContactMotion, StartCfMissingFromTheGraphIsAStatus) {
  const ContactPair pair = CubeOnLPair();
  const Eigen::Isometry3d X_start = PoseAt(50, 40, 30);
  const Eigen::Isometry3d X_goal = PoseAt(30, 40, 30);
  RandomGenerator rng(0);
  GraphOptions graph_options;
  graph_options.max_nodes = 1;  // the goal CF only
  const GraphResult graph = GenerateContactStateGraph(
      pair, std::vector<GoalCf>{{Identify(pair, X_goal).cf, X_goal}}, rng, graph_options);
  ASSERT_EQ(graph.graph.num_nodes(), 1);
  const PlanResult plan =
      PlanContactMotion(pair, graph.graph, X_start, X_goal, rng, SmallPlanner());
  EXPECT_EQ(plan.status, PlanStatus::kStartNotInGraph);
  EXPECT_NE(plan.message.find(Identify(pair, X_start).cf.ToString()), std::string::npos)
      << plan.message;
  EXPECT_TRUE(plan.path.empty());
  // Start and goal both in the graph but not joined: no CF sequence.
  ContactStateGraph two;
  two.AddNode({Identify(pair, X_goal).cf, {}, X_goal, true});
  two.AddNode({Identify(pair, X_start).cf, {}, X_start, false});
  const PlanResult none = PlanContactMotion(pair, two, X_start, X_goal, rng, SmallPlanner());
  EXPECT_EQ(none.status, PlanStatus::kNoCfSequence);
  EXPECT_NE(none.message.find("no CF sequence"), std::string::npos) << none.message;
}

TEST(PlanContactMotion, StartOverlappingWithoutContactOrInvalidIsAnInputError) {
  const ContactPair pair = CubeOnLPair();
  RandomGenerator rng(0);
  const ContactStateGraph graph;
  CFPLAN_EXPECT_THROWS_MESSAGE(
      PlanContactMotion(pair, graph, PoseAt(50, 40, 25), PoseAt(30, 40, 30), rng),
      "has no contact but A overlaps B");  // sunk 5 into the floor: crossing, not touching
  CFPLAN_EXPECT_THROWS_MESSAGE(
      PlanContactMotion(pair, graph, PoseAt(25, 40, 30), PoseAt(30, 40, 30), rng),
      "not a valid configuration");  // on the floor, 5 deep in the wall
}

TEST(PlanContactMotion, FreeStartAboveTheFloorReachesTheCorner) {
  // The cube held 15 above the floor: a free motion to the corner (or to a seed of the graph),
  // then the contact plan.
  const ContactPair pair = CubeOnLPair();
  const Eigen::Isometry3d X_start = PoseAt(50, 40, 45);
  const Eigen::Isometry3d X_goal = PoseAt(30, 40, 30);
  ASSERT_TRUE(Identify(pair, X_start).cf.empty());
  const auto [graph, plan] = PlanOverSmallGraph(pair, X_start, X_goal, 2);
  ExpectCompliantPlanWithFreeMotion(pair, plan, X_start, X_goal, DefaultPathResolution(pair));
  EXPECT_TRUE(plan.cf_sequence.front().empty());
}

TEST(PlanContactMotion, PegHeldAboveThePlateIsInsertedByAFreeMotion) {
  // Start and goal both free: the AGH peg 80 above its seated pose and 10 to the side; the
  // straight line cuts the hole's rim, the escape point above the hole does not.
  const Scenario scenario = AghScenario();
  const ContactPair pair = ScenarioContactPair(scenario);
  const Eigen::Isometry3d X_goal = *scenario.goal.X_BA;
  Eigen::Isometry3d X_start = X_goal;
  X_start.translation() += Eigen::Vector3d(10, 0, 80);
  ASSERT_TRUE(Identify(pair, X_start).cf.empty());
  ASSERT_FALSE(PlanFreePath(pair, X_start, X_goal).ok());
  RandomGenerator rng(0);
  const GraphResult graph = GeneratePlanningGraph(pair, X_start, X_goal, rng);
  const PlanResult plan =
      PlanContactMotion(pair, graph.graph, X_start, X_goal, rng, SmallPlanner());
  ExpectCompliantPlanWithFreeMotion(pair, plan, X_start, X_goal, DefaultPathResolution(pair));
  ASSERT_EQ(plan.cf_sequence.size(), 1u);
}

PlannerOptions Compliant() {
  PlannerOptions options = SmallPlanner();
  options.compliant = true;
  return options;
}

TEST(PlanContactMotion, CompliantCubeSlidesIntoTheCornerForEverySeed) {
  const Scenario scenario = LoadScenario(testing::CubeOnLScenarioPath());
  const ContactPair pair = ScenarioContactPair(scenario);
  const Eigen::Isometry3d X_start = *scenario.start.X_BA;
  const Eigen::Isometry3d X_goal = *scenario.goal.X_BA;
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    RandomGenerator rng(seed);
    GraphOptions graph_options;
    graph_options.max_nodes = kMaxGraphNodes;
    const GraphResult graph =
        GeneratePlanningGraph(pair, X_start, X_goal, rng, graph_options, /*compliant=*/true);
    const PlanResult plan = PlanContactMotion(pair, graph.graph, X_start, X_goal, rng, Compliant());
    ExpectCompliantPlanWithFreeMotion(pair, plan, X_start, X_goal, DefaultPathResolution(pair),
                                      true);
    EXPECT_EQ(plan.cf_sequence.front(), Identify(pair, X_start).cf);
    EXPECT_EQ(plan.cf_sequence.back(), Identify(pair, X_goal).cf);
  }
}

TEST(PlanContactMotion, CompliantPlanFromAboveAndToAboveUsesOneGuardedApproachAndOneGuardedMove) {
  // The cube held 15 above the floor, and a goal 10 above the floor clear of the wall: a
  // compliant plan comes down by one guarded translation, slides in contact, and leaves by one
  // guarded translation to the goal; nothing else leaves contact.
  const ContactPair pair = CubeOnLPair();
  const Eigen::Isometry3d X_start = PoseAt(50, 40, 45);
  const Eigen::Isometry3d X_goal = PoseAt(35, 30, 40);
  ASSERT_TRUE(Identify(pair, X_start).cf.empty());
  ASSERT_TRUE(Identify(pair, X_goal).cf.empty());
  RandomGenerator rng(1);
  GraphOptions graph_options;
  graph_options.max_nodes = kMaxGraphNodes;
  const GraphResult graph =
      GeneratePlanningGraph(pair, X_start, X_goal, rng, graph_options, /*compliant=*/true);
  const PlanResult plan = PlanContactMotion(pair, graph.graph, X_start, X_goal, rng, Compliant());
  ExpectCompliantPlanWithFreeMotion(pair, plan, X_start, X_goal, DefaultPathResolution(pair), true);
  ASSERT_GE(plan.segments.size(), 3u);
  EXPECT_EQ(plan.segments.front().kind, SegmentKind::kGuardedApproach);
  EXPECT_EQ(plan.segments.back().kind, SegmentKind::kGuardedMove);
  for (std::size_t i = 1; i + 1 < plan.segments.size(); ++i) {
    EXPECT_EQ(plan.segments[i].kind, SegmentKind::kCompliant);
  }
  // The same query without --compliant flies: its free motion is one straight segment, no contact.
  RandomGenerator rng2(1);
  const PlanResult free =
      PlanContactMotion(pair, graph.graph, X_start, X_goal, rng2, SmallPlanner());
  ExpectCompliantPlanWithFreeMotion(pair, free, X_start, X_goal, DefaultPathResolution(pair));
  EXPECT_EQ(free.segments.size(), 1u);
  EXPECT_EQ(free.segments.front().kind, SegmentKind::kFree);
}

TEST(ContactPlanner, KeepsItsRoadmapsAcrossQueries) {
  // Two queries that need the floor CF's roadmap (turned next to the wall): the second one reuses
  // the roadmap the first one built, and both plans are sound.
  const ContactPair pair = CubeOnLPair();
  const Eigen::Isometry3d X_goal = PoseAt(30, 40, 30);
  const Eigen::Isometry3d X_first = PoseAt(36, 10, 30, kPi / 4);
  const Eigen::Isometry3d X_second = PoseAt(37, 12, 30, kPi / 4 + 0.05);
  RandomGenerator rng(3);
  GraphOptions graph_options;
  graph_options.max_nodes = kMaxGraphNodes;
  const GraphResult graph = GeneratePlanningGraph(pair, X_first, X_goal, rng, graph_options);
  ContactPlanner planner(pair, SmallPlanner());
  const PlanResult first = planner.Plan(graph.graph, X_first, X_goal, rng);
  ExpectCompliantPlanWithFreeMotion(pair, first, X_first, X_goal, DefaultPathResolution(pair));
  EXPECT_EQ(first.stats.roadmaps_reused, 0);
  const int roadmaps = planner.num_roadmaps();
  const int nodes = planner.num_roadmap_nodes();
  ASSERT_GE(roadmaps, 1);
  const PlanResult second = planner.Plan(graph.graph, X_second, X_goal, rng);
  ExpectCompliantPlanWithFreeMotion(pair, second, X_second, X_goal, DefaultPathResolution(pair));
  EXPECT_GE(second.stats.roadmaps_reused, 1);
  EXPECT_GE(planner.num_roadmap_nodes(), nodes);
  EXPECT_EQ(planner.num_roadmaps(), roadmaps);  // no new roadmap for the floor CF
}

TEST(ContactPlanner, BadOptionsAreInputErrors) {
  const ContactPair pair = CubeOnLPair();
  PlannerOptions options;
  options.max_attempts = 0;
  CFPLAN_EXPECT_THROWS_MESSAGE(ContactPlanner(pair, options), "max_attempts 0");
  options = PlannerOptions{};
  options.cost.failure_penalty = -2.0;
  CFPLAN_EXPECT_THROWS_MESSAGE(ContactPlanner(pair, options), "failure_penalty -2");
  GrowingGraphOptions growing;
  growing.attempts_per_cf = -1.0;
  RandomGenerator rng(0);
  CFPLAN_EXPECT_THROWS_MESSAGE(PlanWithGrowingGraph(pair, PoseAt(50, 40, 30), PoseAt(30, 40, 30),
                                                    rng, growing, PlannerOptions{}),
                               "attempts_per_cf -1");
}

}  // namespace
}  // namespace cfplan
