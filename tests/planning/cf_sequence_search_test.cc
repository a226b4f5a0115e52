// A* over a hand-made contact-state graph: the sequence found is the cheapest over every simple
// path (enumerated here), a cost per PC change prefers fewer edges, a failure penalty steers the
// search away from an edge without deleting it, and bad costs are errors.

#include "cfplan/planning/cf_sequence_search.h"

#include <functional>
#include <initializer_list>
#include <limits>

#include <gtest/gtest.h>

#include "test_utilities/expect.h"
#include "test_utilities/planning_fixtures.h"

namespace cfplan {
namespace {

using testing::CubeOnLPair;
using testing::PoseAt;

// A sequence of nodes numbered as in the graphs drawn below.
std::vector<CfId> Ids(std::initializer_list<int> ids) {
  return std::vector<CfId>(ids.begin(), ids.end());
}

// A node whose CF is only a distinct key (the search reads CFs nowhere).
CfNode Node(int id, const Eigen::Isometry3d& X) {
  CfNode node;
  node.cf = ContactFormation::Parse("A.v" + std::to_string(id) + "-B.f0");
  node.seed_X_BA = X;
  return node;
}

void Join(ContactStateGraph* graph, CfId a, CfId b) {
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
  Join(&graph, CfId(0), CfId(1));
  Join(&graph, CfId(1), CfId(3));
  Join(&graph, CfId(0), CfId(2));
  Join(&graph, CfId(2), CfId(3));
  Join(&graph, CfId(0), CfId(4));
  Join(&graph, CfId(4), CfId(5));
  Join(&graph, CfId(5), CfId(3));
  return graph;
}

// The least SequenceCost over every simple path from `from` to `to`, by depth-first enumeration.
double CheapestByEnumeration(const ContactStateGraph& graph, const CfSequenceSearch& search,
                             CfId from, CfId to) {
  double best = std::numeric_limits<double>::infinity();
  std::vector<CfId> path{from};
  std::function<void()> walk = [&] {
    if (path.back() == to) {
      best = std::min(best, search.SequenceCost(path));
      return;
    }
    for (CfId next : graph.Neighbours(path.back())) {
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
    for (CfId from(0); from < graph.num_nodes(); ++from) {
      for (CfId to(0); to < graph.num_nodes(); ++to) {
        const std::optional<std::vector<CfId>> found = search.Find(from, to);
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
  EXPECT_EQ(*CfSequenceSearch(graph, PoseMetric(pair), free_changes).Find(CfId(0), CfId(3)),
            Ids({0, 4, 5, 3}));
  CfSequenceCost costly = free_changes;
  costly.pc_change_cost = 1.0;
  EXPECT_EQ(*CfSequenceSearch(graph, PoseMetric(pair), costly).Find(CfId(0), CfId(3)),
            Ids({0, 1, 3}));
}

TEST(CfSequenceSearch, AFailurePenaltySteersAwayWithoutDeletingTheEdge) {
  const ContactPair pair = CubeOnLPair();
  const ContactStateGraph graph = Diamond();
  CfSequenceSearch search(graph, PoseMetric(pair));
  EXPECT_EQ(*search.Find(CfId(0), CfId(3)), Ids({0, 1, 3}));
  const double before = search.EdgeCost(CfId(1), CfId(3));
  search.Penalise(CfId(3), CfId(1));  // either order
  EXPECT_EQ(search.Failures(CfId(1), CfId(3)), 1);
  EXPECT_NEAR(search.EdgeCost(CfId(1), CfId(3)) - before,
              CfSequenceCost{}.failure_penalty * PoseMetric(pair).bounding_radius(), 1e-9);
  const std::vector<CfId> detour = *search.Find(CfId(0), CfId(3));
  EXPECT_NE(detour, Ids({0, 1, 3}));
  // Every other way penalised more: the penalised edge is taken again (it was not deleted).
  for (int i = 0; i < 3; ++i) {
    search.Penalise(CfId(0), CfId(2));
    search.Penalise(CfId(0), CfId(4));
  }
  EXPECT_EQ(*search.Find(CfId(0), CfId(3)), Ids({0, 1, 3}));
}

TEST(CfSequenceSearch, ConfigurationsReplaceSeedsAndUnjoinedNodesHaveNoSequence) {
  const ContactPair pair = CubeOnLPair();
  ContactStateGraph graph = Diamond();
  graph.AddNode(Node(6, PoseAt(100, 0, 0)));  // joined to nothing
  CfSequenceSearch search(graph, PoseMetric(pair));
  EXPECT_FALSE(search.Find(CfId(0), CfId(6)).has_value());
  EXPECT_EQ(*search.Find(CfId(2), CfId(2)), Ids({2}));
  // Node 1 moved far away: the sequence avoids it.
  search.SetConfiguration(CfId(1), PoseAt(20, 200, 0));
  EXPECT_EQ(*search.Find(CfId(0), CfId(3)), Ids({0, 4, 5, 3}));
  CFPLAN_EXPECT_THROWS_MESSAGE(search.SetConfiguration(CfId(9), PoseAt(0, 0, 0)), "node 9");
  CFPLAN_EXPECT_THROWS_MESSAGE(search.Find(CfId(0), CfId(7)), "nodes 0 and 7");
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
