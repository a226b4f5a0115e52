// The option structs' old names (before they were all `*Options`) stay as deprecated aliases
// until 1.0, and so do the spellings with plain ints of ElementRef's factories, of
// ContactStateGraph's and of CfSequenceSearch's functions (before they took typed indices), so
// that a consumer written against 0.1.0 still compiles (with a warning). Checked at compile time
// (this file does not build if an alias is missing or names another type, or a factory is
// missing or makes another element) and, for the graph and the search, by a test.

#include <type_traits>
#include <vector>

#include <gtest/gtest.h>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_pair.h"
#include "cfplan/core/mesh_import.h"
#include "cfplan/core/scenario.h"
#include "cfplan/graph/contact_state_graph.h"
#include "cfplan/planning/cf_sequence_search.h"
#include "cfplan/sampling/contact_sampler.h"
#include "cfplan/sampling/guarded_motion.h"
#include "cfplan/sampling/seed_search.h"
#include "test_utilities/planning_fixtures.h"

namespace cfplan {
namespace {

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
static_assert(std::is_same_v<ImportParams, ImportOptions>);
static_assert(std::is_same_v<ScenarioLoadParams, ScenarioLoadOptions>);
static_assert(std::is_same_v<ContactPairParams, ContactPairOptions>);
static_assert(std::is_same_v<SampleRequest, SampleOptions>);
static_assert(std::is_same_v<FreeMotionParams, FreeMotionOptions>);
static_assert(std::is_same_v<SeedConstructionParams, SeedConstructionOptions>);
static_assert(std::is_same_v<SeedMarginParams, SeedMarginOptions>);
static_assert(ElementRef::Vertex(3) == ElementRef::Vertex(VertexIndex(3)));
static_assert(ElementRef::Edge(7) == ElementRef::Edge(EdgeIndex(7)));
static_assert(ElementRef::Face(1) == ElementRef::Face(FaceIndex(1)));

TEST(DeprecatedNames, PlainIntNodeIdsGiveWhatCfIdsGive) {
  ContactStateGraph graph;
  CfNode near, far;
  near.cf = ContactFormation::Parse("A.v0-B.f0");
  far.cf = ContactFormation::Parse("A.v1-B.f0");
  far.seed_X_BA.translation().x() = 10.0;
  graph.AddNode(near);
  graph.AddNode(far);
  graph.AddEdge({CfId(0), CfId(1), StepKind::kDrop, {}, {}});
  EXPECT_TRUE(graph.Joined(1, 0));
  EXPECT_EQ(graph.Neighbours(0), std::vector<int>{1});
  graph.AddRoles(1, kStartRoot);
  EXPECT_EQ(graph.nodes()[1].roles, kStartRoot);

  const ContactPair pair = testing::CubeOnLPair();
  CfSequenceSearch search(graph, PoseMetric(pair));
  search.SetConfiguration(1, Eigen::Isometry3d::Identity());
  EXPECT_EQ(search.EdgeCost(0, 1), search.EdgeCost(CfId(0), CfId(1)));
  EXPECT_EQ(search.Find(0, 1), (std::vector<int>{0, 1}));
  search.Penalise(1, 0);
  EXPECT_EQ(search.Failures(0, 1), 1);
  EXPECT_EQ(search.Failures(CfId(1), CfId(0)), 1);
}
#pragma GCC diagnostic pop

}  // namespace
}  // namespace cfplan
