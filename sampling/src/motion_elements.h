#pragma once
// The elements of both parts that one contact-event search (contact_events.cc) pairs: A's
// vertices in B, each element's bound under the motion, the elements the context excludes, and
// B's elements prepared for the pairs of the search.

#include <array>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "cfplan/core/polyhedron.h"
#include "cfplan/core/stamped_set.h"
#include "contact_events.h"
#include "event_motions.h"
#include "sampling_geometry.h"

namespace cfplan::sampling_internal {

// How near two elements must come for the event search to look at their pair: an event point is
// on an element within on_element_tol (doubled, with the length tolerance, for rounding).
inline double EventReach(const EventContext& ctx) {
  return 2.0 * (ctx.on_element_tol + ctx.pair->tolerances().length);
}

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
        store_(Spare().in_use ? local_.emplace() : Spare()) {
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
  // Computes every bound of A's elements now, for a search that pairs all of them (A's
  // accessors then skip the "computed yet?" test). Each kind reads only kinds computed before it.
  void ComputeA() {
    for (int v = 0; v < A.num_vertices(); ++v) {
      q_[v] = X_BA_ * A.vertex(VertexIndex(v)).p_P;
      bounds_[kVertexA][v] = motion_.Point(q_[v]);
    }
    computed_[kQ] = computed_[kVertexA] = computed_[kEdgeA] = computed_[kFaceA] = true;
    // Read A's vertices and their bounds straight from the arrays just filled.
    auto q = [this](int v) -> const Eigen::Vector3d& { return q_[v]; };
    auto vertex_bound = [this](int v) -> const Bound& { return bounds_[kVertexA][v]; };
    for (int e = 0; e < A.num_edges(); ++e) bounds_[kEdgeA][e] = EdgeBoundA(e, q, vertex_bound);
    for (int f = 0; f < A.num_faces(); ++f) bounds_[kFaceA][f] = FaceBoundA(f, vertex_bound);
  }
  // The elements of B that a search of every pair looks at (after ComputeA), prepared as by
  // PrepareB: those the context does not exclude whose bounds meet the hull of A's bounds. A pair
  // can meet only when B's element meets that hull, so these give the same events as every pair,
  // for one bound test per element of B. B's elements whose box (in B, fixed) misses the box of
  // the hull (widened by the reach of an event, EventReach) cannot come near A: the bounds of
  // their edges and faces are not computed (those of B's vertices are, all of them first, for the
  // edges' and faces' bounds to read).
  const FixedElements& NearElements(const Motion& motion) {
    Bound hull = bounds_[kVertexA][0];
    for (const Kind kind : {kVertexA, kEdgeA, kFaceA}) {
      const int n =
          kind == kVertexA ? A.num_vertices() : (kind == kEdgeA ? A.num_edges() : A.num_faces());
      for (int i = 0; i < n; ++i) hull = Hull(hull, bounds_[kind][i]);
    }
    const Eigen::AlignedBox3d box = motion.Box(hull, EventReach(ctx_));
    const PolyhedronTables& tables = *ctx_.tables_B;
    ClearFixed();
    for (int v = 0; v < B.num_vertices(); ++v) {
      const Bound& bound = bounds_[kVertexB][v] = VertexBoundB(v);
      if (!out_B.vertex(v) && box.contains(B.vertex(VertexIndex(v)).p_P) &&
          motion.MayMeet(hull, bound)) {
        AddFixedVertex(v, bound);
      }
    }
    computed_[kVertexB] = true;
    for (int e = 0; e < B.num_edges(); ++e) {
      if (out_B.edge(e) || !box.intersects(tables.edge_boxes[e])) continue;
      const Bound bound = EdgeBoundB(e);
      if (motion.MayMeet(hull, bound)) AddFixedEdge(e, bound);
    }
    for (int f = 0; f < B.num_faces(); ++f) {
      if (out_B.face(f) || !box.intersects(tables.face_boxes[f])) continue;
      const Bound bound = FaceBoundB(f);
      if (motion.MayMeet(hull, bound)) AddFixedFace(f, bound);
    }
    return FinishFixed();
  }
  // Every element of A, listed for a search that pairs all of them.
  struct Ids {
    std::vector<int> vertices, edges, faces;
  };
  const Ids& AllOfA() {
    Ids& all = store_.all_A;
    auto fill = [](std::vector<int>& ids, int n) {
      ids.resize(static_cast<std::size_t>(n));
      for (int i = 0; i < n; ++i) ids[i] = i;
    };
    fill(all.vertices, A.num_vertices());
    fill(all.edges, A.num_edges());
    fill(all.faces, A.num_faces());
    return all;
  }
  // The elements of B among these lists that the context does not exclude, prepared once for
  // the pairs of the search.
  const FixedElements& PrepareB(const std::vector<int>& vertices, const std::vector<int>& edges,
                                const std::vector<int>& faces) {
    ClearFixed();
    for (const int v : vertices) {
      if (!out_B.vertex(v)) AddFixedVertex(v, vertex_B(v));
    }
    for (const int e : edges) {
      if (!out_B.edge(e)) AddFixedEdge(e, edge_B(e));
    }
    for (const int f : faces) {
      if (!out_B.face(f)) AddFixedFace(f, face_B(f));
    }
    return FinishFixed();
  }
  MotionElements(const MotionElements&) = delete;
  MotionElements& operator=(const MotionElements&) = delete;

  // A's vertex v in B.
  const Eigen::Vector3d& q_A(int v) {
    if (!computed_[kQ] && store_.have[kQ].Insert(v)) q_[v] = X_BA_ * A.vertex(VertexIndex(v)).p_P;
    return q_[v];
  }
  const Bound& vertex_A(int v) {
    return Get(kVertexA, v, [&] { return motion_.Point(q_A(v)); });
  }
  const Bound& edge_A(int e) {
    return Get(kEdgeA, e, [&] { return EdgeBoundA(e, LazyQ(), LazyVertexBound()); });
  }
  const Bound& face_A(int f) {
    return Get(kFaceA, f, [&] { return FaceBoundA(f, LazyVertexBound()); });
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
    Ids all_A;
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
  // A's vertices and their bounds through the accessors, computed when first asked for.
  auto LazyQ() {
    return [this](int v) -> const Eigen::Vector3d& { return q_A(v); };
  }
  auto LazyVertexBound() {
    return [this](int v) -> const Bound& { return vertex_A(v); };
  }
  // The bounds of A's edge e and face f from its vertices, q(v), and their bounds, vertex_bound(v).
  template <typename Q, typename VertexBound>
  Bound EdgeBoundA(int e, Q&& q, VertexBound&& vertex_bound) {
    const Edge& edge = A.edge(EdgeIndex(e));
    const int v0 = edge.v0.value(), v1 = edge.v1.value();
    return motion_.Segment(q(v0), q(v1), vertex_bound(v0), vertex_bound(v1));
  }
  template <typename VertexBound>
  Bound FaceBoundA(int f, VertexBound&& vertex_bound) {
    const FacePolygon& poly = ctx_.tables_A->faces[f];
    return motion_.FaceBound(A.face(FaceIndex(f)), vertex_bound, X_BA_ * poly.center_P,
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
  FixedElements& ClearFixed() {
    FixedElements& fixed = store_.fixed_B;
    fixed.vertices.clear();
    fixed.edges.clear();
    fixed.faces.clear();
    return fixed;
  }
  void AddFixedVertex(int v, const Bound& bound) {
    store_.fixed_B.vertices.push_back(
        {v, bound, motion_.FixedVertex(B.vertex(VertexIndex(v)).p_P)});
  }
  void AddFixedEdge(int e, const Bound& bound) {
    const Edge& edge = B.edge(EdgeIndex(e));
    store_.fixed_B.edges.push_back({e, bound, motion_.FixedEdge(edge, B.vertex(edge.v0).p_P)});
  }
  void AddFixedFace(int f, const Bound& bound) {
    store_.fixed_B.faces.push_back({f, bound, motion_.FixedFace(B.face(FaceIndex(f)))});
  }
  // The hull of each kind's bounds.
  const FixedElements& FinishFixed() {
    FixedElements& fixed = store_.fixed_B;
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
  template <typename Compute>
  const Bound& Get(Kind kind, int i, Compute compute) {
    if (computed_[kind] || store_.have[kind].Contains(i)) return bounds_[kind][i];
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
  std::optional<Store> local_;
  Store& store_;
  // The store's arrays (sized by the constructor, not resized while the search runs).
  Eigen::Vector3d* q_ = nullptr;
  std::array<Bound*, kKinds> bounds_{};
  // The kinds whose every entry is computed.
  std::array<bool, kKinds> computed_{};
};

}  // namespace cfplan::sampling_internal
