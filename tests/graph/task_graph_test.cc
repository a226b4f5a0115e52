// The contact-state graphs of the bundled scenarios (BuildTaskGraph), judged by contact
// identification and the penetration tests, never by the generator's own bookkeeping: every
// seed is exactly its CF and globally valid, every edge is one relax or tighten step, the graph
// is connected, seeds keep a margin; and completeness against answers known by hand.

#include "cfplan/graph/task_graph.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <queue>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cfplan/core/contact_geometry.h"
#include "cfplan/core/element_topology.h"
#include "cfplan/core/identification.h"
#include "cfplan/core/penetration.h"
#include "cfplan/core/scenario.h"
#include "cfplan/core/validity.h"
#include "cfplan/sampling/guarded_motion.h"
#include "test_utilities/contact_fixtures.h"
#include "test_utilities/sanitizer.h"

namespace cfplan {
namespace {

using V = Eigen::Vector3d;

std::string ScenarioPath(const std::string& name) {
  return std::string(CFPLAN_DATA_DIR) + "/scenarios/" + name + ".yaml";
}

// Bounds that keep each bundled scenario's graph to a few seconds in Release: a region of
// interest around the task and a node budget. Scenarios not listed get the default budget.
GraphOptions BoundsFor(const std::string& name) {
  GraphOptions o;
  o.max_nodes = 150;
  o.threads = 1;
  const std::map<std::string, Eigen::AlignedBox3d> boxes = {
      {"cube_on_slab", {V(50.25, 50.25, 10.25), V(150.25, 150.25, 40)}},
      {"cube_on_l", {V(10, 30, 10), V(60, 50, 60)}},
      {"agh_4gon", {V(-1, -1, -5), V(16, 1, 76)}},
      {"agh_4gon_on_block", {V(-1, -1, -5), V(23, 1, 76)}},
      {"blind_hole_peg", {V(29, 24.5, 7.85), V(52, 26.2, 31)}},
      {"factory_8mm", {V(-0.0005, -0.0005, 0), V(0.005, 0.0005, 0.0095)}},
      {"factory_8mm_tight_blind", {V(-0.0005, -0.0005, 0), V(0.009, 0.0005, 0.0095)}},
  };
  const auto box = boxes.find(name);
  if (box != boxes.end()) o.region.box = box->second;
  return o;
}

int Dimension(ElementKind kind) {
  return kind == ElementKind::kVertex ? 0 : kind == ElementKind::kEdge ? 1 : 2;
}

// x is a boundary element of y one dimension lower (an edge of a face, an end of an edge).
bool OneLower(const Polyhedron& P, ElementRef x, ElementRef y) {
  return Dimension(x.kind) + 1 == Dimension(y.kind) && InClosure(P, x, y);
}

// "" when `e` is one relax or tighten step between its two CFs, recorded with the right kind and
// PCs; else what is wrong. Judged from the two CFs and the parts' element closures.
std::string StepError(const ContactPair& pair, const ContactFormation& more,
                      const ContactFormation& less, const CfEdge& e) {
  std::vector<PrincipalContact> only_more, only_less;
  for (const PrincipalContact& pc : more.pcs())
    if (!less.Contains(pc)) only_more.push_back(pc);
  for (const PrincipalContact& pc : less.pcs())
    if (!more.Contains(pc)) only_less.push_back(pc);
  const bool dropped = only_more.size() == 1 && only_less.empty();
  bool lowered = false;
  if (only_more.size() == 1 && only_less.size() == 1) {
    const PrincipalContact& p = only_more.front();
    const PrincipalContact& c = only_less.front();
    lowered = (p.a == c.a && OneLower(pair.fixed(), c.b, p.b)) ||
              (p.b == c.b && OneLower(pair.moving(), c.a, p.a));
  }
  switch (e.kind) {
    case StepKind::kDrop:
      if (!dropped || e.from != only_more.front()) return "not one PC dropped";
      return "";
    case StepKind::kAdd:
      if (!dropped || e.to != only_more.front()) return "not one PC added";
      return "";
    case StepKind::kReplace:
      if (!lowered || e.from != only_more.front() || e.to != only_less.front())
        return "not one PC lowered";
      return "";
    case StepKind::kRaise:
      if (!lowered || e.from != only_less.front() || e.to != only_more.front())
        return "not one PC raised";
      return "";
  }
  return "unknown kind";
}

// Nodes reachable from node `from` over the edges (1 for each).
std::vector<int> Reachable(const ContactStateGraph& g, CfId from) {
  std::vector<int> seen(g.num_nodes(), 0);
  std::queue<CfId> open;
  open.push(from);
  seen[from] = 1;
  while (!open.empty()) {
    const CfId i = open.front();
    open.pop();
    for (CfId j : g.Neighbours(i)) {
      if (!seen[j]) {
        seen[j] = 1;
        open.push(j);
      }
    }
  }
  return seen;
}

// A shortest path of nodes from `from` to `to`, empty when there is none.
std::vector<CfId> ShortestPath(const ContactStateGraph& g, CfId from, CfId to) {
  const CfId unseen(-2);
  std::vector<CfId> previous(g.num_nodes(), unseen);  // invalid (-1) for `from`
  std::queue<CfId> open;
  open.push(from);
  previous[from] = CfId();
  while (!open.empty()) {
    const CfId i = open.front();
    open.pop();
    for (CfId j : g.Neighbours(i)) {
      if (previous[j] == unseen) {
        previous[j] = i;
        open.push(j);
      }
    }
  }
  std::vector<CfId> path;
  if (previous[to] == unseen) return path;
  for (CfId i = to; i.is_valid(); i = previous[i]) path.push_back(i);
  std::reverse(path.begin(), path.end());
  return path;
}

// True when X is one of the task's given poses (kept as seeds, whatever their margin).
bool GivenPose(const GraphTask& task, const Eigen::Isometry3d& X) {
  auto same = [&](const std::optional<TaskPose>& p) { return p && p->X_BA.matrix() == X.matrix(); };
  bool given = same(task.goal) || same(task.start);
  for (const TaskPose& p : task.roots) given = given || p.X_BA.matrix() == X.matrix();
  return given;
}

// The thinnest region of the CF's line and plane PCs at X (core's TouchingRegion): a segment's
// length; a polygon's width, the least over its edges of its extent across the edge.
double ThinnestRegion(const ContactPair& pair, const ContactFormation& cf,
                      const Eigen::Isometry3d& X) {
  double thinnest = std::numeric_limits<double>::infinity();
  for (const PrincipalContact& pc : cf.pcs()) {
    if (pc.contact_class() == ContactClass::kPoint) continue;
    const std::optional<ContactRegion> region = TouchingRegion(pair, pc, X);
    if (!region) return 0.0;
    const std::vector<V>& p = region->points_B;
    if (pc.contact_class() == ContactClass::kLine) {
      thinnest = std::min(thinnest, (p.back() - p.front()).norm());
      continue;
    }
    for (std::size_t i = 0; i < p.size(); ++i) {
      const V across = region->n_B.cross(p[(i + 1) % p.size()] - p[i]);
      if (across.norm() == 0.0) continue;
      double lo = 0.0, hi = 0.0;
      for (const V& q : p) {
        lo = std::min(lo, across.normalized().dot(q - p[i]));
        hi = std::max(hi, across.normalized().dot(q - p[i]));
      }
      thinnest = std::min(thinnest, hi - lo);
    }
  }
  return thinnest;
}

// Every seed exactly its CF (identification), no overlap anywhere (FindPenetration) and no local
// penetration; every edge one step; connected; every seed not given by the task at least 100
// contact tolerances from any contact not in its CF (the sampler's clearance), as recorded.
void ExpectSoundGraph(const ContactPair& pair, const GraphTask& task, const GraphResult& result) {
  const ContactStateGraph& g = result.graph;
  ASSERT_GE(g.num_nodes(), 1);
  const GuardedMotions motions(pair);
  const double min_margin = 100.0 * pair.tolerances().length;
  for (int i = 0; i < g.num_nodes(); ++i) {
    const CfNode& n = g.nodes()[i];
    SCOPED_TRACE("node " + std::to_string(i) + " " + n.cf.ToString());
    const Identification found = Identify(pair, n.seed_X_BA);
    EXPECT_EQ(found.cf, n.cf) << "identified '" << found.cf.ToString() << "'";
    EXPECT_TRUE(found.degenerate.empty());
    EXPECT_FALSE(FindPenetration(pair, n.seed_X_BA).has_value());
    EXPECT_TRUE(CheckConfiguration(pair, n.cf, n.seed_X_BA, true).locally_valid);
    const double margin = motions.NearestOtherContact(n.cf, n.seed_X_BA).distance;
    EXPECT_NEAR(margin, n.margin, 1e-6 * std::max(1.0, margin));
    if (!GivenPose(task, n.seed_X_BA)) {
      EXPECT_GE(margin, min_margin) << margin / pair.tolerances().length << " tolerances";
      EXPECT_GE(ThinnestRegion(pair, n.cf, n.seed_X_BA), min_margin);
    }
  }
  for (const CfEdge& e : g.edges()) {
    const ContactFormation& more = g.nodes()[e.parent].cf;
    const ContactFormation& less = g.nodes()[e.child].cf;
    EXPECT_EQ(StepError(pair, more, less, e), "")
        << StepKindName(e.kind) << " " << more.ToString() << " -> " << less.ToString();
  }
  // Connected when complete; a graph cut by a bound may still have one component per root.
  std::vector<int> seen(g.num_nodes(), 0);
  int components = 0;
  for (CfId i(0); i < g.num_nodes(); ++i) {
    if (seen[i]) continue;
    ++components;
    EXPECT_NE(g.nodes()[i].roles, kNotARoot) << "node " << i << " is reached from no root";
    const std::vector<int> part = Reachable(g, i);
    for (int j = 0; j < g.num_nodes(); ++j) seen[j] |= part[j];
  }
  if (!result.truncated || result.cut_by != GraphBound::kMaxNodes) {
    EXPECT_EQ(components, 1) << "not connected";
  }
}

struct Built {
  Scenario scenario;
  ContactPair pair;
  GraphTask task;
  TaskGraph graph;
};

Built Build(const std::string& path, const GraphOptions& options, std::uint64_t seed,
            bool goal_only = false) {
  Scenario scenario = LoadScenario(path);
  ContactPair pair = ScenarioContactPair(scenario);
  GraphTask task = ScenarioGraphTask(scenario);
  if (goal_only) {
    task.start.reset();
    task.roots.clear();
  }
  TaskGraphOptions task_options;
  task_options.graph = options;
  RandomGenerator rng(seed);
  TaskGraph graph = BuildTaskGraph(pair, task, rng, task_options);
  return {std::move(scenario), std::move(pair), std::move(task), std::move(graph)};
}

// Every bundled scenario (data/scenarios/*.yaml), bounded.
TEST(TaskGraph, EveryBundledScenarioGivesASoundConnectedGraph) {
  std::vector<std::string> names;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(CFPLAN_DATA_DIR) + "/scenarios")) {
    if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  ASSERT_GE(names.size(), 6u);
  for (const std::string& name : names) {
    SCOPED_TRACE(name);
    const Built b = Build(ScenarioPath(name), BoundsFor(name), 0);
    const GraphResult& r = b.graph.result;
    EXPECT_GE(r.graph.num_nodes(), 10);
    ExpectSoundGraph(b.pair, b.task, r);
    int relax = 0, tighten = 0;
    for (const CfEdge& e : r.graph.edges()) (IsTightening(e.kind) ? tighten : relax) += 1;
    EXPECT_GT(relax, 0);
    EXPECT_GT(tighten, 0);
    for (const UnseededCandidate& u : r.unseeded_candidates) {
      EXPECT_LT(u.parent, r.graph.num_nodes());
      EXPECT_FALSE(r.graph.Find(u.cf).has_value() && r.graph.Joined(u.parent, *r.graph.Find(u.cf)))
          << u.cf.ToString() << " is unseeded but joined";
    }
  }
}

class CubeOnSlab : public ::testing::Test {
 protected:
  CubeOnSlab()
      : scenario_(LoadScenario(ScenarioPath("cube_on_slab"))),
        pair_(ScenarioContactPair(scenario_)),
        top_(testing::FaceAt(pair_.fixed(), V::UnitZ(), V(100, 100, 10.25))) {}
  // The CF of each element of the cube resting on the slab's top face: 6 faces, 12 edges, 8
  // vertices (f-f, e-f, v-f).
  std::set<ContactFormation> Expected() const {
    std::set<ContactFormation> out;
    const Polyhedron& A = pair_.moving();
    for (FaceIndex i(0); i < A.num_faces(); ++i) out.insert(Single(ElementRef::Face(i)));
    for (EdgeIndex i(0); i < A.num_edges(); ++i) out.insert(Single(ElementRef::Edge(i)));
    for (VertexIndex i(0); i < A.num_vertices(); ++i) out.insert(Single(ElementRef::Vertex(i)));
    return out;
  }
  ContactFormation Single(ElementRef a) const { return ContactFormation({{a, top_}}); }
  Scenario scenario_;
  ContactPair pair_;
  ElementRef top_;
};

// From "cube face flat on the slab", far from its rims: every way the cube rests on the top face
// (26 CFs) and every incidence among them (a face and its 4 edges: 24; an edge and its 2
// vertices: 24), for seeds 0-9; every other candidate touches another element of the slab,
// outside the region.
TEST_F(CubeOnSlab, HoldsAllTwentySixCfsAndFortyEightEdgesForSeedsZeroToNine) {
  const std::set<ContactFormation> expected = Expected();
  ASSERT_EQ(expected.size(), 26u);
  const Polyhedron& A = pair_.moving();
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Built b = Build(ScenarioPath("cube_on_slab"), BoundsFor("cube_on_slab"), seed);
    const GraphResult& r = b.graph.result;
    EXPECT_FALSE(r.truncated);
    std::set<ContactFormation> found;
    for (const CfNode& n : r.graph.nodes()) found.insert(n.cf);
    EXPECT_EQ(found, expected);
    ASSERT_EQ(r.graph.num_edges(), 48);
    for (const CfEdge& e : r.graph.edges()) {
      const ElementRef more = r.graph.nodes()[e.parent].cf[0].a;
      const ElementRef less = r.graph.nodes()[e.child].cf[0].a;
      EXPECT_TRUE(OneLower(A, less, more)) << more.ToString() << " -> " << less.ToString();
    }
    ExpectSoundGraph(b.pair, b.task, r);
    for (const UnseededCandidate& u : r.unseeded_candidates) {
      bool elsewhere = false;
      for (const PrincipalContact& pc : u.cf.pcs()) elsewhere = elsewhere || pc.b != top_;
      EXPECT_TRUE(elsewhere) << u.cf.ToString();
      EXPECT_EQ(u.reason, UnseededReason::kOutsideRegion) << u.cf.ToString();
    }
  }
}

// A margin no seed can keep (more than the cube's size): no new CF is kept, and every
// relaxation candidate in the region is reported without a seed for that reason.
TEST_F(CubeOnSlab, UnreachableMarginLeavesCandidatesUnseededForNoMargin) {
  GraphOptions o = BoundsFor("cube_on_slab");
  o.min_margin_tolerances = 1e3 * pair_.moving().diagonal() / pair_.tolerances().length;
  const Built b = Build(ScenarioPath("cube_on_slab"), o, 0);
  const GraphResult& r = b.graph.result;
  EXPECT_EQ(r.graph.num_nodes(), 1);  // the goal (= start) root, kept as given
  int no_margin = 0;
  for (const UnseededCandidate& u : r.unseeded_candidates) {
    bool on_top = true;
    for (const PrincipalContact& pc : u.cf.pcs()) on_top = on_top && pc.b == top_;
    if (on_top) {
      EXPECT_EQ(u.reason, UnseededReason::kNoMargin) << u.cf.ToString();
      ++no_margin;
    }
  }
  EXPECT_EQ(no_margin, 4);  // the bottom face's 4 edges on the top face
  EXPECT_EQ(r.graph.num_edges(), 0);
}

// The cube in the L's corner, in a region that keeps it off the L's outer faces: the same CF set
// for every seed. The count (written here) was measured once and is what every seed must repeat.
TEST(TaskGraph, CubeOnLGivesTheSameCfSetForEverySeed) {
  constexpr int kCubeOnLCfs = 292;
  std::set<ContactFormation> first;
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    GraphOptions o = BoundsFor("cube_on_l");
    o.max_nodes = 1000;
    const Built b = Build(ScenarioPath("cube_on_l"), o, seed);
    EXPECT_FALSE(b.graph.result.truncated);
    std::set<ContactFormation> cfs;
    for (const CfNode& n : b.graph.result.graph.nodes()) cfs.insert(n.cf);
    EXPECT_EQ(static_cast<int>(cfs.size()), kCubeOnLCfs);
    if (seed == 0) {
      first = cfs;
      ExpectSoundGraph(b.pair, b.task, b.graph.result);
    } else {
      EXPECT_TRUE(cfs == first);
    }
  }
}

struct PegCase {
  std::string scenario;
  Eigen::AlignedBox3d box;
  V top_point;         // a point of the hole block's top face, in B
  V peg_bottom_point;  // a point of the peg's bottom face, in A
};

// True when a PC of `cf` is on an edge or a vertex of B's top face (its rims; the region keeps
// the block's outer rims out of reach, so these are the hole's rim).
bool OnTheRim(const ElementClosure& top, const ContactFormation& cf) {
  for (const PrincipalContact& pc : cf.pcs()) {
    if ((pc.b.kind == ElementKind::kEdge && top.HasEdge(pc.b.edge())) ||
        (pc.b.kind == ElementKind::kVertex && top.HasVertex(pc.b.vertex()))) {
      return true;
    }
  }
  return false;
}

// From the seated goal alone (no start, no roots), the graph holds "peg bottom face flat on the
// top face", and a CF path from it to the goal passes the rim (the shortest such path, through
// the CF on the rim that makes it shortest).
void ExpectPegReachesTheTop(const PegCase& c, std::uint64_t seed) {
  GraphOptions o;
  o.max_nodes = 3000;
  o.threads = 1;
  o.region.box = c.box;
  const Built b = Build(ScenarioPath(c.scenario), o, seed, /*goal_only=*/true);
  const GraphResult& r = b.graph.result;
  const ElementRef top = testing::FaceAt(b.pair.fixed(), V::UnitZ(), c.top_point);
  const ElementRef bottom = testing::FaceAt(b.pair.moving(), -V::UnitZ(), c.peg_bottom_point);
  const std::optional<CfId> flat = r.graph.Find(ContactFormation({{bottom, top}}));
  ASSERT_TRUE(flat.has_value()) << r.graph.num_nodes() << " CFs, cut: " << r.truncated;
  EXPECT_FALSE(r.truncated);
  CfId goal;
  for (CfId i(0); i < r.graph.num_nodes(); ++i)
    if (!goal.is_valid() && r.graph.nodes()[i].goal) goal = i;
  ASSERT_TRUE(goal.is_valid());
  const ElementClosure rim = ClosureOf(b.pair.fixed(), top);
  std::vector<CfId> path;
  for (CfId i(0); i < r.graph.num_nodes(); ++i) {
    if (!OnTheRim(rim, r.graph.nodes()[i].cf)) continue;
    std::vector<CfId> to = ShortestPath(r.graph, *flat, i);
    const std::vector<CfId> from = ShortestPath(r.graph, i, goal);
    if (to.empty() || from.empty()) continue;
    to.insert(to.end(), from.begin() + 1, from.end());
    if (path.empty() || to.size() < path.size()) path = to;
  }
  ASSERT_GE(path.size(), 3u) << "no path from the top face to the goal through the rim";
  // The CFs along the path are what identification finds at their seeds, with no overlap.
  for (CfId i : path) {
    const CfNode& n = r.graph.nodes()[i];
    EXPECT_EQ(Identify(b.pair, n.seed_X_BA).cf, n.cf);
    EXPECT_FALSE(FindPenetration(b.pair, n.seed_X_BA).has_value()) << n.cf.ToString();
  }
  if (seed == 0) ExpectSoundGraph(b.pair, b.task, r);
}

const PegCase kAghPeg{"agh_4gon", {V(-1, -1, -5), V(16, 1, 76)}, V(25, 25, 25), V(0, 0, -50)};
const PegCase kFactoryPeg{"factory_8mm_tight_blind",
                          {V(-0.0005, -0.0005, 0), V(0.005, 0.0005, 0.0095)},
                          V(0.01, 0.01, 0.008992),
                          V(0, 0, 0)};
const PegCase kBlindPeg{
    "blind_hole_peg", {V(29, 24.5, 7.85), V(52, 26.2, 31)}, V(50, 45, 20.1), V(0, 0, 0)};

// One test per seed: 0-2 in ctest (each a few seconds; ctest runs them in parallel), seed 0 alone
// in the sanitizer build (the Factory pair takes ~12 s of one core per seed in Release);
// CFPLAN_GRAPH_SEEDS=N runs seeds 0 to N-1 (the sweep: 10).
int GraphSeedCount() {
  if (const char* text = std::getenv("CFPLAN_GRAPH_SEEDS")) return std::max(1, std::atoi(text));
  return testing::SweepCount(3, 1);
}

class PegReachesTheTop : public ::testing::TestWithParam<int> {};

TEST_P(PegReachesTheTop, AghSquarePeg) { ExpectPegReachesTheTop(kAghPeg, GetParam()); }
TEST_P(PegReachesTheTop, FactoryPegWithFloor) { ExpectPegReachesTheTop(kFactoryPeg, GetParam()); }
TEST_P(PegReachesTheTop, BlindHolePeg) { ExpectPegReachesTheTop(kBlindPeg, GetParam()); }
INSTANTIATE_TEST_SUITE_P(Seeds, PegReachesTheTop, ::testing::Range(0, GraphSeedCount()));

// The graph does not depend on the thread count: same CFs in the same order, same seeds and
// edges, same unseeded candidates.
TEST(TaskGraph, OneAndTwoThreadsGiveTheSameGraph) {
  GraphOptions o = BoundsFor("agh_4gon");
  o.max_nodes = 120;
  const Built one = Build(ScenarioPath("agh_4gon"), o, 5);
  o.threads = 2;
  const Built two = Build(ScenarioPath("agh_4gon"), o, 5);
  const ContactStateGraph& g1 = one.graph.result.graph;
  const ContactStateGraph& g2 = two.graph.result.graph;
  ASSERT_EQ(g1.num_nodes(), g2.num_nodes());
  ASSERT_EQ(g1.num_edges(), g2.num_edges());
  for (int i = 0; i < g1.num_nodes(); ++i) {
    EXPECT_EQ(g1.nodes()[i].cf, g2.nodes()[i].cf);
    EXPECT_TRUE(g1.nodes()[i].seed_X_BA.matrix() == g2.nodes()[i].seed_X_BA.matrix()) << i;
  }
  EXPECT_EQ(ContactStateGraphToDot(g1), ContactStateGraphToDot(g2));
  ASSERT_EQ(one.graph.result.unseeded_candidates.size(),
            two.graph.result.unseeded_candidates.size());
  for (std::size_t i = 0; i < one.graph.result.unseeded_candidates.size(); ++i) {
    EXPECT_EQ(one.graph.result.unseeded_candidates[i].cf,
              two.graph.result.unseeded_candidates[i].cf);
  }
}

}  // namespace
}  // namespace cfplan
