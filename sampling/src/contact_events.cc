#include "contact_events.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cfplan/core/contact_constraints.h"
#include "cfplan/core/polyhedron.h"
#include "cfplan/core/predicates.h"

namespace cfplan::sampling_internal {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The event equations under a rotation: f(t) = a cos t + b sin t + c (contact_constraints.h).
using Trig = TrigTerms;

// A root of f(t) = a cos t + b sin t + c as the unit vector (cos t, sin t): found, compared and
// applied algebraically; only the two roots that bound the interval are turned into angles.
struct RootDirection {
  double cos_t = 1.0, sin_t = 0.0;
  // Rodrigues: x rotated by t about unit r.
  Eigen::Vector3d Rotate(const Eigen::Vector3d& r, const Eigen::Vector3d& x) const {
    return cos_t * x + sin_t * r.cross(x) + ((1.0 - cos_t) * r.dot(x)) * r;
  }
  // A strictly increasing function of t on (-pi, pi], with values in (-2, 2].
  double PseudoAngle() const { return sin_t >= 0.0 ? 1.0 - cos_t : cos_t - 1.0; }
  // t in (-pi, pi], consistent with PseudoAngle (sin t = -0 counts as >= 0).
  double Angle() const {
    const double t = std::atan2(std::abs(sin_t), cos_t);
    return sin_t >= 0.0 ? t : -t;
  }
  // The rotation by t about unit r.
  Eigen::Matrix3d Matrix(const Eigen::Vector3d& r) const {
    Eigen::Matrix3d K;
    K << 0.0, -r.z(), r.y(), r.z(), 0.0, -r.x(), -r.y(), r.x(), 0.0;
    return cos_t * Eigen::Matrix3d::Identity() + sin_t * K + (1.0 - cos_t) * r * r.transpose();
  }
};

// Collects the event-free interval: the nearest event on each side of 0. Distances from 0 are
// compared as pseudo-angles in (0, 4] (4 for a full turn), increasing with the angle itself.
class RotationAccumulator {
 public:
  explicit RotationAccumulator(double zero_tol) : zero_tol_(zero_tol) {}
  // Roots of f; `on_element(root)` tells whether the event point at the root is on the element.
  template <typename OnElement>
  void AddRoots(const Trig& f, OnElement&& on_element) {
    const double R2 = f.a * f.a + f.b * f.b;
    const double c_margin = std::abs(f.c) - zero_tol_;
    if (c_margin > 0.0 && c_margin * c_margin > R2) return;  // |c| > R + tol: never zero
    const double R = std::sqrt(R2);
    if (R <= zero_tol_ && std::abs(f.c) <= zero_tol_) return;  // identically zero: invariant
    if (R <= 0.0) return;                                        // never zero
    // Roots at phi +- delta, (cos phi, sin phi) = (a, b) / R, cos delta = -c / R.
    const double cos_phi = f.a / R, sin_phi = f.b / R;
    const double cos_delta = std::clamp(-f.c / R, -1.0, 1.0);
    const double sin_delta = std::sqrt(std::max(0.0, 1.0 - cos_delta * cos_delta));
    const bool touching_now = std::abs(f.a + f.c) <= zero_tol_;
    for (double sign : {1.0, -1.0}) {
      RootDirection root;
      root.cos_t = cos_phi * cos_delta - sign * sin_phi * sin_delta;
      root.sin_t = sin_phi * cos_delta + sign * cos_phi * sin_delta;
      // An existing contact at t = 0 (part of the current contact state) is not an event.
      if (touching_now && root.cos_t > 0.0 && std::abs(root.sin_t) < kNearZeroAngle) continue;
      const double p = root.PseudoAngle();
      if (p == 0.0) continue;  // t = 0 bounds neither side
      const double up = p > 0.0 ? p : p + 4.0;
      const double down = p < 0.0 ? -p : 4.0 - p;
      if (up >= up_ && down >= down_) continue;  // cannot tighten: skip the element test
      if (!on_element(root)) continue;
      if (up < up_) {
        up_ = up;
        hi_root_ = root;
      }
      if (down < down_) {
        down_ = down;
        lo_root_ = root;
      }
    }
  }
  Interval Result() const {
    Interval iv;
    if (up_ >= 4.0 && down_ >= 4.0) {
      iv.lo = -kPi;  // no event: the whole circle
      iv.hi = kPi;
      return iv;
    }
    // hi - lo <= 2 pi; the interval may extend past +-pi.
    const double hi = hi_root_.Angle(), lo = lo_root_.Angle();
    iv.hi = up_ >= 4.0 ? 2.0 * kPi : (hi > 0.0 ? hi : hi + 2.0 * kPi);
    iv.lo = down_ >= 4.0 ? -2.0 * kPi : (lo < 0.0 ? lo : lo - 2.0 * kPi);
    return iv;
  }

 private:
  static constexpr double kNearZeroAngle = 1e-7;
  double zero_tol_;
  double up_ = 4.0, down_ = 4.0;  // pseudo-distances of the nearest events above and below 0
  RootDirection hi_root_, lo_root_;
};

// The axial and radial extent of a set of points about an axis (unit r through c): both are
// invariant under rotation about the axis, so two elements can meet during the rotation only
// when their bands overlap.
struct Band {
  double h_lo = 0.0, h_hi = 0.0, rho_lo = 0.0, rho_hi = 0.0;
  bool Meets(const Band& o, double tol) const {
    return h_lo <= o.h_hi + tol && o.h_lo <= h_hi + tol && rho_lo <= o.rho_hi + tol &&
           o.rho_lo <= rho_hi + tol;
  }
};

class AxisFrame {
 public:
  AxisFrame(const Eigen::Vector3d& r, const Eigen::Vector3d& c) : r_(r), c_(c) {}
  Band Point(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d x = p - c_;
    const double h = r_.dot(x);
    const double rho = (x - h * r_).norm();
    return {h, h, rho, rho};
  }
  Band Segment(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1) const {
    const Eigen::Vector3d x0 = p0 - c_, d = p1 - p0;
    const double h0 = r_.dot(x0), hd = r_.dot(d);
    // Radial vector w0 + s wd, s in [0, 1]: |w|^2 is convex in s.
    const Eigen::Vector3d w0 = x0 - h0 * r_, wd = d - hd * r_;
    const double wd2 = wd.squaredNorm();
    const double s = wd2 > 0.0 ? std::clamp(-w0.dot(wd) / wd2, 0.0, 1.0) : 0.0;
    return {std::min(h0, h0 + hd), std::max(h0, h0 + hd), (w0 + s * wd).norm(),
            std::max(w0.norm(), (w0 + wd).norm())};
  }
  Band Sphere(const Eigen::Vector3d& centre, double radius) const {
    const Band b = Point(centre);
    return {b.h_lo - radius, b.h_hi + radius, std::max(0.0, b.rho_lo - radius),
            b.rho_hi + radius};
  }

 private:
  Eigen::Vector3d r_, c_;
};

// The extent of a set of points in an orthonormal frame (e1, e2, v): under a translation along
// v the (e1, e2) extent is invariant and the v extent shifts, so two elements can meet at a
// translation d only when their (e1, e2) extents overlap and the v extents overlap after the
// shift.
struct Slab {
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
  // True when this (moving) slab can meet the fixed slab o for some d in [d_lo, d_hi].
  bool Meets(const Slab& o, double d_lo, double d_hi, double tol) const {
    return lo.x() <= o.hi.x() + tol && o.lo.x() <= hi.x() + tol && lo.y() <= o.hi.y() + tol &&
           o.lo.y() <= hi.y() + tol && lo.z() + d_lo <= o.hi.z() + tol &&
           o.lo.z() <= hi.z() + d_hi + tol;
  }
};

class SlabFrame {
 public:
  explicit SlabFrame(const Eigen::Vector3d& v) {
    const Eigen::Vector3d e1 = v.unitOrthogonal();
    R_.row(0) = e1.transpose();
    R_.row(1) = v.cross(e1).transpose();
    R_.row(2) = v.transpose();
  }
  Slab Point(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d q = R_ * p;
    return {q, q};
  }
  Slab Segment(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1) const {
    const Eigen::Vector3d a = R_ * p0, b = R_ * p1;
    return {a.cwiseMin(b), a.cwiseMax(b)};
  }

 private:
  Eigen::Matrix3d R_;
};

// The band of a face from its vertices' bands (axial extent and largest radius are attained at
// vertices) and its bounding sphere's band (a lower bound of the smallest radius).
Band FaceBand(const Face& face, const std::vector<Band>& vertex_bands, const Band& sphere) {
  Band b{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
         sphere.rho_lo, 0.0};
  for (VertexIndex v : face.loops.front()) {
    const Band& vb = vertex_bands[v.value()];
    b.h_lo = std::min(b.h_lo, vb.h_lo);
    b.h_hi = std::max(b.h_hi, vb.h_hi);
    b.rho_hi = std::max(b.rho_hi, vb.rho_hi);
  }
  return b;
}

// The slab of a face: the box of its outer loop's vertices.
Slab FaceSlab(const Face& face, const std::vector<Slab>& vertex_slabs) {
  Slab s{Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()),
         Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity())};
  for (VertexIndex v : face.loops.front()) {
    s.lo = s.lo.cwiseMin(vertex_slabs[v.value()].lo);
    s.hi = s.hi.cwiseMax(vertex_slabs[v.value()].hi);
  }
  return s;
}

// The elements of one part that the closures exclude (no storage when there are none).
class Exclusions {
 public:
  Exclusions(const std::vector<Closure>& closures, const Polyhedron& P) {
    if (closures.empty()) return;
    vertex_.assign(P.num_vertices(), 0);
    edge_.assign(P.num_edges(), 0);
    face_.assign(P.num_faces(), 0);
    for (const Closure& c : closures) {
      for (int i : c.vertices) vertex_[i] = 1;
      for (int i : c.edges) edge_[i] = 1;
      for (int i : c.faces) face_[i] = 1;
    }
  }
  bool vertex(int i) const { return !vertex_.empty() && vertex_[i]; }
  bool edge(int i) const { return !edge_.empty() && edge_[i]; }
  bool face(int i) const { return !face_.empty() && face_[i]; }

 private:
  std::vector<char> vertex_, edge_, face_;
};



// True when p_P (in P's frame) lies on element e of P, boundary included.
bool PointOnElement(const Polyhedron& P, const PolyhedronTables& T, const ElementRef& e,
                    const Eigen::Vector3d& p_P, double tol) {
  switch (e.kind) {
    case ElementKind::kVertex:
      return (P.vertex(VertexIndex(e.index)).p_P - p_P).norm() <= tol;
    case ElementKind::kEdge: {
      const Edge& edge = P.edge(EdgeIndex(e.index));
      return DistanceToSegment(p_P, P.vertex(edge.v0).p_P, P.vertex(edge.v1).p_P) <= tol;
    }
    case ElementKind::kFace: {
      const Face& face = P.face(FaceIndex(e.index));
      return std::abs(face.n_P.dot(p_P) - face.offset) <= tol && PointInFace(T, e.index, p_P, tol, true);
    }
  }
  return false;
}

// True when face y of P has a convex edge of `closure` that passes through p_P.
bool OnConvexEdgeOf(const Polyhedron& P, const Closure& closure, int y, const Eigen::Vector3d& p_P,
                    double tol) {
  for (int e : closure.edges) {
    const Edge& edge = P.edge(EdgeIndex(e));
    if (!edge.convex || (edge.left.value() != y && edge.right.value() != y)) continue;
    if (DistanceToSegment(p_P, P.vertex(edge.v0).p_P, P.vertex(edge.v1).p_P) <= tol) return true;
  }
  return false;
}

// Event kinds, for the anchor filter.
bool SkipVertexAFaceB(const EventContext& ctx, int va, int fb, const Eigen::Vector3d& q_B) {
  for (const EventContext::Anchor& an : ctx.anchors) {
    if (an.a.kind == ElementKind::kVertex && an.a.index == va) continue;  // the PC's own point
    if (!an.closure_a.HasVertex(va)) continue;
    if (an.b.kind == ElementKind::kFace && an.b.index == fb) continue;
    if (OnConvexEdgeOf(ctx.pair->fixed(), an.closure_b, fb, q_B, ctx.on_element_tol)) return true;
  }
  return false;
}

bool SkipVertexBFaceA(const EventContext& ctx, int vb, int fa, const Eigen::Vector3d& q_A) {
  for (const EventContext::Anchor& an : ctx.anchors) {
    if (an.b.kind == ElementKind::kVertex && an.b.index == vb) continue;
    if (!an.closure_b.HasVertex(vb)) continue;
    if (an.a.kind == ElementKind::kFace && an.a.index == fa) continue;
    if (OnConvexEdgeOf(ctx.pair->moving(), an.closure_a, fa, q_A, ctx.on_element_tol)) return true;
  }
  return false;
}

bool SkipEdgeEdge(const EventContext& ctx, int ea, int eb, const Eigen::Vector3d& q_B,
                  const Eigen::Isometry3d& X_BA) {
  for (const EventContext::Anchor& an : ctx.anchors) {
    if (an.closure_b.HasEdge(eb) && ctx.pair->fixed().edge(EdgeIndex(eb)).convex &&
        an.a.kind != ElementKind::kVertex &&
        PointOnElement(ctx.pair->moving(), *ctx.tables_A, an.a, X_BA.inverse() * q_B,
                       ctx.on_element_tol))
      return true;
    if (an.closure_a.HasEdge(ea) && ctx.pair->moving().edge(EdgeIndex(ea)).convex &&
        an.b.kind != ElementKind::kVertex &&
        PointOnElement(ctx.pair->fixed(), *ctx.tables_B, an.b, q_B, ctx.on_element_tol))
      return true;
  }
  return false;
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
  const Polyhedron& A = ctx.pair->moving();
  const Polyhedron& B = ctx.pair->fixed();
  const double tol = ctx.pair->tolerances().length;
  const double etol = ctx.on_element_tol;
  RotationAccumulator acc(tol);
  const Eigen::Vector3d r = r_B.normalized();
  const AxisFrame axis(r, c_B);

  std::vector<Eigen::Vector3d> qA(A.num_vertices());
  for (int i = 0; i < A.num_vertices(); ++i) qA[i] = X_BA * A.vertex(VertexIndex(i)).p_P;
  // Bands of every element about the axis, and the excluded elements.
  std::vector<Band> band_vA(A.num_vertices()), band_eA(A.num_edges()), band_fA(A.num_faces());
  std::vector<Band> band_vB(B.num_vertices()), band_eB(B.num_edges()), band_fB(B.num_faces());
  for (int i = 0; i < A.num_vertices(); ++i) band_vA[i] = axis.Point(qA[i]);
  for (int i = 0; i < A.num_edges(); ++i) {
    const Edge& e = A.edge(EdgeIndex(i));
    band_eA[i] = axis.Segment(qA[e.v0.value()], qA[e.v1.value()]);
  }
  for (int i = 0; i < A.num_faces(); ++i) {
    const FacePolygon& poly = ctx.tables_A->faces[i];
    band_fA[i] = FaceBand(A.face(FaceIndex(i)), band_vA, axis.Sphere(X_BA * poly.center_P, poly.radius));
  }
  for (int i = 0; i < B.num_vertices(); ++i) band_vB[i] = axis.Point(B.vertex(VertexIndex(i)).p_P);
  for (int i = 0; i < B.num_edges(); ++i) {
    const Edge& e = B.edge(EdgeIndex(i));
    band_eB[i] = axis.Segment(B.vertex(e.v0).p_P, B.vertex(e.v1).p_P);
  }
  for (int i = 0; i < B.num_faces(); ++i) {
    const FacePolygon& poly = ctx.tables_B->faces[i];
    band_fB[i] = FaceBand(B.face(FaceIndex(i)), band_vB, axis.Sphere(poly.center_P, poly.radius));
  }
  const Exclusions out_A(ctx.exclude_A, A);
  const Exclusions out_B(ctx.exclude_B, B);

  // A's pose after the rotation to `root`.
  auto pose_at = [&](const RootDirection& root) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    const Eigen::Matrix3d R = root.Matrix(r);
    X.linear() = R * X_BA.linear();
    X.translation() = c_B + R * (X_BA.translation() - c_B);
    return X;
  };
  const Eigen::Isometry3d X_AB = X_BA.inverse();

  // Vertices of A against faces of B.
  for (int v = 0; v < A.num_vertices(); ++v) {
    if (out_A.vertex(v)) continue;
    const Eigen::Vector3d x = qA[v] - c_B;
    for (int f = 0; f < B.num_faces(); ++f) {
      if (out_B.face(f) || !band_vA[v].Meets(band_fB[f], etol)) continue;
      const Face& face = B.face(FaceIndex(f));
      Trig g;
      g.AddDotRotated(face.n_P, x, r, face.n_P.dot(c_B) - face.offset);
      acc.AddRoots(g, [&](const RootDirection& root) {
        const Eigen::Vector3d q = c_B + root.Rotate(r, x);
        return PointInFace(*ctx.tables_B, f, q, etol, true) && !SkipVertexAFaceB(ctx, v, f, q);
      });
    }
  }
  // Vertices of B against faces of A.
  for (int f = 0; f < A.num_faces(); ++f) {
    if (out_A.face(f)) continue;
    const Face& face = A.face(FaceIndex(f));
    const FacePolygon& poly = ctx.tables_A->faces[f];
    const Eigen::Vector3d nA = X_BA.linear() * face.n_P;
    const Eigen::Vector3d g0 = X_BA * poly.p_PF;
    for (int v = 0; v < B.num_vertices(); ++v) {
      if (out_B.vertex(v) || !band_fA[f].Meets(band_vB[v], etol)) continue;
      const Eigen::Vector3d& p = B.vertex(VertexIndex(v)).p_P;
      Trig g;
      g.AddDotRotated(p - c_B, nA, r, -nA.dot(g0 - c_B));
      acc.AddRoots(g, [&](const RootDirection& root) {
        // Rotating A by t about the axis moves B's vertex by -t relative to A.
        const RootDirection back{root.cos_t, -root.sin_t};
        const Eigen::Vector3d p_A = X_AB * (c_B + back.Rotate(r, p - c_B));
        return PointInFace(*ctx.tables_A, f, p_A, etol, true) && !SkipVertexBFaceA(ctx, v, f, p_A);
      });
    }
  }
  // Edges of A against edges of B.
  for (int ea = 0; ea < A.num_edges(); ++ea) {
    if (out_A.edge(ea)) continue;
    const Edge& edge_a = A.edge(EdgeIndex(ea));
    const Eigen::Vector3d q0 = qA[edge_a.v0.value()];
    const Eigen::Vector3d q1 = qA[edge_a.v1.value()];
    const Eigen::Vector3d u = (q1 - q0).normalized();
    for (int eb = 0; eb < B.num_edges(); ++eb) {
      if (out_B.edge(eb) || !band_eA[ea].Meets(band_eB[eb], etol)) continue;
      const Edge& edge_b = B.edge(EdgeIndex(eb));
      const Eigen::Vector3d& p0 = B.vertex(edge_b.v0).p_P;
      const Eigen::Vector3d& p1 = B.vertex(edge_b.v1).p_P;
      const Eigen::Vector3d& w = edge_b.direction_P;
      Trig g;
      g.AddDotRotated(w.cross(c_B - p0), u, r, 0.0);
      g.AddDotRotated(w, (q0 - c_B).cross(u), r, 0.0);
      acc.AddRoots(g, [&](const RootDirection& root) {
        const Eigen::Vector3d a0 = c_B + root.Rotate(r, q0 - c_B);
        const Eigen::Vector3d a1 = c_B + root.Rotate(r, q1 - c_B);
        Eigen::Vector3d q;
        return SegmentSegmentDistance(a0, a1, p0, p1, &q) <= etol &&
               (ctx.anchors.empty() || !SkipEdgeEdge(ctx, ea, eb, q, pose_at(root)));
      });
    }
  }
  // In-plane crossings of concave edges. A vertex of one part and an edge of the other that lie
  // in one plane perpendicular to the axis stay in it, so their edge-edge and vertex-face
  // conditions are identically zero (or never zero): a face of A turning in the plane of B's
  // face past B's concave boundary edge, which enters B, needs the vertex-on-edge-line events.
  // Crossing a concave edge starts with a vertex of one part reaching it, or with the edge's
  // own end reaching an edge of the other part.
  const double sin_tol = std::sin(ctx.pair->tolerances().angle);
  auto in_plane = [&](const Eigen::Vector3d& direction) {
    return std::abs(r.dot(direction)) <= sin_tol;
  };
  // A's vertex x (in B) reaching B's edge [p0, p1]. (A vertex reaching an edge's line at one of
  // the edge's ends, or an edge's end reaching the other part's edge at that edge's own end, is
  // not a crossing: the edges only meet end to end, e.g. a face of A sliding in the floor of a
  // concave corner, along the corner line, past the line's end.)
  auto vertex_A_on_edge_B = [&](const Eigen::Vector3d& x_B, const Eigen::Vector3d& p0,
                                const Eigen::Vector3d& p1) {
    if (std::abs(r.dot(x_B - p0)) > etol) return;
    const Eigen::Vector3d x = x_B - c_B;
    const Eigen::Vector3d n_e = r.cross((p1 - p0).normalized());
    Trig g;
    g.AddDotRotated(n_e, x, r, n_e.dot(c_B - p0));
    acc.AddRoots(g, [&](const RootDirection& root) {
      return PointInsideSegment(c_B + root.Rotate(r, x), p0, p1, etol);
    });
  };
  // B's vertex p reaching A's edge [q0, q1] (in B, turning with A).
  auto vertex_B_on_edge_A = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& q0,
                                const Eigen::Vector3d& q1) {
    if (std::abs(r.dot(p - q0)) > etol) return;
    const Eigen::Vector3d m = r.cross((q1 - q0).normalized());
    Trig g;
    g.AddDotRotated(p - c_B, m, r, -m.dot(q0 - c_B));
    acc.AddRoots(g, [&](const RootDirection& root) {
      return PointInsideSegment(p, c_B + root.Rotate(r, q0 - c_B), c_B + root.Rotate(r, q1 - c_B),
                                etol);
    });
  };
  for (int eb = 0; eb < B.num_edges(); ++eb) {
    const Edge& edge_b = B.edge(EdgeIndex(eb));
    if (edge_b.convex || out_B.edge(eb) || !in_plane(edge_b.direction_P)) continue;
    const Eigen::Vector3d& p0 = B.vertex(edge_b.v0).p_P;
    const Eigen::Vector3d& p1 = B.vertex(edge_b.v1).p_P;
    for (int v = 0; v < A.num_vertices(); ++v) {
      if (!out_A.vertex(v)) vertex_A_on_edge_B(qA[v], p0, p1);
    }
    for (int ea = 0; ea < A.num_edges(); ++ea) {
      const Edge& edge_a = A.edge(EdgeIndex(ea));
      const Eigen::Vector3d q0 = qA[edge_a.v0.value()], q1 = qA[edge_a.v1.value()];
      if (out_A.edge(ea) || !in_plane(q1 - q0)) continue;
      for (VertexIndex end : {edge_b.v0, edge_b.v1}) {
        if (!out_B.vertex(end.value())) vertex_B_on_edge_A(B.vertex(end).p_P, q0, q1);
      }
    }
  }
  for (int ea = 0; ea < A.num_edges(); ++ea) {
    const Edge& edge_a = A.edge(EdgeIndex(ea));
    const Eigen::Vector3d q0 = qA[edge_a.v0.value()], q1 = qA[edge_a.v1.value()];
    if (edge_a.convex || out_A.edge(ea) || !in_plane(q1 - q0)) continue;
    for (int v = 0; v < B.num_vertices(); ++v) {
      if (!out_B.vertex(v)) vertex_B_on_edge_A(B.vertex(VertexIndex(v)).p_P, q0, q1);
    }
    for (int eb = 0; eb < B.num_edges(); ++eb) {
      const Edge& edge_b = B.edge(EdgeIndex(eb));
      if (out_B.edge(eb) || !in_plane(edge_b.direction_P)) continue;
      for (VertexIndex end : {edge_a.v0, edge_a.v1}) {
        if (!out_A.vertex(end.value())) {
          vertex_A_on_edge_B(qA[end.value()], B.vertex(edge_b.v0).p_P, B.vertex(edge_b.v1).p_P);
        }
      }
    }
  }
  // An e-e-c anchor: its two edges keep crossing at the rotation centre, so their edge-edge
  // condition is identically zero and cannot bound the rotation. The contact changes (and, past
  // it, A's edge enters a face of B at the crossing point or B's edge a face of A) where A's edge
  // becomes coplanar with a face of B at B's edge, or B's edge with a face of A at A's edge.
  for (const EventContext::Anchor& an : ctx.anchors) {
    if (an.a.kind != ElementKind::kEdge || an.b.kind != ElementKind::kEdge) continue;
    const Edge& edge_a = A.edge(EdgeIndex(an.a.index));
    const Edge& edge_b = B.edge(EdgeIndex(an.b.index));
    const Eigen::Vector3d u = X_BA.linear() * edge_a.direction_P;
    // Scaled by the edges' lengths: the conditions as distances, comparable with tol.
    for (FaceIndex fb : {edge_b.left, edge_b.right}) {
      Trig g;
      g.AddDotRotated(edge_a.length * B.face(fb).n_P, u, r, 0.0);
      acc.AddRoots(g, [](const RootDirection&) { return true; });
    }
    for (FaceIndex fa : {edge_a.left, edge_a.right}) {
      Trig g;
      g.AddDotRotated(edge_b.length * edge_b.direction_P, X_BA.linear() * A.face(fa).n_P, r, 0.0);
      acc.AddRoots(g, [](const RootDirection&) { return true; });
    }
  }
  return acc.Result();
}

Interval FreeTranslationInterval(const EventContext& ctx, const Eigen::Isometry3d& X_BA,
                                 const Eigen::Vector3d& v_B, double limit) {
  return FreeTranslationIntervals(ctx, X_BA, v_B, limit).anchored;
}

TranslationIntervals FreeTranslationIntervals(const EventContext& ctx, const Eigen::Isometry3d& X_BA,
                                              const Eigen::Vector3d& v_B, double limit) {
  const Polyhedron& A = ctx.pair->moving();
  const Polyhedron& B = ctx.pair->fixed();
  const double tol = ctx.pair->tolerances().length;
  const double etol = ctx.on_element_tol;
  const Eigen::Vector3d v = v_B.normalized();
  // Every event bounds [lo, hi]; events the anchors skip do not bound [alo, ahi] (a superset).
  double lo = -limit, hi = limit, alo = -limit, ahi = limit;
  enum Verdict { kOff, kSkipped, kEvent };
  // Adds the root d of k0 + k1 d = 0 (k0 the value at d = 0, in length units).
  auto add = [&](double k0, double k1, auto&& on_element) {
    if (std::abs(k1) <= 1e-12) return;  // parallel motion: identically zero or never zero
    const double d = -k0 / k1;
    if (std::abs(k0) <= tol && std::abs(d) <= 10.0 * tol) return;  // existing contact
    if (d >= ahi || d <= alo) return;
    const Verdict verdict = on_element(d);
    if (verdict == kOff) return;
    if (d > 0.0) hi = std::min(hi, d); else lo = std::max(lo, d);
    if (verdict == kSkipped) return;
    if (d > 0.0) ahi = d; else alo = d;
  };
  std::vector<Eigen::Vector3d> qA(A.num_vertices());
  for (int i = 0; i < A.num_vertices(); ++i) qA[i] = X_BA * A.vertex(VertexIndex(i)).p_P;
  // Slabs of every element along v, and the excluded elements.
  const SlabFrame frame(v);
  std::vector<Slab> slab_vA(A.num_vertices()), slab_eA(A.num_edges()), slab_fA(A.num_faces());
  std::vector<Slab> slab_vB(B.num_vertices()), slab_eB(B.num_edges()), slab_fB(B.num_faces());
  for (int i = 0; i < A.num_vertices(); ++i) slab_vA[i] = frame.Point(qA[i]);
  for (int i = 0; i < A.num_edges(); ++i) {
    const Edge& e = A.edge(EdgeIndex(i));
    slab_eA[i] = frame.Segment(qA[e.v0.value()], qA[e.v1.value()]);
  }
  for (int i = 0; i < A.num_faces(); ++i) slab_fA[i] = FaceSlab(A.face(FaceIndex(i)), slab_vA);
  for (int i = 0; i < B.num_vertices(); ++i) slab_vB[i] = frame.Point(B.vertex(VertexIndex(i)).p_P);
  for (int i = 0; i < B.num_edges(); ++i) {
    const Edge& e = B.edge(EdgeIndex(i));
    slab_eB[i] = frame.Segment(B.vertex(e.v0).p_P, B.vertex(e.v1).p_P);
  }
  for (int i = 0; i < B.num_faces(); ++i) slab_fB[i] = FaceSlab(B.face(FaceIndex(i)), slab_vB);
  const Exclusions out_A(ctx.exclude_A, A);
  const Exclusions out_B(ctx.exclude_B, B);

  for (int vi = 0; vi < A.num_vertices(); ++vi) {
    if (out_A.vertex(vi)) continue;
    for (int f = 0; f < B.num_faces(); ++f) {
      if (out_B.face(f) || !slab_vA[vi].Meets(slab_fB[f], alo, ahi, etol)) continue;
      const Face& face = B.face(FaceIndex(f));
      add(face.n_P.dot(qA[vi]) - face.offset, face.n_P.dot(v), [&](double d) {
        const Eigen::Vector3d q = qA[vi] + d * v;
        if (!PointInFace(*ctx.tables_B, f, q, etol, true)) return kOff;
        return SkipVertexAFaceB(ctx, vi, f, q) ? kSkipped : kEvent;
      });
    }
  }
  const Eigen::Isometry3d X_AB = X_BA.inverse();
  const Eigen::Vector3d v_A = X_AB.linear() * v;
  for (int f = 0; f < A.num_faces(); ++f) {
    if (out_A.face(f)) continue;
    const Face& face = A.face(FaceIndex(f));
    for (int vi = 0; vi < B.num_vertices(); ++vi) {
      if (out_B.vertex(vi) || !slab_fA[f].Meets(slab_vB[vi], alo, ahi, etol)) continue;
      const Eigen::Vector3d p_A = X_AB * B.vertex(VertexIndex(vi)).p_P;
      // Moving A by d v moves B's vertex by -d v relative to A.
      add(face.n_P.dot(p_A) - face.offset, -face.n_P.dot(v_A), [&](double d) {
        const Eigen::Vector3d q_A = p_A - d * v_A;
        if (!PointInFace(*ctx.tables_A, f, q_A, etol, true)) return kOff;
        return SkipVertexBFaceA(ctx, vi, f, q_A) ? kSkipped : kEvent;
      });
    }
  }
  for (int ea = 0; ea < A.num_edges(); ++ea) {
    if (out_A.edge(ea)) continue;
    const Edge& edge_a = A.edge(EdgeIndex(ea));
    const Eigen::Vector3d& q0 = qA[edge_a.v0.value()];
    const Eigen::Vector3d& q1 = qA[edge_a.v1.value()];
    const Eigen::Vector3d u = (q1 - q0) / edge_a.length;
    for (int eb = 0; eb < B.num_edges(); ++eb) {
      if (out_B.edge(eb) || !slab_eA[ea].Meets(slab_eB[eb], alo, ahi, etol)) continue;
      const Edge& edge_b = B.edge(EdgeIndex(eb));
      const Eigen::Vector3d& p0 = B.vertex(edge_b.v0).p_P;
      const Eigen::Vector3d& p1 = B.vertex(edge_b.v1).p_P;
      const Eigen::Vector3d uw = u.cross(edge_b.direction_P);
      if (uw.norm() < ctx.pair->tolerances().angle) continue;  // parallel edges
      const Eigen::Vector3d nuw = uw.normalized();
      add((q0 - p0).dot(nuw), v.dot(nuw), [&](double d) {
        Eigen::Vector3d q;
        if (SegmentSegmentDistance(q0 + d * v, q1 + d * v, p0, p1, &q) > etol) return kOff;
        if (ctx.anchors.empty()) return kEvent;
        Eigen::Isometry3d X = X_BA;
        X.translation() += d * v;
        return SkipEdgeEdge(ctx, ea, eb, q, X) ? kSkipped : kEvent;
      });
    }
  }
  // In-plane crossings of concave edges (see FreeRotationInterval): a vertex whose path lies in
  // one plane with an edge of the other part reaching it.
  auto vertex_on_edge = [&](const Eigen::Vector3d& x, const Eigen::Vector3d& p0,
                            const Eigen::Vector3d& p1, double sign) {
    const Eigen::Vector3d w = (p1 - p0).normalized();
    const Eigen::Vector3d plane = v.cross(w);
    if (plane.norm() < ctx.pair->tolerances().angle) return;
    const Eigen::Vector3d n_plane = plane.normalized();
    if (std::abs(n_plane.dot(x - p0)) > etol) return;
    const Eigen::Vector3d n_e = n_plane.cross(w);
    add(n_e.dot(x - p0), sign * n_e.dot(v), [&](double d) {
      return PointInsideSegment(x + sign * d * v, p0, p1, etol) ? kEvent : kOff;
    });
  };
  for (int eb = 0; eb < B.num_edges(); ++eb) {
    const Edge& edge_b = B.edge(EdgeIndex(eb));
    if (edge_b.convex || out_B.edge(eb)) continue;
    const Eigen::Vector3d& p0 = B.vertex(edge_b.v0).p_P;
    const Eigen::Vector3d& p1 = B.vertex(edge_b.v1).p_P;
    for (int vi = 0; vi < A.num_vertices(); ++vi) {
      if (!out_A.vertex(vi)) vertex_on_edge(qA[vi], p0, p1, 1.0);
    }
    for (int ea = 0; ea < A.num_edges(); ++ea) {
      const Edge& edge_a = A.edge(EdgeIndex(ea));
      if (out_A.edge(ea)) continue;
      for (VertexIndex end : {edge_b.v0, edge_b.v1}) {
        // Moving A by d v moves B's vertex by -d v relative to A's edge.
        if (!out_B.vertex(end.value())) {
          vertex_on_edge(B.vertex(end).p_P, qA[edge_a.v0.value()], qA[edge_a.v1.value()], -1.0);
        }
      }
    }
  }
  for (int ea = 0; ea < A.num_edges(); ++ea) {
    const Edge& edge_a = A.edge(EdgeIndex(ea));
    if (edge_a.convex || out_A.edge(ea)) continue;
    const Eigen::Vector3d& q0 = qA[edge_a.v0.value()];
    const Eigen::Vector3d& q1 = qA[edge_a.v1.value()];
    for (int vi = 0; vi < B.num_vertices(); ++vi) {
      if (!out_B.vertex(vi)) vertex_on_edge(B.vertex(VertexIndex(vi)).p_P, q0, q1, -1.0);
    }
    for (int eb = 0; eb < B.num_edges(); ++eb) {
      const Edge& edge_b = B.edge(EdgeIndex(eb));
      if (out_B.edge(eb)) continue;
      for (VertexIndex end : {edge_a.v0, edge_a.v1}) {
        if (!out_A.vertex(end.value())) {
          vertex_on_edge(qA[end.value()], B.vertex(edge_b.v0).p_P, B.vertex(edge_b.v1).p_P, 1.0);
        }
      }
    }
  }
  TranslationIntervals result;
  result.strict = {lo, hi};
  result.anchored = {alo, ahi};
  return result;
}

}  // namespace cfplan::sampling_internal
