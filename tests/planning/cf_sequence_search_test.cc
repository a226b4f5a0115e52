// A* over a hand-made contact-state graph: the sequence found is the cheapest over every simple
// path (enumerated here), a cost per PC change prefers fewer edges, a failure penalty steers the
// search away from an edge without deleting it, and bad costs are errors.

#include "cfplan/planning/cf_sequence_search.h"

#include <functional>
#include <limits>

#include <gtest/gtest.h>

#include "test_utilities/expect.h"
#include "test_utilities/planning_fixtures.h"

namespace cfplan {
namespace {

using testing::CubeOnLPair;
using testing::PoseAt;

// A node whose CF is only a distinct key (the search reads CFs nowhere).
CfNode Node(int id, const Eigen::Isometry3d& X) {
  CfNode node;
  node.cf = ContactFormation::Parse("A.v" + std::to_string(id) + "-B.f0");
  node.seed_X_BA = X;
  return node;
}

void Join(ContactStateGraph* graph, int a, int b) {
  CfEdge edge;
  edge.parent = a;
  edge.child = b;
  graph->AddEdge(edge);
}

// 0 -- 1 -- 3 straight along x (20 + 20), 0 -- 2 -- 3 around (a detour), 0 -- 4 -- 5 -- 3 along
// x in three short steps (3 edges, 40 in total, straight).
ContactStateGraph Diamond() {
  ContactStateGraph graph;
  graph.AddNode(Node(0, PoseAt(0, 0, 0)));
  graph.AddNode(Node(1, PoseAt(20, 1, 0)));
  graph.AddNode(Node(2, PoseAt(20, 30, 0)));
  graph.AddNode(Node(3, PoseAt(40, 0, 0)));
  graph.AddNode(Node(4, PoseAt(13, 0, 0)));
  graph.AddNode(Node(5, PoseAt(27, 0, 0)));
  Join(&graph, 0, 1);
  Join(&graph, 1, 3);
  Join(&graph, 0, 2);
  Join(&graph, 2, 3);
  Join(&graph, 0, 4);
  Join(&graph, 4, 5);
  Join(&graph, 5, 3);
  return graph;
}

// The least SequenceCost over every simple path from `from` to `to`, by depth-first enumeration.
double CheapestByEnumeration(const ContactStateGraph& graph, const CfSequenceSearch& search,
                             int from, int to) {
  double best = std::numeric_limits<double>::infinity();
  std::vector<int> path{from};
  std::function<void()> walk = [&] {
    if (path.back() == to) {
      best = std::min(best, search.SequenceCost(path));
      return;
    }
    for (int next : graph.Neighbours(path.back())) {
      if (std::find(path.begin(), path.end(), next) != path.end()) continue;
      path.push_back(next);
      walk();
      path.pop_back();
    }
  };
  walk();
  return best;
}

TEST(CfSequenceSearch, FindsTheCheapestSequence) {
  const ContactPair pair = CubeOnLPair();
  const ContactStateGraph graph = Diamond();
  for (const double pc_change : {0.0, 0.5, 3.0}) {
    CfSequenceCost cost;
    cost.pc_change_cost = pc_change;
    const CfSequenceSearch search(graph, PoseMetric(pair), cost);
    for (int from = 0; from < graph.num_nodes(); ++from) {
      for (int to = 0; to < graph.num_nodes(); ++to) {
        const std::optional<std::vector<int>> found = search.Find(from, to);
        ASSERT_TRUE(found.has_value());
        EXPECT_EQ(found->front(), from);
        EXPECT_EQ(found->back(), to);
        for (std::size_t i = 1; i < found->size(); ++i) {
          EXPECT_TRUE(graph.Joined((*found)[i - 1], (*found)[i]));
        }
        EXPECT_NEAR(search.SequenceCost(*found), CheapestByEnumeration(graph, search, from, to),
                    1e-9)
            << from << " -> " << to << ", pc change cost " << pc_change;
      }
    }
  }
}

TEST(CfSequenceSearch, ACostPerPcChangePrefersFewerChanges) {
  const ContactPair pair = CubeOnLPair();
  const ContactStateGraph graph = Diamond();
  CfSequenceCost free_changes;
  free_changes.pc_change_cost = 0.0;
  // Without a cost per change the straight three-step path (40) beats 0-1-3 (40.05).
  EXPECT_EQ(*CfSequenceSearch(graph, PoseMetric(pair), free_changes).Find(0, 3),
            (std::vector<int>{0, 4, 5, 3}));
  CfSequenceCost costly = free_changes;
  costly.pc_change_cost = 1.0;
  EXPECT_EQ(*CfSequenceSearch(graph, PoseMetric(pair), costly).Find(0, 3),
            (std::vector<int>{0, 1, 3}));
}

TEST(CfSequenceSearch, AFailurePenaltySteersAwayWithoutDeletingTheEdge) {
  const ContactPair pair = CubeOnLPair();
  const ContactStateGraph graph = Diamond();
  CfSequenceSearch search(graph, PoseMetric(pair));
  EXPECT_EQ(*search.Find(0, 3), (std::vector<int>{0, 1, 3}));
  const double before = search.EdgeCost(1, 3);
  search.Penalise(3, 1);  // either order
  EXPECT_EQ(search.Failures(1, 3), 1);
  EXPECT_NEAR(search.EdgeCost(1, 3) - before,
              CfSequenceCost{}.failure_penalty * PoseMetric(pair).bounding_radius(), 1e-9);
  const std::vector<int> detour = *search.Find(0, 3);
  EXPECT_NE(detour, (std::vector<int>{0, 1, 3}));
  // Every other way penalised more: the penalised edge is taken again (it was not deleted).
  for (int i = 0; i < 3; ++i) {
    search.Penalise(0, 2);
    search.Penalise(0, 4);
  }
  EXPECT_EQ(*search.Find(0, 3), (std::vector<int>{0, 1, 3}));
}

TEST(CfSequenceSearch, ConfigurationsReplaceSeedsAndUnjoinedNodesHaveNoSequence) {
  const ContactPair pair = CubeOnLPair();
  ContactStateGraph graph = Diamond();
  graph.AddNode(Node(6, PoseAt(100, 0, 0)));  // joined to nothing
  CfSequenceSearch search(graph, PoseMetric(pair));
  EXPECT_FALSE(search.Find(0, 6).has_value());
  EXPECT_EQ(*search.Find(2, 2), std::vector<int>{2});
  // Node 1 moved far away: the sequence avoids it.
  search.SetConfiguration(1, PoseAt(20, 200, 0));
  EXPECT_EQ(*search.Find(0, 3), (std::vector<int>{0, 4, 5, 3}));
  CFPLAN_EXPECT_THROWS_MESSAGE(search.SetConfiguration(9, PoseAt(0, 0, 0)), "node 9");
  CFPLAN_EXPECT_THROWS_MESSAGE(search.Find(0, 7), "nodes 0 and 7");
}

TEST(CfSequenceSearch, NegativeOrInfiniteCostsAreErrors) {
  const ContactPair pair = CubeOnLPair();
  const ContactStateGraph graph = Diamond();
  CfSequenceCost cost;
  cost.pc_change_cost = -1.0;
  CFPLAN_EXPECT_THROWS_MESSAGE(CfSequenceSearch(graph, PoseMetric(pair), cost),
                               "pc_change_cost -1");
  cost.pc_change_cost = 0.5;
  cost.failure_penalty = std::numeric_limits<double>::infinity();
  CFPLAN_EXPECT_THROWS_MESSAGE(CfSequenceSearch(graph, PoseMetric(pair), cost),
                               "must be finite and >= 0");
}

}  // namespace
}  // namespace cfplan
