#include "cfplan/sampling/seed_search.h"

#include <gtest/gtest.h>

#include "cfplan/core/validity.h"
#include "cfplan/graph/relaxation.h"
#include "test_utilities/contact_fixtures.h"
#include "test_utilities/expect.h"

namespace cfplan {
namespace {

using V = Eigen::Vector3d;

Eigen::Isometry3d At(const V& p) { return testing::PoseAt(p); }

class SeedSearchTest : public ::testing::Test {
 protected:
  SeedSearchTest() : pair_(testing::CubeLShapePair()) {}
  const Polyhedron& A() const { return pair_.moving(); }
  const Polyhedron& B() const { return pair_.fixed(); }
  ContactFormation FloorCf() const {
    return ContactFormation({{testing::FaceAt(A(), -V::UnitZ(), V(0, 0, -10)),
                              testing::FaceAt(B(), V::UnitZ(), V(50, 40, 20))}});
  }
  ContactFormation CornerCf() const {
    return FloorCf().With({testing::FaceAt(A(), -V::UnitX(), V(-10, 0, 0)),
                           testing::FaceAt(B(), V::UnitX(), V(20, 40, 50))});
  }
  // Finds a seed of every neighbour of `cf`; returns how many were found, and checks each seed
  // independently (exactly the neighbour CF, no penetration, no overlap anywhere).
  int SeedAll(const ContactFormation& cf, const Eigen::Isometry3d& seed, int* total) {
    RandomGenerator rng(5);
    SeedSearchOptions options;
    options.globally_valid = true;
    int found = 0;
    *total = 0;
    for (const Relaxation& r : LessConstrainedNeighbours(A(), B(), cf)) {
      ++*total;
      const SeedSearchResult s = FindNeighbourSeed(pair_, cf, seed, r.cf, rng, options);
      if (!s.seed) continue;
      ++found;
      const ValidityReport v = CheckConfiguration(pair_, r.cf, *s.seed, true);
      EXPECT_TRUE(v.valid) << r.cf.ToString() << ": identified '" << v.identified.cf.ToString()
                           << "'";
    }
    return found;
  }
  ContactPair pair_;
};

// The cube in the L's corner: each f-f dropped (the cube slides off the wall or lifts off the
// floor) has a seed near the corner; every seed found for any neighbour is valid.
TEST_F(SeedSearchTest, CornerDropsAreSeededAndEverySeedIsValid) {
  const ContactFormation corner = CornerCf();
  const Eigen::Isometry3d seed = At(V(30, 40, 30));
  ASSERT_TRUE(CheckConfiguration(pair_, corner, seed).valid);
  RandomGenerator rng(3);
  int drops = 0, found = 0;
  for (const Relaxation& r : LessConstrainedNeighbours(A(), B(), corner)) {
    const SeedSearchResult s = FindNeighbourSeed(pair_, corner, seed, r.cf, rng);
    if (r.kind == RelaxationKind::kDropPc) {
      ++drops;
      EXPECT_TRUE(s.seed.has_value()) << r.cf.ToString() << " after " << s.tries << " tries";
    }
    if (!s.seed) continue;
    ++found;
    EXPECT_TRUE(CheckConfiguration(pair_, r.cf, *s.seed).valid) << r.cf.ToString();
  }
  EXPECT_EQ(drops, 2);
  EXPECT_GT(found, drops);  // some replacements too (e.g. tilted onto the shared edge)
}

// The cube on the floor: every e-f neighbour (tilted onto one of its bottom edges) is seeded;
// the f-e neighbours (the bottom face on a rim edge of the floor) need starts near that rim,
// drawn from samples of the floor CF: the convex rims are reached. Every seed is valid.
TEST_F(SeedSearchTest, FloorNeighboursAreSeededAndValid) {
  const ContactFormation floor = FloorCf();
  const Eigen::Isometry3d seed = At(V(50, 40, 30));
  int total = 0;
  const int found = SeedAll(floor, seed, &total);
  int convex_rims = 0;
  for (EdgeIndex e : B().face(floor[0].b.face()).edges) convex_rims += B().edge(e).convex;
  // 4 e-f (the cube's bottom edges) + the floor's convex rim edges; the concave edge at the
  // wall cannot carry the cube's face alone.
  EXPECT_EQ(convex_rims, 3);  // x = 80, y = 0, y = 80; the edge at x = 20 is concave
  EXPECT_EQ(found, 4 + convex_rims) << "of " << total;
}

TEST_F(SeedSearchTest, ParentSeedMustSatisfyTheParent) {
  RandomGenerator rng(1);
  CFPLAN_EXPECT_THROWS_MESSAGE(
      FindNeighbourSeed(pair_, CornerCf(), At(V(50, 40, 30)), FloorCf(), rng), "parent seed");
}

}  // namespace
}  // namespace cfplan
