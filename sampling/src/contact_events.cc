#include "contact_events.h"

#include <algorithm>
#include <cmath>

#include "cfplan/core/constants.h"
#include "cfplan/core/polyhedron.h"
#include "cfplan/core/predicates.h"
#include "cfplan/core/swept_candidates.h"
#include "event_anchors.h"
#include "event_motions.h"
#include "motion_elements.h"

namespace cfplan::sampling_internal {
namespace {

// The broad phase lists the element pairs of parts with more edge pairs than this (below it,
// trying every pair costs less than the descent).
constexpr double kBroadPhaseEdgePairs = 4096.0;
// The first window of the motion the broad phase sweeps (radians; for translations, a fraction
// of A's bounding-box diagonal).
constexpr double kFirstAngleWindow = 1.0 / 64.0;
constexpr double kFirstDistanceWindow = 1.0 / 64.0;
// Two rotation axes (unit) count as the same for the first window when they differ by less
// than this squared distance (1e-6 rad).
constexpr double kSameAxisSquared = 1e-12;
// How many element pairs' bound tests cost as much as one test of two boxes in the broad phase
// (measured on the generated parts and the Factory round peg).
constexpr double kPairTestsPerBoxTest = 30.0;
// The broad phase pays when it lists at most this fraction of all element pairs.
constexpr double kPaidListFraction = 0.1;
// Searches of one context with the broad phase before kAuto judges whether it pays.
constexpr unsigned kBroadPhaseTrials = 16;

// The elements of A the search pairs with B's prepared ones: all of them, or the broad phase's
// lists.
struct ElementsOfA {
  const std::vector<int>&vertices, &edges, &faces;
};

// The events of the three contact kinds (paper §3.1 and §3.2): vertices of A against faces of B,
// vertices of B against faces of A, edges of A against edges of B. `Motion` (RotationMotion or
// TranslationMotion, event_motions.h) gives each pair's event equation, where its elements are
// at a root, and collects the roots. `fixed` holds B's elements (MotionElements::NearElements or
// PrepareB); an element of A is paired with them only when its bound meets their hull.
template <typename Motion>
void AddVertexFaceEvents(const EventContext& ctx, const std::vector<int>& vertices_A,
                         const typename MotionElements<Motion>::FixedElements& fixed,
                         MotionElements<Motion>& el, Motion& motion) {
  if (fixed.faces.empty()) return;
  for (const int v : vertices_A) {
    if (el.out_A.vertex(v)) continue;
    const typename Motion::Bound& bound_v = el.vertex_A(v);
    if (!motion.MayMeet(bound_v, fixed.faces_hull)) continue;
    const Eigen::Vector3d& q_A = el.q_A(v);
    const typename Motion::VertexOfA vertex = motion.MovingVertex(q_A);
    for (const auto& face : fixed.faces) {
      if (!motion.MayMeet(bound_v, face.bound)) continue;
      const int f = face.index;
      motion.Add(motion.VertexOnFace(vertex, face.terms), [&](const typename Motion::Param& t) {
        const Eigen::Vector3d q = motion.PointOfA(q_A, t);
        if (!PointInFace(*ctx.tables_B, f, q, ctx.on_element_tol, true)) return Verdict::kOff;
        return SkipVertexAFaceB(ctx, v, f, q) ? Verdict::kSkipped : Verdict::kEvent;
      });
    }
  }
}

template <typename Motion>
void AddFaceVertexEvents(const EventContext& ctx, const std::vector<int>& faces_A,
                         const typename MotionElements<Motion>::FixedElements& fixed,
                         MotionElements<Motion>& el, Motion& motion) {
  if (fixed.vertices.empty()) return;
  for (const int f : faces_A) {
    if (el.out_A.face(f)) continue;
    const typename Motion::Bound& bound_f = el.face_A(f);
    if (!motion.MayMeet(bound_f, fixed.vertices_hull)) continue;
    const typename Motion::FaceOfA face =
        motion.MovingFace(el.A.face(FaceIndex(f)), ctx.tables_A->faces[f]);
    for (const auto& vertex : fixed.vertices) {
      if (!motion.MayMeet(bound_f, vertex.bound)) continue;
      const int v = vertex.index;
      motion.Add(motion.FaceOnVertex(face, vertex.terms), [&](const typename Motion::Param& t) {
        const Eigen::Vector3d p_A = motion.PointOfBInA(el.B.vertex(VertexIndex(v)).p_P, t);
        if (!PointInFace(*ctx.tables_A, f, p_A, ctx.on_element_tol, true)) return Verdict::kOff;
        return SkipVertexBFaceA(ctx, v, f, p_A) ? Verdict::kSkipped : Verdict::kEvent;
      });
    }
  }
}

template <typename Motion>
void AddEdgeEdgeEvents(const EventContext& ctx, const std::vector<int>& edges_A,
                       const typename MotionElements<Motion>::FixedElements& fixed,
                       MotionElements<Motion>& el, Motion& motion) {
  if (fixed.edges.empty()) return;
  for (const int ea : edges_A) {
    if (el.out_A.edge(ea)) continue;
    const typename Motion::Bound& bound_ea = el.edge_A(ea);
    if (!motion.MayMeet(bound_ea, fixed.edges_hull)) continue;
    const Edge& edge_a = el.A.edge(EdgeIndex(ea));
    const Eigen::Vector3d& q0 = el.q_A(edge_a.v0.value());
    const Eigen::Vector3d& q1 = el.q_A(edge_a.v1.value());
    const typename Motion::EdgeOfA moving_edge = motion.MovingEdge(q0, q1, edge_a.length);
    for (const auto& edge : fixed.edges) {
      if (!motion.MayMeet(bound_ea, edge.bound)) continue;
      typename Motion::Equation equation;
      if (!motion.EdgeOnEdge(moving_edge, edge.terms, &equation)) continue;
      const int eb = edge.index;
      motion.Add(equation, [&](const typename Motion::Param& t) {
        const Eigen::Vector3d a0 = motion.PointOfA(q0, t), a1 = motion.PointOfA(q1, t);
        if (SegmentApartFromBox(a0, a1, ctx.tables_B->edge_boxes[eb], ctx.on_element_tol)) {
          return Verdict::kOff;
        }
        const Edge& edge_b = el.B.edge(EdgeIndex(eb));
        Eigen::Vector3d q;
        if (SegmentSegmentDistance(a0, a1, el.B.vertex(edge_b.v0).p_P, el.B.vertex(edge_b.v1).p_P,
                                   &q) > ctx.on_element_tol) {
          return Verdict::kOff;
        }
        if (ctx.anchors.empty()) return Verdict::kEvent;
        return SkipEdgeEdge(ctx, ea, eb, q, motion.PoseAt(t)) ? Verdict::kSkipped : Verdict::kEvent;
      });
    }
  }
}

template <typename Motion>
void AddContactEvents(const EventContext& ctx, const ElementsOfA& ids_A,
                      const typename MotionElements<Motion>::FixedElements& fixed,
                      MotionElements<Motion>& el, Motion& motion) {
  AddVertexFaceEvents(ctx, ids_A.vertices, fixed, el, motion);
  AddFaceVertexEvents(ctx, ids_A.faces, fixed, el, motion);
  AddEdgeEdgeEvents(ctx, ids_A.edges, fixed, el, motion);
}

// In-plane crossings of concave edges. A vertex of one part and an edge of the other that stay
// in one plane during the motion (for a rotation: a plane perpendicular to the axis) have
// edge-edge and vertex-face conditions that are identically zero (or never zero): a face of A
// moving in the plane of B's face past B's concave boundary edge, which enters B, needs the
// vertex-on-edge-line events. Crossing a concave edge starts with a vertex of one part reaching
// it, or with the edge's own end reaching an edge of the other part. `motion.InPlane` selects
// the edges that can move in such a plane. As for the contact events, a pair is tried only when
// the bounds of its elements under the motion meet (an edge's bound holds its ends').
template <typename Motion>
void AddConcaveEdgeEvents(const ElementsOfA& ids_A,
                          const typename MotionElements<Motion>::FixedElements& fixed,
                          MotionElements<Motion>& el, Motion& motion) {
  const Polyhedron& A = el.A;
  const Polyhedron& B = el.B;
  for (const auto& fixed_edge : fixed.edges) {
    const Edge& edge_b = B.edge(EdgeIndex(fixed_edge.index));
    if (edge_b.convex || !motion.InPlane(edge_b.direction_P)) continue;
    const Eigen::Vector3d& p0 = B.vertex(edge_b.v0).p_P;
    const Eigen::Vector3d& p1 = B.vertex(edge_b.v1).p_P;
    for (const int v : ids_A.vertices) {
      if (!el.out_A.vertex(v) && motion.MayMeet(el.vertex_A(v), fixed_edge.bound)) {
        motion.VertexOfAOnEdgeOfB(el.q_A(v), p0, p1);
      }
    }
    for (const int ea : ids_A.edges) {
      const Edge& edge_a = A.edge(EdgeIndex(ea));
      if (el.out_A.edge(ea)) continue;
      const Eigen::Vector3d& q0 = el.q_A(edge_a.v0.value());
      const Eigen::Vector3d& q1 = el.q_A(edge_a.v1.value());
      if (!motion.InPlane(q1 - q0) || !motion.MayMeet(el.edge_A(ea), fixed_edge.bound)) continue;
      for (VertexIndex end : {edge_b.v0, edge_b.v1}) {
        if (!el.out_B.vertex(end.value())) motion.VertexOfBOnEdgeOfA(B.vertex(end).p_P, q0, q1);
      }
    }
  }
  for (const int ea : ids_A.edges) {
    const Edge& edge_a = A.edge(EdgeIndex(ea));
    if (edge_a.convex || el.out_A.edge(ea)) continue;
    const Eigen::Vector3d& q0 = el.q_A(edge_a.v0.value());
    const Eigen::Vector3d& q1 = el.q_A(edge_a.v1.value());
    if (!motion.InPlane(q1 - q0)) continue;
    for (const auto& fixed_vertex : fixed.vertices) {
      if (motion.MayMeet(el.edge_A(ea), fixed_vertex.bound)) {
        motion.VertexOfBOnEdgeOfA(B.vertex(VertexIndex(fixed_vertex.index)).p_P, q0, q1);
      }
    }
    for (const auto& fixed_edge : fixed.edges) {
      const Edge& edge_b = B.edge(EdgeIndex(fixed_edge.index));
      if (!motion.InPlane(edge_b.direction_P) || !motion.MayMeet(el.edge_A(ea), fixed_edge.bound)) {
        continue;
      }
      for (VertexIndex end : {edge_a.v0, edge_a.v1}) {
        if (!el.out_A.vertex(end.value())) {
          motion.VertexOfAOnEdgeOfB(el.q_A(end.value()), B.vertex(edge_b.v0).p_P,
                                    B.vertex(edge_b.v1).p_P);
        }
      }
    }
  }
}

// Every event of the searched element pairs: A's listed elements with B's prepared ones.
template <typename Motion>
void AddEvents(const EventContext& ctx, const ElementsOfA& ids_A,
               const typename MotionElements<Motion>::FixedElements& fixed,
               MotionElements<Motion>& el, Motion& motion) {
  AddContactEvents(ctx, ids_A, fixed, el, motion);
  AddConcaveEdgeEvents(ids_A, fixed, el, motion);
}

// Whether the search lists its element pairs by the broad phase rather than trying all.
bool UseBroadPhase(const EventContext& ctx) {
  switch (ctx.broad_phase) {
    case EventContext::BroadPhase::kNever: return false;
    case EventContext::BroadPhase::kAlways: return true;
    case EventContext::BroadPhase::kAuto: break;
  }
  const double pairs = static_cast<double>(ctx.pair->moving().num_edges()) *
                       static_cast<double>(ctx.pair->fixed().num_edges());
  if (pairs <= kBroadPhaseEdgePairs) return false;
  const EventContext::BroadPhaseRecord& record = ctx.broad_phase_record;
  const unsigned tried = record.tried.load(std::memory_order_relaxed);
  return tried < kBroadPhaseTrials || 2 * record.gave_up.load(std::memory_order_relaxed) < tried;
}

// The element pairs a search that tries every pair looks at.
double AllPairs(const ContactPair& pair) {
  const Polyhedron& A = pair.moving();
  const Polyhedron& B = pair.fixed();
  return double(A.num_vertices()) * B.num_faces() + double(A.num_faces()) * B.num_vertices() +
         double(A.num_edges()) * B.num_edges();
}

// Records whether the broad phase listed the pairs (true) or gave up; listing more than a tenth
// of all pairs counts as giving up (the descent cost more than it saved).
bool Record(const EventContext& ctx, bool listed, const SweptCandidates& c) {
  const double listed_pairs = double(c.vertices_A.size()) * c.faces_B.size() +
                              double(c.faces_A.size()) * c.vertices_B.size() +
                              double(c.edges_A.size()) * c.edges_B.size();
  ctx.broad_phase_record.tried.fetch_add(1, std::memory_order_relaxed);
  if (!listed || listed_pairs > kPaidListFraction * AllPairs(*ctx.pair)) {
    ctx.broad_phase_record.gave_up.fetch_add(1, std::memory_order_relaxed);
  }
  return listed;
}

// The first window of a rotation search about unit axis_A (A's frame): where the last one about
// the same axis ended, else kFirstAngleWindow.
double FirstAngleWindow(const EventContext& ctx, const Eigen::Vector3d& axis_A) {
  const EventContext::BroadPhaseRecord& r = ctx.broad_phase_record;
  const Eigen::Vector3d last(r.last_axis_A[0].load(std::memory_order_relaxed),
                             r.last_axis_A[1].load(std::memory_order_relaxed),
                             r.last_axis_A[2].load(std::memory_order_relaxed));
  const bool same_axis = (last - axis_A).squaredNorm() <= kSameAxisSquared;
  return same_axis
             ? std::max(kFirstAngleWindow, r.last_angle_window.load(std::memory_order_relaxed))
             : kFirstAngleWindow;
}

void RecordAngleWindow(const EventContext& ctx, const Eigen::Vector3d& axis_A, double window) {
  const EventContext::BroadPhaseRecord& r = ctx.broad_phase_record;
  for (int i = 0; i < 3; ++i) r.last_axis_A[i].store(axis_A[i], std::memory_order_relaxed);
  r.last_angle_window.store(window, std::memory_order_relaxed);
}

// The events of every element pair.
template <typename Motion>
void AddAllEvents(const EventContext& ctx, MotionElements<Motion>& el, Motion& motion) {
  el.ComputeA();
  const auto& all = el.AllOfA();
  AddEvents(ctx, {all.vertices, all.edges, all.faces}, el.NearElements(motion), el, motion);
}

// The events of the pairs the broad phase lists for `swept`: true when it listed them, false when
// it gave up because its box tests would cost more than trying every pair (done instead; a
// pair's bound test costs about 1 / kPairTestsPerBoxTest of a box test).
template <typename Motion>
bool AddSweptEvents(const EventContext& ctx, const Eigen::Isometry3d& X_BA,
                    const SweptMotion& swept, MotionElements<Motion>& el, Motion& motion) {
  thread_local SweptCandidates candidates;
  const double budget = AllPairs(*ctx.pair) / kPairTestsPerBoxTest;
  if (!Record(ctx,
              FindSweptCandidates(*ctx.pair, X_BA, swept, EventReach(ctx), budget, &candidates),
              candidates)) {
    AddAllEvents(ctx, el, motion);
    return false;
  }
  const auto& fixed = el.PrepareB(candidates.vertices_B, candidates.edges_B, candidates.faces_B);
  AddEvents(ctx, {candidates.vertices_A, candidates.edges_A, candidates.faces_A}, fixed, el,
            motion);
  return true;
}

}  // namespace

void EventContext::AddAnchor(const PrincipalContact& pc) {
  anchors.push_back({pc.a, pc.b, ClosureOf(pair->moving(), pc.a), ClosureOf(pair->fixed(), pc.b)});
}

double SegmentSegmentDistance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                              const Eigen::Vector3d& q0, const Eigen::Vector3d& q1,
                              Eigen::Vector3d* mid) {
  const SegmentClosestPoints c = ClosestPointsOfSegments(p0, p1, q0, q1);
  if (mid) *mid = 0.5 * (c.p + c.q);
  return c.distance;
}

Interval FreeRotationInterval(const EventContext& ctx, const Eigen::Isometry3d& X_BA,
                              const Eigen::Vector3d& r_B, const Eigen::Vector3d& c_B) {
  const bool broad = UseBroadPhase(ctx);
  // Windows: every event within the window comes from a pair the broad phase lists, so the
  // nearest event on each side is certain once it lies within the window. A side it does not
  // certify needs the window out to its nearest event found (the whole turn when there is none).
  // The axis in A's frame keys the window remembered from the last search (broad phase only).
  const Eigen::Vector3d axis_B = r_B.normalized();
  const Eigen::Vector3d axis_A =
      broad ? Eigen::Vector3d(X_BA.linear().transpose() * axis_B) : Eigen::Vector3d::Zero();
  SweptMotion swept{SweptMotion::Kind::kRotation, axis_B, c_B,
                    broad ? FirstAngleWindow(ctx, axis_A) : kFirstAngleWindow};
  for (;;) {
    RotationMotion motion(ctx, X_BA, r_B, c_B);
    MotionElements<RotationMotion> elements(ctx, X_BA, motion);
    bool listed = false;
    if (broad) {
      listed = AddSweptEvents(ctx, X_BA, swept, elements, motion);
    } else {
      AddAllEvents(ctx, elements, motion);
    }
    motion.AddCrossingAnchorEvents();
    const Interval found = motion.Result();
    if (!listed || swept.window >= kPi || (found.hi <= swept.window && found.lo >= -swept.window)) {
      if (listed) RecordAngleWindow(ctx, axis_A, swept.window);
      return found;
    }
    swept.window = std::min(kPi, std::max(found.hi, -found.lo));
  }
}

TranslationIntervals FreeTranslationIntervals(const EventContext& ctx,
                                              const Eigen::Isometry3d& X_BA,
                                              const Eigen::Vector3d& v_B, double limit) {
  return FreeTranslationIntervalsWithin(ctx, X_BA, v_B, {-limit, limit});
}

TranslationIntervals FreeTranslationIntervalsWithin(const EventContext& ctx,
                                                    const Eigen::Isometry3d& X_BA,
                                                    const Eigen::Vector3d& v_B,
                                                    const Interval& range) {
  const bool broad = UseBroadPhase(ctx);
  const double size = ctx.pair->moving().bounding_box().diagonal().norm();
  const double limit = std::max(-range.lo, range.hi);
  SweptMotion swept{SweptMotion::Kind::kTranslation, v_B.normalized(), Eigen::Vector3d::Zero(),
                    std::min(limit, kFirstDistanceWindow * size)};
  for (;;) {
    TranslationMotion motion(ctx, X_BA, v_B, range);
    MotionElements<TranslationMotion> elements(ctx, X_BA, motion);
    bool listed = false;
    if (broad) {
      listed = AddSweptEvents(ctx, X_BA, swept, elements, motion);
    } else {
      AddAllEvents(ctx, elements, motion);
    }
    const TranslationIntervals found = motion.Result();
    if (!listed || swept.window >= limit ||
        (found.anchored.hi <= swept.window && found.anchored.lo >= -swept.window)) {
      return found;
    }
    swept.window = std::min(limit, std::max(found.anchored.hi, -found.anchored.lo));
  }
}

}  // namespace cfplan::sampling_internal
