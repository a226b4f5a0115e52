#include "contact_events.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "cfplan/core/constants.h"
#include "cfplan/core/contact_constraints.h"
#include "cfplan/core/polyhedron.h"
#include "cfplan/core/predicates.h"
#include "cfplan/core/stamped_set.h"
#include "cfplan/core/swept_candidates.h"
#include "event_anchors.h"
#include "event_motions.h"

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

// The elements of one part that the closures exclude, marked in sets reused across searches (a
// search costs the size of the closures, not of the part).
class Exclusions {
 public:
  void Reset(const std::vector<Closure>& closures, const Polyhedron& P,
             std::array<StampedSet, 3>* sets) {
    any_ = !closures.empty();
    sets_ = sets;
    if (!any_) return;
    (*sets)[0].Clear(static_cast<std::size_t>(P.num_vertices()));
    (*sets)[1].Clear(static_cast<std::size_t>(P.num_edges()));
    (*sets)[2].Clear(static_cast<std::size_t>(P.num_faces()));
    for (const Closure& c : closures) {
      for (int i : c.vertices) (*sets)[0].Insert(i);
      for (int i : c.edges) (*sets)[1].Insert(i);
      for (int i : c.faces) (*sets)[2].Insert(i);
    }
  }
  bool vertex(int i) const { return any_ && (*sets_)[0].Contains(i); }
  bool edge(int i) const { return any_ && (*sets_)[1].Contains(i); }
  bool face(int i) const { return any_ && (*sets_)[2].Contains(i); }

 private:
  bool any_ = false;
  std::array<StampedSet, 3>* sets_ = nullptr;
};

// The elements of both parts at the start of the motion (A's vertices in B), the bounds of each
// under the motion (two elements can meet during the motion only when their bounds meet), and
// the elements the context excludes. Each is computed when first asked for, in per-thread
// storage reused across searches, so a search costs the elements it looks at.
template <typename Motion>
class MotionElements {
 public:
  using Bound = typename Motion::Bound;
  // An element of B that a search pairs: its index, its bound, and its terms for the motion.
  template <typename Terms>
  struct Fixed {
    int index;
    Bound bound;
    Terms terms;
  };
  // With the hull of each kind's bounds (when it has any): an element of A whose bound misses
  // it can meet none of them.
  struct FixedElements {
    std::vector<Fixed<typename Motion::VertexOfB>> vertices;
    std::vector<Fixed<typename Motion::EdgeOfB>> edges;
    std::vector<Fixed<typename Motion::FaceOfB>> faces;
    Bound vertices_hull, edges_hull, faces_hull;
  };
  MotionElements(const EventContext& ctx, const Eigen::Isometry3d& X_BA, const Motion& motion)
      : A(ctx.pair->moving()), B(ctx.pair->fixed()), ctx_(ctx), X_BA_(X_BA), motion_(motion),
        store_(Spare().in_use ? local_ : Spare()) {
    store_.in_use = true;
    out_A.Reset(ctx.exclude_A, A, &store_.excluded_A);
    out_B.Reset(ctx.exclude_B, B, &store_.excluded_B);
    Reset(kQ, A.num_vertices());
    Reset(kVertexA, A.num_vertices());
    Reset(kEdgeA, A.num_edges());
    Reset(kFaceA, A.num_faces());
    Reset(kVertexB, B.num_vertices());
    Reset(kEdgeB, B.num_edges());
    Reset(kFaceB, B.num_faces());
    q_ = store_.q_A.data();
    for (int k = kVertexA; k < kKinds; ++k) bounds_[k] = store_.bounds[k].data();
  }
  ~MotionElements() { store_.in_use = false; }
  // Computes every element's bound now, for a search that pairs all of them (the accessors then
  // skip the "computed yet?" test). Each kind reads only kinds computed before it.
  void ComputeAll() {
    for (int v = 0; v < A.num_vertices(); ++v) {
      q_[v] = X_BA_ * A.vertex(VertexIndex(v)).p_P;
      bounds_[kVertexA][v] = motion_.Point(q_[v]);
    }
    for (int v = 0; v < B.num_vertices(); ++v) bounds_[kVertexB][v] = VertexBoundB(v);
    all_computed_ = true;
    for (int e = 0; e < A.num_edges(); ++e) bounds_[kEdgeA][e] = EdgeBoundA(e);
    for (int f = 0; f < A.num_faces(); ++f) bounds_[kFaceA][f] = FaceBoundA(f);
    for (int e = 0; e < B.num_edges(); ++e) bounds_[kEdgeB][e] = EdgeBoundB(e);
    for (int f = 0; f < B.num_faces(); ++f) bounds_[kFaceB][f] = FaceBoundB(f);
  }
  // The elements a search of every pair looks at (after ComputeAll): all of A's, and those of
  // B whose bounds meet the hull of A's bounds. A pair can meet only when B's element meets that
  // hull, so these give the same events as every pair, for one bound test per element of B.
  const SweptCandidates& NearElements(const Motion& motion) {
    Bound hull = bounds_[kVertexA][0];
    for (const Kind kind : {kVertexA, kEdgeA, kFaceA}) {
      const int n =
          kind == kVertexA ? A.num_vertices() : (kind == kEdgeA ? A.num_edges() : A.num_faces());
      for (int i = 0; i < n; ++i) hull = Hull(hull, bounds_[kind][i]);
    }
    SweptCandidates& near = store_.near;
    auto fill = [](std::vector<int>& ids, int n) {
      ids.resize(static_cast<std::size_t>(n));
      for (int i = 0; i < n; ++i) ids[i] = i;
    };
    fill(near.vertices_A, A.num_vertices());
    fill(near.edges_A, A.num_edges());
    fill(near.faces_A, A.num_faces());
    auto cull = [&](std::vector<int>& ids, Kind kind, int n) {
      ids.clear();
      for (int i = 0; i < n; ++i) {
        if (motion.MayMeet(hull, bounds_[kind][i])) ids.push_back(i);
      }
    };
    cull(near.vertices_B, kVertexB, B.num_vertices());
    cull(near.edges_B, kEdgeB, B.num_edges());
    cull(near.faces_B, kFaceB, B.num_faces());
    return near;
  }
  // The elements of B among these lists that the context does not exclude, prepared once for
  // the pairs of the search.
  const FixedElements& PrepareB(const std::vector<int>& vertices, const std::vector<int>& edges,
                                const std::vector<int>& faces) {
    FixedElements& fixed = store_.fixed_B;
    fixed.vertices.clear();
    fixed.edges.clear();
    fixed.faces.clear();
    for (const int v : vertices) {
      if (!out_B.vertex(v)) {
        fixed.vertices.push_back(
            {v, vertex_B(v), motion_.FixedVertex(B.vertex(VertexIndex(v)).p_P)});
      }
    }
    for (const int e : edges) {
      if (out_B.edge(e)) continue;
      const Edge& edge = B.edge(EdgeIndex(e));
      fixed.edges.push_back({e, edge_B(e), motion_.FixedEdge(edge, B.vertex(edge.v0).p_P)});
    }
    for (const int f : faces) {
      if (!out_B.face(f))
        fixed.faces.push_back({f, face_B(f), motion_.FixedFace(B.face(FaceIndex(f)))});
    }
    auto hull = [](const auto& list, Bound* out) {
      if (list.empty()) return;
      *out = list.front().bound;
      for (const auto& e : list) *out = Hull(*out, e.bound);
    };
    hull(fixed.vertices, &fixed.vertices_hull);
    hull(fixed.edges, &fixed.edges_hull);
    hull(fixed.faces, &fixed.faces_hull);
    return fixed;
  }
  MotionElements(const MotionElements&) = delete;
  MotionElements& operator=(const MotionElements&) = delete;

  // A's vertex v in B.
  const Eigen::Vector3d& q_A(int v) {
    if (!all_computed_ && store_.have[kQ].Insert(v)) q_[v] = X_BA_ * A.vertex(VertexIndex(v)).p_P;
    return q_[v];
  }
  const Bound& vertex_A(int v) {
    return Get(kVertexA, v, [&] { return motion_.Point(q_A(v)); });
  }
  const Bound& edge_A(int e) {
    return Get(kEdgeA, e, [&] { return EdgeBoundA(e); });
  }
  const Bound& face_A(int f) {
    return Get(kFaceA, f, [&] { return FaceBoundA(f); });
  }
  const Bound& vertex_B(int v) {
    return Get(kVertexB, v, [&] { return VertexBoundB(v); });
  }
  const Bound& edge_B(int e) {
    return Get(kEdgeB, e, [&] { return EdgeBoundB(e); });
  }
  const Bound& face_B(int f) {
    return Get(kFaceB, f, [&] { return FaceBoundB(f); });
  }

  const Polyhedron& A;
  const Polyhedron& B;
  Exclusions out_A, out_B;

 private:
  enum Kind { kQ, kVertexA, kEdgeA, kFaceA, kVertexB, kEdgeB, kFaceB, kKinds };
  struct Store {
    std::vector<Eigen::Vector3d> q_A;
    std::array<std::vector<Bound>, kKinds> bounds;
    std::array<StampedSet, kKinds> have;
    std::array<StampedSet, 3> excluded_A, excluded_B;
    SweptCandidates near;
    FixedElements fixed_B;
    bool in_use = false;
  };
  static Store& Spare() {
    thread_local Store spare;
    return spare;
  }
  void Reset(Kind kind, int size) {
    const std::size_t n = static_cast<std::size_t>(size);
    if (kind == kQ) {
      if (store_.q_A.size() < n) store_.q_A.resize(n);
    } else if (store_.bounds[kind].size() < n) {
      store_.bounds[kind].resize(n);
    }
    store_.have[kind].Clear(n);
  }
  Bound EdgeBoundA(int e) {
    const Edge& edge = A.edge(EdgeIndex(e));
    const int v0 = edge.v0.value(), v1 = edge.v1.value();
    return motion_.Segment(q_A(v0), q_A(v1), vertex_A(v0), vertex_A(v1));
  }
  Bound FaceBoundA(int f) {
    const FacePolygon& poly = ctx_.tables_A->faces[f];
    return motion_.FaceBound(
        A.face(FaceIndex(f)), [&](int v) { return vertex_A(v); }, X_BA_ * poly.center_P,
        poly.radius);
  }
  Bound VertexBoundB(int v) const { return motion_.Point(B.vertex(VertexIndex(v)).p_P); }
  Bound EdgeBoundB(int e) {
    const Edge& edge = B.edge(EdgeIndex(e));
    return motion_.Segment(B.vertex(edge.v0).p_P, B.vertex(edge.v1).p_P, vertex_B(edge.v0.value()),
                           vertex_B(edge.v1.value()));
  }
  Bound FaceBoundB(int f) {
    const FacePolygon& poly = ctx_.tables_B->faces[f];
    return motion_.FaceBound(
        B.face(FaceIndex(f)), [&](int v) { return vertex_B(v); }, poly.center_P, poly.radius);
  }
  template <typename Compute>
  const Bound& Get(Kind kind, int i, Compute compute) {
    if (all_computed_ || store_.have[kind].Contains(i)) return bounds_[kind][i];
    return Fill(kind, i, compute);
  }
  template <typename Compute>
  [[gnu::noinline]] const Bound& Fill(Kind kind, int i, Compute compute) {
    const Bound b = compute();  // (may fill other entries first)
    store_.have[kind].Insert(i);
    return bounds_[kind][i] = b;
  }

  const EventContext& ctx_;
  const Eigen::Isometry3d X_BA_;
  const Motion& motion_;
  // The thread's store, or (for a search inside another) one of its own.
  Store local_;
  Store& store_;
  // The store's arrays (sized by the constructor, not resized while the search runs).
  Eigen::Vector3d* q_ = nullptr;
  std::array<Bound*, kKinds> bounds_{};
  bool all_computed_ = false;
};

// The elements of each part the search pairs: those NearElements keeps, or the broad phase's
// lists.
template <typename Ids>
struct SearchedElements {
  Ids vertices_A, edges_A, faces_A, vertices_B, edges_B, faces_B;
};

// The events of the three contact kinds (paper §3.1 and §3.2): vertices of A against faces of B,
// vertices of B against faces of A, edges of A against edges of B. `Motion` (RotationMotion or
// TranslationMotion, event_motions.h) gives each pair's event equation, where its elements are
// at a root, and collects the roots. `fixed` holds B's elements (MotionElements::PrepareB); an
// element of A is paired with them only when its bound meets their hull.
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
        const Edge& edge_b = el.B.edge(EdgeIndex(eb));
        Eigen::Vector3d q;
        if (SegmentSegmentDistance(motion.PointOfA(q0, t), motion.PointOfA(q1, t),
                                   el.B.vertex(edge_b.v0).p_P, el.B.vertex(edge_b.v1).p_P,
                                   &q) > ctx.on_element_tol) {
          return Verdict::kOff;
        }
        if (ctx.anchors.empty()) return Verdict::kEvent;
        return SkipEdgeEdge(ctx, ea, eb, q, motion.PoseAt(t)) ? Verdict::kSkipped : Verdict::kEvent;
      });
    }
  }
}

template <typename Motion, typename Ids>
void AddContactEvents(const EventContext& ctx, const SearchedElements<Ids>& ids,
                      MotionElements<Motion>& el, Motion& motion) {
  const auto& fixed = el.PrepareB(ids.vertices_B, ids.edges_B, ids.faces_B);
  AddVertexFaceEvents(ctx, ids.vertices_A, fixed, el, motion);
  AddFaceVertexEvents(ctx, ids.faces_A, fixed, el, motion);
  AddEdgeEdgeEvents(ctx, ids.edges_A, fixed, el, motion);
}

// In-plane crossings of concave edges. A vertex of one part and an edge of the other that stay
// in one plane during the motion (for a rotation: a plane perpendicular to the axis) have
// edge-edge and vertex-face conditions that are identically zero (or never zero): a face of A
// moving in the plane of B's face past B's concave boundary edge, which enters B, needs the
// vertex-on-edge-line events. Crossing a concave edge starts with a vertex of one part reaching
// it, or with the edge's own end reaching an edge of the other part. `motion.InPlane` selects
// the edges that can move in such a plane. As for the contact events, a pair is tried only when
// the bounds of its elements under the motion meet (an edge's bound holds its ends').
template <typename Motion, typename Ids>
void AddConcaveEdgeEvents(const SearchedElements<Ids>& ids, MotionElements<Motion>& el,
                          Motion& motion) {
  const Polyhedron& A = el.A;
  const Polyhedron& B = el.B;
  for (const int eb : ids.edges_B) {
    const Edge& edge_b = B.edge(EdgeIndex(eb));
    if (edge_b.convex || el.out_B.edge(eb) || !motion.InPlane(edge_b.direction_P)) continue;
    const Eigen::Vector3d& p0 = B.vertex(edge_b.v0).p_P;
    const Eigen::Vector3d& p1 = B.vertex(edge_b.v1).p_P;
    for (const int v : ids.vertices_A) {
      if (!el.out_A.vertex(v) && motion.MayMeet(el.vertex_A(v), el.edge_B(eb))) {
        motion.VertexOfAOnEdgeOfB(el.q_A(v), p0, p1);
      }
    }
    for (const int ea : ids.edges_A) {
      const Edge& edge_a = A.edge(EdgeIndex(ea));
      if (el.out_A.edge(ea)) continue;
      const Eigen::Vector3d& q0 = el.q_A(edge_a.v0.value());
      const Eigen::Vector3d& q1 = el.q_A(edge_a.v1.value());
      if (!motion.InPlane(q1 - q0) || !motion.MayMeet(el.edge_A(ea), el.edge_B(eb))) continue;
      for (VertexIndex end : {edge_b.v0, edge_b.v1}) {
        if (!el.out_B.vertex(end.value())) motion.VertexOfBOnEdgeOfA(B.vertex(end).p_P, q0, q1);
      }
    }
  }
  for (const int ea : ids.edges_A) {
    const Edge& edge_a = A.edge(EdgeIndex(ea));
    if (edge_a.convex || el.out_A.edge(ea)) continue;
    const Eigen::Vector3d& q0 = el.q_A(edge_a.v0.value());
    const Eigen::Vector3d& q1 = el.q_A(edge_a.v1.value());
    if (!motion.InPlane(q1 - q0)) continue;
    for (const int v : ids.vertices_B) {
      if (!el.out_B.vertex(v) && motion.MayMeet(el.edge_A(ea), el.vertex_B(v))) {
        motion.VertexOfBOnEdgeOfA(B.vertex(VertexIndex(v)).p_P, q0, q1);
      }
    }
    for (const int eb : ids.edges_B) {
      const Edge& edge_b = B.edge(EdgeIndex(eb));
      if (el.out_B.edge(eb) || !motion.InPlane(edge_b.direction_P) ||
          !motion.MayMeet(el.edge_A(ea), el.edge_B(eb))) {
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

// Every event of the searched element pairs.
template <typename Motion, typename Ids>
void AddEvents(const EventContext& ctx, const SearchedElements<Ids>& ids,
               MotionElements<Motion>& el, Motion& motion) {
  AddContactEvents(ctx, ids, el, motion);
  AddConcaveEdgeEvents(ids, el, motion);
}

// The broad phase's lists.
using Lists = const std::vector<int>&;
SearchedElements<Lists> ListedElements(const SweptCandidates& c) {
  return {c.vertices_A, c.edges_A, c.faces_A, c.vertices_B, c.edges_B, c.faces_B};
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

// The reach of the broad phase: an event point is on an element within on_element_tol.
double BroadPhaseReach(const EventContext& ctx) {
  return 2.0 * (ctx.on_element_tol + ctx.pair->tolerances().length);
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
  el.ComputeAll();
  AddEvents(ctx, ListedElements(el.NearElements(motion)), el, motion);
}

// The events of the pairs the broad phase lists for `swept`: true when it listed them, false when
// it gave up because its box tests would cost more than trying every pair (done instead; a
// pair's bound test costs about 1 / kPairTestsPerBoxTest of a box test).
template <typename Motion>
bool AddSweptEvents(const EventContext& ctx, const Eigen::Isometry3d& X_BA,
                    const SweptMotion& swept, MotionElements<Motion>& el, Motion& motion) {
  thread_local SweptCandidates candidates;
  const double budget = AllPairs(*ctx.pair) / kPairTestsPerBoxTest;
  if (!Record(
          ctx,
          FindSweptCandidates(*ctx.pair, X_BA, swept, BroadPhaseReach(ctx), budget, &candidates),
          candidates)) {
    AddAllEvents(ctx, el, motion);
    return false;
  }
  AddEvents(ctx, ListedElements(candidates), el, motion);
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
