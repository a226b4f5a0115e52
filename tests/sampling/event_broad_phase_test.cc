// The contact-event search (sampling/src/contact_events.h, private to cfplan_sampling) gives the
// same free intervals whether it tries every element pair or only those the broad phase lists
// in growing windows of the motion (FindSweptCandidates): tested white-box on large curved
// parts, at poses where the parts touch and where they cross, for rotations about axes through
// the contact and translations along random directions, with and without exclusions.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "cfplan/core/element_topology.h"
#include "cfplan/core/mesh_generators.h"
#include "cfplan/core/mesh_import.h"
#include "cfplan/core/primitives.h"
#include "cfplan/core/random.h"
#include "cfplan/core/swept_candidates.h"
#include "cfplan/sampling/sampling_tolerances.h"
#include "contact_events.h"
#include "test_utilities/model_fixtures.h"
#include "test_utilities/sanitizer.h"

namespace cfplan {
namespace {

using sampling_internal::EventContext;
using sampling_internal::Interval;
using sampling_internal::TranslationIntervals;

using testing::Icosphere;
using testing::Torus;

Eigen::Vector3d RandomUnit(RandomGenerator& random) {
  return Eigen::Vector3d(random.Normal(), random.Normal(), random.Normal()).normalized();
}

// Both searches at one pose, for a rotation about a random axis through c_B and a translation
// along a random direction (downwards when `down`); returns how many of the four intervals an
// event bounds.
int ExpectSameIntervals(EventContext ctx, const Eigen::Isometry3d& X_BA, const Eigen::Vector3d& c_B,
                        RandomGenerator& random, bool down = false) {
  const Eigen::Vector3d r_B = RandomUnit(random);
  Eigen::Vector3d v_B = RandomUnit(random);
  if (down && v_B.z() > 0.0) v_B.z() = -v_B.z();
  const double limit = ctx.pair->moving().diagonal() + ctx.pair->fixed().diagonal();
  ctx.broad_phase = EventContext::BroadPhase::kNever;
  const Interval rotation_all = sampling_internal::FreeRotationInterval(ctx, X_BA, r_B, c_B);
  const TranslationIntervals translation_all =
      sampling_internal::FreeTranslationIntervals(ctx, X_BA, v_B, limit);
  ctx.broad_phase = EventContext::BroadPhase::kAlways;
  const Interval rotation = sampling_internal::FreeRotationInterval(ctx, X_BA, r_B, c_B);
  const TranslationIntervals translation =
      sampling_internal::FreeTranslationIntervals(ctx, X_BA, v_B, limit);
  EXPECT_EQ(rotation.lo, rotation_all.lo);
  EXPECT_EQ(rotation.hi, rotation_all.hi);
  // Again about the same axis: the search starts from the window where the last one ended.
  const Interval again = sampling_internal::FreeRotationInterval(ctx, X_BA, r_B, c_B);
  EXPECT_EQ(again.lo, rotation_all.lo);
  EXPECT_EQ(again.hi, rotation_all.hi);
  EXPECT_EQ(translation.strict.lo, translation_all.strict.lo);
  EXPECT_EQ(translation.strict.hi, translation_all.strict.hi);
  EXPECT_EQ(translation.anchored.lo, translation_all.anchored.lo);
  EXPECT_EQ(translation.anchored.hi, translation_all.anchored.hi);
  return (rotation_all.hi < 3.0) + (rotation_all.lo > -3.0) + (translation_all.strict.hi < limit) +
         (translation_all.strict.lo > -limit);
}

// The sampler's tables of both parts and an event context over them (no anchors, no exclusions).
struct PairEvents {
  explicit PairEvents(const ContactPair& pair)
      : tables_A(sampling_internal::BuildTables(pair.moving())),
        tables_B(sampling_internal::BuildTables(pair.fixed())) {
    ctx.pair = &pair;
    ctx.tables_A = &tables_A;
    ctx.tables_B = &tables_B;
    ctx.on_element_tol = kEventOnElementFactor * pair.tolerances().length;
  }
  PairEvents(const PairEvents&) = delete;
  PairEvents& operator=(const PairEvents&) = delete;
  const sampling_internal::PolyhedronTables tables_A, tables_B;
  EventContext ctx;
};

// Poses where a random vertex of A is put at a random point of B's surface, A turned at random
// (the parts may cross elsewhere), and A's lowest vertex resting on B's top at the origin: the
// rotations turn about the contact point. Half the searches exclude the contact's closures.
void ExpectBroadPhaseChangesNothing(const ContactPair& pair, int poses, std::uint64_t seed) {
  const PairEvents events(pair);
  const EventContext& ctx = events.ctx;
  const Polyhedron& A = pair.moving();
  const Polyhedron& B = pair.fixed();
  RandomGenerator random(seed);
  int bounded = 0;
  for (int k = 0; k < poses; ++k) {
    SCOPED_TRACE("pose " + std::to_string(k));
    const VertexIndex v(
        static_cast<int>(random.UniformIndex(static_cast<std::size_t>(A.num_vertices()))));
    const FaceIndex f(
        static_cast<int>(random.UniformIndex(static_cast<std::size_t>(B.num_faces()))));
    const auto& t = B.face(f).triangles.front();
    const Eigen::Vector3d on_B =
        (B.vertex(t[0]).p_P + B.vertex(t[1]).p_P + B.vertex(t[2]).p_P) / 3.0;
    Eigen::Isometry3d X_BA = Eigen::Isometry3d::Identity();
    X_BA.linear() =
        Eigen::Quaterniond(random.Normal(), random.Normal(), random.Normal(), random.Normal())
            .normalized()
            .toRotationMatrix();
    X_BA.translation() = on_B - X_BA.linear() * A.vertex(v).p_P;
    EventContext excluding = ctx;
    excluding.exclude_A.push_back(ClosureOf(A, ElementRef::Vertex(v)));
    excluding.exclude_B.push_back(ClosureOf(B, ElementRef::Face(f)));
    bounded += ExpectSameIntervals(k % 2 ? excluding : ctx, X_BA, on_B, random);
  }
  // Resting on the lowest vertex at the top of B (the pose's contact point at B's top centre).
  Eigen::Isometry3d X_BA = Eigen::Isometry3d::Identity();
  int lowest = 0;
  for (int v = 0; v < A.num_vertices(); ++v) {
    if (A.vertex(VertexIndex(v)).p_P.z() < A.vertex(VertexIndex(lowest)).p_P.z()) lowest = v;
  }
  const Eigen::Vector3d top(0.0, 0.0, B.bounding_box().max().z());
  X_BA.translation() = top - A.vertex(VertexIndex(lowest)).p_P;
  for (int k = 0; k < poses; ++k) bounded += ExpectSameIntervals(ctx, X_BA, top, random);
  // Lifted clear of B by a quarter of A's size: the events are far along the motions, which
  // turn about axes through points up to A's size away (A swings down onto B).
  const double size = A.diagonal();
  X_BA.translation().z() += size / 4.0;
  for (int k = 0; k < poses; ++k) {
    const Eigen::Vector3d c_B = X_BA * A.bounding_box().center() + size * RandomUnit(random);
    bounded += ExpectSameIntervals(ctx, X_BA, c_B, random, true);
  }
  EXPECT_GT(bounded, poses) << "most intervals are bounded by an event";
}

// Turns about B's vertical axis through random points, A upright and slid at random over B's
// top (touching, lifted or sunk by up to a twentieth of its size): every search but the first
// starts from the window where the last one about that axis ended, whatever the pose.
void ExpectRememberedWindowsChangeNothing(const ContactPair& pair, int poses, std::uint64_t seed) {
  const PairEvents events(pair);
  EventContext broad = events.ctx;
  EventContext all = events.ctx;
  broad.broad_phase = EventContext::BroadPhase::kAlways;
  all.broad_phase = EventContext::BroadPhase::kNever;
  const Polyhedron& A = pair.moving();
  const double size = A.diagonal();
  const double bottom = A.bounding_box().min().z();
  const double top = pair.fixed().bounding_box().max().z();
  RandomGenerator random(seed);
  int bounded = 0;
  for (int k = 0; k < poses; ++k) {
    SCOPED_TRACE("pose " + std::to_string(k));
    Eigen::Isometry3d X_BA = Eigen::Isometry3d::Identity();
    X_BA.translation() =
        Eigen::Vector3d(random.Uniform(-0.5, 0.5) * size, random.Uniform(-0.5, 0.5) * size,
                        top - bottom + random.Uniform(-0.05, 0.05) * size);
    const Eigen::Vector3d c_B(random.Uniform(-0.5, 0.5) * size, random.Uniform(-0.5, 0.5) * size,
                              top);
    const Interval expected =
        sampling_internal::FreeRotationInterval(all, X_BA, Eigen::Vector3d::UnitZ(), c_B);
    const Interval found =
        sampling_internal::FreeRotationInterval(broad, X_BA, Eigen::Vector3d::UnitZ(), c_B);
    EXPECT_EQ(found.lo, expected.lo);
    EXPECT_EQ(found.hi, expected.hi);
    bounded += expected.hi < 3.0;
  }
  EXPECT_GT(bounded, 0) << "some turns are bounded by an event";
  EXPECT_LT(bounded, poses) << "some turns are free";
}

TEST(EventBroadPhase, RememberedWindowsGiveTheSameIntervals) {
  const ContactPair sphere(Icosphere(7, 2.5), MakeBox({12.0, 12.0, 0.5}, {0.0, 0.0, -0.25}));
  ExpectRememberedWindowsChangeNothing(sphere, testing::SweepCount(60, 12), 4);
  const ContactPair torus(Torus(32, 16, 3.0, 1.2), MakeBox({6.2, 4.8, 1.25}, {0.0, 0.0, -0.625}));
  ExpectRememberedWindowsChangeNothing(torus, testing::SweepCount(60, 12), 5);
}

TEST(EventBroadPhase, IcosphereOnASlabGivesTheSameIntervals) {
  const ContactPair pair(Icosphere(7, 2.5), MakeBox({12.0, 12.0, 0.5}, {0.0, 0.0, -0.25}));
  ExpectBroadPhaseChangesNothing(pair, testing::SweepCount(30, 6), 1);
}

TEST(EventBroadPhase, TorusOnABoxGivesTheSameIntervals) {
  const ContactPair pair(Torus(32, 16, 3.0, 1.2), MakeBox({6.2, 4.8, 1.25}, {0.0, 0.0, -0.625}));
  ExpectBroadPhaseChangesNothing(pair, testing::SweepCount(30, 6), 2);
}

TEST(EventBroadPhase, FactoryRoundPegOnItsHolePlateGivesTheSameIntervals) {
  const ContactPair pair(
      testing::LoadModel("third_party/isaacgymenvs-factory/factory_round_peg_8mm_loose.obj"),
      testing::LoadModel("third_party/isaacgymenvs-factory/factory_round_hole_8mm_subdiv_3x.obj"));
  ExpectBroadPhaseChangesNothing(pair, testing::SweepCount(2, 1), 3);
}

// A search within [0, L] finds the events of the full search that lie in it: its intervals are
// the full ones cut at L (the sampler asks whether a jump of length L meets an event). The cube
// at random poses over the L-shape's floor and wall (touching or crossing), random directions.
TEST(EventSearchRange, WithinARangeGivesTheFullSearchCutThere) {
  const ContactPair pair(testing::LoadModel("paper/cube.obj"),
                         testing::LoadModel("paper/l_shape.obj"));
  const PairEvents events(pair);
  const double limit = pair.moving().diagonal() + pair.fixed().diagonal();
  RandomGenerator random(6);
  int cut = 0, bounded = 0;
  for (int k = 0; k < testing::SweepCount(400, 80); ++k) {
    SCOPED_TRACE("pose " + std::to_string(k));
    Eigen::Isometry3d X_BA = Eigen::Isometry3d::Identity();
    X_BA.linear() =
        Eigen::Quaterniond(random.Normal(), random.Normal(), random.Normal(), random.Normal())
            .normalized()
            .toRotationMatrix();
    X_BA.translation() = Eigen::Vector3d(random.Uniform(0.0, 80.0), random.Uniform(0.0, 80.0),
                                         random.Uniform(10.0, 40.0));
    const Eigen::Vector3d v_B = RandomUnit(random);
    const double L = random.Uniform(0.0, 40.0);
    const TranslationIntervals full =
        sampling_internal::FreeTranslationIntervals(events.ctx, X_BA, v_B, limit);
    const TranslationIntervals within =
        sampling_internal::FreeTranslationIntervalsWithin(events.ctx, X_BA, v_B, {0.0, L});
    EXPECT_EQ(within.strict.hi, std::min(full.strict.hi, L));
    EXPECT_EQ(within.anchored.hi, std::min(full.anchored.hi, L));
    cut += full.strict.hi > L;
    bounded += full.strict.hi < L;
  }
  EXPECT_GT(cut, 0) << "some moves end before their first event";
  EXPECT_GT(bounded, 0) << "some moves meet an event on the way";
}

}  // namespace
}  // namespace cfplan
