#pragma once
// Contact events along a one-parameter motion of A (paper §3.1, find_angle_range, and §3.2,
// find_trans_range): the parameter values at which a vertex of A reaches a face of B, a vertex of
// B reaches a face of A, or an edge of A reaches an edge of B. For a rotation by t about a fixed
// axis each such condition is a·cos t + b·sin t + c = 0; for a translation by d it is linear.
// The interval around 0 that no event bounds is free of new contacts and of penetration.

#include <atomic>
#include <vector>

#include <Eigen/Geometry>

#include "cfplan/core/contact_pair.h"
#include "sampling_geometry.h"

namespace cfplan::sampling_internal {

// Everything the event search needs about the pair.
struct EventContext {
  const ContactPair* pair = nullptr;
  const PolyhedronTables* tables_A = nullptr;
  const PolyhedronTables* tables_B = nullptr;
  // Tolerance for "the event point lies on the element" (inclusive), in model units.
  double on_element_tol = 0.0;
  // Pairs that touch the closure of one of these PCs are ignored (Hybrid Method: the range for
  // one PC only). Empty for the full range.
  std::vector<Closure> exclude_A;
  std::vector<Closure> exclude_B;
  // PCs whose contact region contains a point fixed by the motion (the rotation centre, or the
  // meeting point of trans_1PC), so that the PC holds throughout: events that only move the
  // boundary of such a PC's region across a convex edge of uA or uB (e.g. A's face sliding over
  // the convex rim of B's face) create no new contact and are not counted.
  struct Anchor {
    ElementRef a, b;
    Closure closure_a, closure_b;
  };
  std::vector<Anchor> anchors;
  // Adds `pc` as an anchor.
  void AddAnchor(const PrincipalContact& pc);
  // Whether the search tries only the element pairs the broad phase lists (FindSweptCandidates,
  // in growing windows of the motion) or every pair. Both give the same intervals; kAuto uses
  // the broad phase when the parts have many edge pairs.
  enum class BroadPhase { kAuto, kNever, kAlways };
  BroadPhase broad_phase = BroadPhase::kAuto;
  // kAuto's record for this context: searches that used the broad phase, and those where it
  // gave up (its lists would have cost more than trying every pair); once it mostly gives up,
  // kAuto stops trying it. And the axis (in A's frame) and final window of the last rotation
  // search, where the next one about the same axis starts: a face flat on a plane turns about
  // its normal alike every time, often freely. (Either way the intervals are the same, even
  // when threads sharing the context interleave their writes.)
  struct BroadPhaseRecord {
    BroadPhaseRecord() = default;
    BroadPhaseRecord(const BroadPhaseRecord& o) { *this = o; }
    BroadPhaseRecord& operator=(const BroadPhaseRecord& o) {
      if (this == &o) return *this;
      tried = o.tried.load();
      gave_up = o.gave_up.load();
      for (int i = 0; i < 3; ++i) last_axis_A[i] = o.last_axis_A[i].load();
      last_angle_window = o.last_angle_window.load();
      return *this;
    }
    mutable std::atomic<unsigned> tried{0}, gave_up{0};
    mutable std::atomic<double> last_axis_A[3] = {0.0, 0.0, 0.0};
    mutable std::atomic<double> last_angle_window{0.0};
  };
  BroadPhaseRecord broad_phase_record;
};

// An interval [lo, hi] around 0 of the motion parameter, lo <= 0 <= hi.
struct Interval {
  double lo = 0.0;
  double hi = 0.0;
  double length() const { return hi - lo; }
};

// The angles about the axis (unit r_B through c_B) that cause no new contact, as the event-free
// interval containing 0; (-pi, pi) when no event occurs.
Interval FreeRotationInterval(const EventContext& ctx, const Eigen::Isometry3d& X_BA,
                              const Eigen::Vector3d& r_B, const Eigen::Vector3d& c_B);

// The translations d along unit v_B that cause no new contact, as the event-free intervals
// containing 0, clamped to [-limit, limit]: `strict` bounded by every event, `anchored` (a
// superset) by the events that the context's anchors do not skip.
struct TranslationIntervals {
  Interval strict, anchored;
};
TranslationIntervals FreeTranslationIntervals(const EventContext& ctx,
                                              const Eigen::Isometry3d& X_BA,
                                              const Eigen::Vector3d& v_B, double limit);
// The same within `range` (lo <= 0 <= hi) instead of [-limit, limit]: events outside it are not
// looked for, and the search costs the element pairs that can meet within it. E.g. whether a
// straight move by `length` meets an event: range [0, just over length].
TranslationIntervals FreeTranslationIntervalsWithin(const EventContext& ctx,
                                                    const Eigen::Isometry3d& X_BA,
                                                    const Eigen::Vector3d& v_B,
                                                    const Interval& range);

// Distance between segments [p0, p1] and [q0, q1]; *mid (when given) is the midpoint of the
// closest points.
double SegmentSegmentDistance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                              const Eigen::Vector3d& q0, const Eigen::Vector3d& q1,
                              Eigen::Vector3d* mid = nullptr);

}  // namespace cfplan::sampling_internal
