#include "cfplan/graph/contact_state_graph.h"

#include <set>

#include <gtest/gtest.h>

#include "cfplan/core/validity.h"
#include "test_utilities/contact_fixtures.h"
#include "test_utilities/expect.h"

namespace cfplan {
namespace {

using V = Eigen::Vector3d;

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

class ContactStateGraphTest : public ::testing::Test {
 protected:
  ContactStateGraphTest() : pair_(testing::CubeLShapePair()) {}
  const Polyhedron& A() const { return pair_.moving(); }
  const Polyhedron& B() const { return pair_.fixed(); }
  PrincipalContact FloorPc() const {
    return {testing::FaceAt(A(), -V::UnitZ(), V(0, 0, -10)),
            testing::FaceAt(B(), V::UnitZ(), V(50, 40, 20))};
  }
  PrincipalContact WallPc() const {
    return {testing::FaceAt(A(), -V::UnitX(), V(-10, 0, 0)),
            testing::FaceAt(B(), V::UnitX(), V(20, 40, 50))};
  }
  GoalCf Corner() const {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = V(30, 40, 30);
    return {ContactFormation({FloorPc(), WallPc()}), X};
  }
  ContactPair pair_;
};

// The cube in the L's corner: every node's seed satisfies exactly its CF without penetration
// (judged by identification), CFs are unique, every edge joins a CF to one of its
// less-constrained neighbours, and the single-face contacts on floor and wall are reached.
TEST_F(ContactStateGraphTest, CornerGraphIsConsistent) {
  RandomGenerator rng(1);
  GraphOptions options;
  options.max_nodes = 60;  // the whole graph has ~110 CFs (cfplan graph): keep the test short
  const GraphResult result = GenerateContactStateGraph(pair_, {Corner()}, rng, options);
  const ContactStateGraph& g = result.graph;
  ASSERT_GE(g.num_nodes(), 3);
  EXPECT_TRUE(g.nodes()[0].goal);
  std::set<ContactFormation> cfs;
  for (const CfNode& n : g.nodes()) {
    EXPECT_TRUE(cfs.insert(n.cf).second) << "repeated " << n.cf.ToString();
    const ValidityReport v = CheckConfiguration(pair_, n.cf, n.seed_X_BA);
    EXPECT_TRUE(v.valid) << n.cf.ToString() << ": identified '" << v.identified.cf.ToString()
                         << "'";
    EXPECT_EQ(n.dof, ComputeDof(pair_, n.cf, n.seed_X_BA)) << n.cf.ToString();
  }
  for (const CfEdge& e : g.edges()) {
    const CfNode& parent = g.nodes()[e.parent];
    const CfNode& child = g.nodes()[e.child];
    bool listed = false;
    for (const Relaxation& r : LessConstrainedNeighbours(A(), B(), parent.cf))
      listed = listed || r.cf == child.cf;
    EXPECT_TRUE(listed) << parent.cf.ToString() << " -> " << child.cf.ToString();
    EXPECT_GE(child.dof.total, parent.dof.total)
        << parent.cf.ToString() << " -> " << child.cf.ToString();
  }
  EXPECT_TRUE(g.Find(ContactFormation({FloorPc()})).has_value());
  EXPECT_TRUE(g.Find(ContactFormation({WallPc()})).has_value());
  EXPECT_GE(result.candidates, g.num_nodes() - 1);
}

TEST_F(ContactStateGraphTest, SameSeedSameGraphAndExportsListEveryNodeAndEdge) {
  RandomGenerator rng1(7), rng2(7);
  GraphOptions options;
  options.max_nodes = 25;
  const GraphResult a = GenerateContactStateGraph(pair_, {Corner()}, rng1, options);
  const GraphResult b = GenerateContactStateGraph(pair_, {Corner()}, rng2, options);
  const std::string dot = ContactStateGraphToDot(a.graph);
  EXPECT_EQ(dot, ContactStateGraphToDot(b.graph));
  EXPECT_EQ(Count(dot, "--"), a.graph.num_edges());
  const std::string graphml = ContactStateGraphToGraphMl(a.graph);
  EXPECT_EQ(Count(graphml, "<node "), a.graph.num_nodes());
  EXPECT_EQ(Count(graphml, "<edge "), a.graph.num_edges());
  for (const CfNode& n : a.graph.nodes()) {
    EXPECT_NE(dot.find(n.cf.ToString()), std::string::npos) << n.cf.ToString();
    EXPECT_NE(graphml.find(n.cf.ToString()), std::string::npos) << n.cf.ToString();
  }
}

TEST_F(ContactStateGraphTest, MaxNodesCutsTheGrowth) {
  RandomGenerator rng(2);
  GraphOptions options;
  options.max_nodes = 3;
  const GraphResult result = GenerateContactStateGraph(pair_, {Corner()}, rng, options);
  EXPECT_EQ(result.graph.num_nodes(), 3);
  EXPECT_TRUE(result.truncated);
}

// Two goals with a shared neighbour merge into one graph: the floor-only CF is one node.
TEST_F(ContactStateGraphTest, GoalsMerge) {
  Eigen::Isometry3d on_floor = Eigen::Isometry3d::Identity();
  on_floor.translation() = V(50, 40, 30);
  RandomGenerator rng(4);
  GraphOptions options;
  options.max_nodes = 40;
  const GraphResult result = GenerateContactStateGraph(
      pair_, {Corner(), {ContactFormation({FloorPc()}), on_floor}, Corner()}, rng, options);
  int goals = 0, floors = 0;
  for (const CfNode& n : result.graph.nodes()) {
    goals += n.goal;
    floors += n.cf == ContactFormation({FloorPc()});
  }
  EXPECT_EQ(goals, 2);
  EXPECT_EQ(floors, 1);
}

TEST_F(ContactStateGraphTest, InvalidGoalSeedIsAnInputError) {
  GoalCf bad = Corner();
  bad.seed_X_BA.translation() = V(50, 40, 30);  // on the floor only
  RandomGenerator rng(1);
  CFPLAN_EXPECT_THROWS_MESSAGE(GenerateContactStateGraph(pair_, {bad}, rng), "goal seed");
}

}  // namespace
}  // namespace cfplan

namespace cfplan {
namespace {

// The progress callback sees every CF examined once, in order, never more than are known, and
// ends with all of them examined.
TEST_F(ContactStateGraphTest, ReportsProgressPerCfExamined) {
  RandomGenerator rng(1);
  GraphOptions options;
  options.max_nodes = 12;
  std::vector<std::pair<int, int>> calls;
  options.on_progress = [&](int examined, int known) { calls.emplace_back(examined, known); };
  const GraphResult result = GenerateContactStateGraph(pair_, {Corner()}, rng, options);
  ASSERT_EQ(static_cast<int>(calls.size()), result.graph.num_nodes());
  for (size_t i = 0; i < calls.size(); ++i) {
    EXPECT_EQ(calls[i].first, static_cast<int>(i) + 1);
    EXPECT_GE(calls[i].second, calls[i].first);
    if (i > 0) {
      EXPECT_GE(calls[i].second, calls[i - 1].second);
    }
  }
  EXPECT_EQ(calls.back().second, result.graph.num_nodes());
}

}  // namespace
}  // namespace cfplan
