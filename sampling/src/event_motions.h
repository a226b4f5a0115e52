#pragma once
// The two motions of the contact-event search (contact_events.h): a rotation of A about a fixed
// axis and a translation along a fixed direction. Each motion gives the event equation of an
// element pair, where the pair's elements are at a root of it, bounds of the elements (two
// elements can meet during the motion only when their bounds meet), and collects the roots into
// the event-free interval around 0. The element loops that use them are in contact_events.cc.

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Geometry>

#include "cfplan/core/contact_constraints.h"
#include "cfplan/core/polyhedron.h"
#include "contact_events.h"
#include "sampling_geometry.h"

namespace cfplan::sampling_internal {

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
  void AddRoots(const TrigTerms& f, OnElement&& on_element) {
    const double R2 = f.a * f.a + f.b * f.b;
    const double c_margin = std::abs(f.c) - zero_tol_;
    if (c_margin > 0.0 && c_margin * c_margin > R2) return;  // |c| > R + tol: never zero
    if (BeyondNearest(f, R2)) return;
    const double R = std::sqrt(R2);
    if (R <= zero_tol_ && std::abs(f.c) <= zero_tol_) return;  // identically zero: invariant
    if (R <= 0.0) return;                                      // never zero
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
  // The event-free interval around 0; (-pi, pi) when no event was added.
  Interval Result() const;

 private:
  static constexpr double kNearZeroAngle = 1e-7;
  // Widens the bound of BeyondNearest (rounding of the pseudo-angles of near roots).
  static constexpr double kReachMargin = 1.01;
  // True when f has no root (within tol) nearer to 0 than the nearest events found on both
  // sides, so that its roots cannot tighten the interval: f(t) - f(0) = a (cos t - 1) + b sin t
  // is at most R 2 |sin(t / 2)| in size, and (2 sin(t / 2))^2 = 2 (1 - cos t) is twice the
  // pseudo-angle of t for |t| <= pi. Costs no square root or division.
  bool BeyondNearest(const TrigTerms& f, double R2) const {
    const double reach = std::max(up_, down_);  // pseudo-angle; beyond 2 the bound is void
    if (reach > 2.0) return false;
    const double f0_margin = std::abs(f.a + f.c) - zero_tol_;
    return f0_margin > 0.0 && f0_margin * f0_margin > kReachMargin * 2.0 * reach * R2;
  }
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

// The smallest band holding both.
inline Band Hull(const Band& a, const Band& b) {
  return {std::min(a.h_lo, b.h_lo), std::max(a.h_hi, b.h_hi), std::min(a.rho_lo, b.rho_lo),
          std::max(a.rho_hi, b.rho_hi)};
}

class AxisFrame {
 public:
  AxisFrame(const Eigen::Vector3d& r, const Eigen::Vector3d& c) : r_(r), c_(c) {}
  Band Point(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d x = p - c_;
    const double h = r_.dot(x);
    const double rho = (x - h * r_).norm();
    return {h, h, rho, rho};
  }
  // The band of the segment [p0, p1] from its ends' bands b0 = Point(p0), b1 = Point(p1): the
  // axial extent and largest radius are the ends'; only the smallest radius is computed (when
  // the nearest point is inside).
  Band Segment(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Band& b0,
               const Band& b1) const {
    const Eigen::Vector3d x0 = p0 - c_, d = p1 - p0;
    const Eigen::Vector3d w0 = x0 - b0.h_lo * r_, wd = d - (b1.h_lo - b0.h_lo) * r_;
    const double wd2 = wd.squaredNorm();
    const double t = wd2 > 0.0 ? -w0.dot(wd) / wd2 : 0.0;
    const double rho_lo = t <= 0.0 ? b0.rho_lo
                          : t >= 1.0
                              ? b1.rho_lo
                              : std::min(std::min(b0.rho_lo, b1.rho_lo), (w0 + t * wd).norm());
    return {std::min(b0.h_lo, b1.h_lo), std::max(b0.h_hi, b1.h_hi), rho_lo,
            std::max(b0.rho_hi, b1.rho_hi)};
  }
  Band Sphere(const Eigen::Vector3d& centre, double radius) const {
    const Band b = Point(centre);
    return {b.h_lo - radius, b.h_hi + radius, std::max(0.0, b.rho_lo - radius), b.rho_hi + radius};
  }
  // A box (in the frame of r and c) holding every point within `reach` of the band's region: the
  // cylinder h in [h_lo, h_hi], radius rho_hi, whose extent along a coordinate axis e_i is that
  // of its axis segment widened by rho_hi |e_i - r_i r| = rho_hi sqrt(1 - r_i^2).
  Eigen::AlignedBox3d Box(const Band& b, double reach) const {
    Eigen::AlignedBox3d box;
    for (int i = 0; i < 3; ++i) {
      const double w = b.rho_hi * std::sqrt(std::max(0.0, 1.0 - r_[i] * r_[i])) + reach;
      const double e0 = b.h_lo * r_[i], e1 = b.h_hi * r_[i];
      box.min()[i] = c_[i] + std::min(e0, e1) - w;
      box.max()[i] = c_[i] + std::max(e0, e1) + w;
    }
    return box;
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

// The smallest slab holding both.
inline Slab Hull(const Slab& a, const Slab& b) {
  return {a.lo.cwiseMin(b.lo), a.hi.cwiseMax(b.hi)};
}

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
  // A box (in the frame of v) holding every point within `reach` of the slab's region moved by
  // d v for d in [d_lo, d_hi].
  Eigen::AlignedBox3d Box(const Slab& s, double d_lo, double d_hi, double reach) const {
    const Eigen::Vector3d lo(s.lo.x(), s.lo.y(), s.lo.z() + d_lo);
    const Eigen::Vector3d hi(s.hi.x(), s.hi.y(), s.hi.z() + d_hi);
    const Eigen::Vector3d centre = R_.transpose() * (0.5 * (lo + hi));
    const Eigen::Vector3d half =
        R_.cwiseAbs().transpose() * (0.5 * (hi - lo)) + Eigen::Vector3d::Constant(reach);
    return {centre - half, centre + half};
  }

 private:
  Eigen::Matrix3d R_;
};

// The band of a face from its vertices' bands, vertex_band(v) (axial extent and largest radius
// are attained at vertices) and its bounding sphere's band (a lower bound of the smallest
// radius).
template <typename VertexBand>
Band FaceBand(const Face& face, VertexBand&& vertex_band, const Band& sphere) {
  Band b{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
         sphere.rho_lo, 0.0};
  for (VertexIndex v : face.loops.front()) {
    const Band& vb = vertex_band(v.value());
    b.h_lo = std::min(b.h_lo, vb.h_lo);
    b.h_hi = std::max(b.h_hi, vb.h_hi);
    b.rho_hi = std::max(b.rho_hi, vb.rho_hi);
  }
  return b;
}

// The slab of a face: the box of its outer loop's vertices' slabs, vertex_slab(v).
template <typename VertexSlab>
Slab FaceSlab(const Face& face, VertexSlab&& vertex_slab) {
  Slab s{Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()),
         Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity())};
  for (VertexIndex v : face.loops.front()) {
    const Slab& vs = vertex_slab(v.value());
    s.lo = s.lo.cwiseMin(vs.lo);
    s.hi = s.hi.cwiseMax(vs.hi);
  }
  return s;
}

// The verdict on an event found along the motion: its point lies on both elements (kEvent), lies
// on them but an anchor skips it (kSkipped), or misses one of them (kOff).
enum class Verdict { kOff, kSkipped, kEvent };

// The event equation under a translation by d: k0 + k1 d = 0 (k0 the value at d = 0, in length
// units).
struct Linear {
  double k0 = 0.0, k1 = 0.0;
};

// Collects the event-free translation intervals: every event bounds `strict`; events the anchors
// skip do not bound `anchored` (a superset).
class TranslationAccumulator {
 public:
  // Events are looked for within `range` (lo <= 0 <= hi), which bounds both intervals.
  TranslationAccumulator(const Interval& range, double zero_tol)
      : strict_(range), anchored_(range), zero_tol_(zero_tol) {}
  // The root d of f; `judge(d)` is the verdict on the event at d.
  template <typename Judge>
  void AddRoot(const Linear& f, Judge&& judge) {
    if (std::abs(f.k1) <= 1e-12) return;  // parallel motion: identically zero or never zero
    const double d = -f.k0 / f.k1;
    if (std::abs(f.k0) <= zero_tol_ && std::abs(d) <= 10.0 * zero_tol_) return;  // existing contact
    if (d >= anchored_.hi || d <= anchored_.lo) return;
    const Verdict verdict = judge(d);
    if (verdict == Verdict::kOff) return;
    if (d > 0.0)
      strict_.hi = std::min(strict_.hi, d);
    else
      strict_.lo = std::max(strict_.lo, d);
    if (verdict == Verdict::kSkipped) return;
    if (d > 0.0)
      anchored_.hi = d;
    else
      anchored_.lo = d;
  }
  const Interval& anchored() const { return anchored_; }
  TranslationIntervals Result() const { return {strict_, anchored_}; }

 private:
  Interval strict_, anchored_;
  double zero_tol_;
};

// Rotation of A by t about the axis (unit r through c, in B): each event condition is
// a cos t + b sin t + c = 0, bounded by the elements' bands about the axis.
class RotationMotion {
 public:
  using Param = RootDirection;
  using Bound = Band;
  using Equation = TrigTerms;
  // A's vertex (relative to the centre) and its invariants about the axis, for its pairs.
  using VertexOfA = TrigTerms::Rotating;
  // A's face normal (in B) with its invariants about the axis, and the constant of its pairs'
  // equations.
  struct FaceOfA {
    TrigTerms::Rotating n;
    double k;
  };
  // A's edge: its direction u and the moment (q0 - c) x u, each with its invariants about the axis.
  struct EdgeOfA {
    TrigTerms::Rotating u, m;
  };
  // B's elements with the terms of their pairs' equations that do not depend on A's element:
  // a face's normal n, r . n and n . c - offset; a vertex relative to the centre and r . (p - c);
  // an edge's direction w and s = w x (c - p0), with r . s and r . w.
  struct FaceOfB {
    Eigen::Vector3d n;
    double rn, k;
  };
  struct VertexOfB {
    Eigen::Vector3d p;
    double rp;
  };
  struct EdgeOfB {
    Eigen::Vector3d w, s;
    double rw, rs;
  };

  RotationMotion(const EventContext& ctx, const Eigen::Isometry3d& X_BA, const Eigen::Vector3d& r_B,
                 const Eigen::Vector3d& c_B)
      : ctx_(ctx), X_BA_(X_BA), X_AB_(X_BA.inverse()), r_(r_B.normalized()), c_(c_B),
        axis_(r_, c_B), etol_(ctx.on_element_tol), sin_tol_(std::sin(ctx.pair->tolerances().angle)),
        acc_(ctx.pair->tolerances().length) {}

  Band Point(const Eigen::Vector3d& p) const { return axis_.Point(p); }
  Band Segment(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Band& b0,
               const Band& b1) const {
    return axis_.Segment(p0, p1, b0, b1);
  }
  template <typename VertexBand>
  Band FaceBound(const Face& face, VertexBand&& vertex_band, const Eigen::Vector3d& center_B,
                 double radius) const {
    return FaceBand(face, vertex_band, axis_.Sphere(center_B, radius));
  }
  bool MayMeet(const Band& a, const Band& b) const { return a.Meets(b, etol_); }
  Eigen::AlignedBox3d Box(const Band& b, double reach) const { return axis_.Box(b, reach); }

  VertexOfA MovingVertex(const Eigen::Vector3d& q_B) const { return {q_B - c_, r_}; }
  FaceOfB FixedFace(const Face& face_B) const {
    return {face_B.n_P, r_.dot(face_B.n_P), face_B.n_P.dot(c_) - face_B.offset};
  }
  TrigTerms VertexOnFace(const VertexOfA& q, const FaceOfB& face) const {
    TrigTerms g;
    g.AddDotRotated(face.n, q, face.rn, face.k);
    return g;
  }
  Eigen::Vector3d PointOfA(const Eigen::Vector3d& q_B, const RootDirection& t) const {
    return c_ + t.Rotate(r_, q_B - c_);
  }
  FaceOfA MovingFace(const Face& face, const FacePolygon& poly) const {
    const Eigen::Vector3d n = X_BA_.linear() * face.n_P;
    return {{n, r_}, -n.dot(X_BA_ * poly.p_PF - c_)};
  }
  VertexOfB FixedVertex(const Eigen::Vector3d& p_B) const {
    const Eigen::Vector3d p = p_B - c_;
    return {p, r_.dot(p)};
  }
  TrigTerms FaceOnVertex(const FaceOfA& face, const VertexOfB& p) const {
    TrigTerms g;
    g.AddDotRotated(p.p, face.n, p.rp, face.k);
    return g;
  }
  // Rotating A by t about the axis moves B's point by -t relative to A.
  Eigen::Vector3d PointOfBInA(const Eigen::Vector3d& p_B, const RootDirection& t) const {
    const RootDirection back{t.cos_t, -t.sin_t};
    return X_AB_ * (c_ + back.Rotate(r_, p_B - c_));
  }
  EdgeOfA MovingEdge(const Eigen::Vector3d& q0, const Eigen::Vector3d& q1,
                     double /*length*/) const {
    const Eigen::Vector3d u = (q1 - q0).normalized();
    return {{u, r_}, {(q0 - c_).cross(u), r_}};
  }
  EdgeOfB FixedEdge(const Edge& edge_b, const Eigen::Vector3d& p0) const {
    const Eigen::Vector3d& w = edge_b.direction_P;
    const Eigen::Vector3d s = w.cross(c_ - p0);
    return {w, s, r_.dot(w), r_.dot(s)};
  }
  bool EdgeOnEdge(const EdgeOfA& edge_a, const EdgeOfB& edge_b, TrigTerms* g) const {
    g->AddDotRotated(edge_b.s, edge_a.u, edge_b.rs, 0.0);
    g->AddDotRotated(edge_b.w, edge_a.m, edge_b.rw, 0.0);
    return true;
  }
  // A's pose after the rotation to `t`.
  Eigen::Isometry3d PoseAt(const RootDirection& t) const {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    const Eigen::Matrix3d R = t.Matrix(r_);
    X.linear() = R * X_BA_.linear();
    X.translation() = c_ + R * (X_BA_.translation() - c_);
    return X;
  }
  template <typename Judge>
  void Add(const TrigTerms& g, Judge&& judge) {
    acc_.AddRoots(g, [&](const RootDirection& t) { return judge(t) == Verdict::kEvent; });
  }

  bool InPlane(const Eigen::Vector3d& direction) const {
    return std::abs(r_.dot(direction)) <= sin_tol_;
  }
  // A's vertex x (in B) reaching B's edge [p0, p1]. (A vertex reaching an edge's line at one of
  // the edge's ends, or an edge's end reaching the other part's edge at that edge's own end, is
  // not a crossing: the edges only meet end to end, e.g. a face of A sliding in the floor of a
  // concave corner, along the corner line, past the line's end.)
  void VertexOfAOnEdgeOfB(const Eigen::Vector3d& x_B, const Eigen::Vector3d& p0,
                          const Eigen::Vector3d& p1);
  // B's vertex p reaching A's edge [q0, q1] (in B, turning with A).
  void VertexOfBOnEdgeOfA(const Eigen::Vector3d& p, const Eigen::Vector3d& q0,
                          const Eigen::Vector3d& q1);

  // An e-e-c anchor: its two edges keep crossing at the rotation centre, so their edge-edge
  // condition is identically zero and cannot bound the rotation. The contact changes (and, past
  // it, A's edge enters a face of B at the crossing point or B's edge a face of A) where A's edge
  // becomes coplanar with a face of B at B's edge, or B's edge with a face of A at A's edge.
  void AddCrossingAnchorEvents();
  Interval Result() const { return acc_.Result(); }

 private:
  const EventContext& ctx_;
  const Eigen::Isometry3d X_BA_, X_AB_;
  const Eigen::Vector3d r_, c_;
  const AxisFrame axis_;
  const double etol_, sin_tol_;
  RotationAccumulator acc_;
};

// Translation of A by d along unit v (in B): each event condition is linear in d, bounded by the
// elements' slabs along v.
class TranslationMotion {
 public:
  using Param = double;
  using Bound = Slab;
  using Equation = Linear;
  using VertexOfA = Eigen::Vector3d;
  // A's face with the slope of its pairs' equations, -n . v (in A).
  struct FaceOfA {
    const Face* face;
    double k1;
  };
  struct EdgeOfA {
    Eigen::Vector3d u, q0;  // direction and first end, in B
  };
  // B's face with the slope of its pairs' equations, n . v; B's vertex in A; B's edge's
  // direction and first end.
  struct FaceOfB {
    Eigen::Vector3d n;
    double offset, k1;
  };
  using VertexOfB = Eigen::Vector3d;
  struct EdgeOfB {
    Eigen::Vector3d w, p0;
  };

  TranslationMotion(const EventContext& ctx, const Eigen::Isometry3d& X_BA,
                    const Eigen::Vector3d& v_B, const Interval& range)
      : X_BA_(X_BA), X_AB_(X_BA.inverse()), v_(v_B.normalized()), v_A_(X_AB_.linear() * v_),
        frame_(v_), etol_(ctx.on_element_tol), angle_tol_(ctx.pair->tolerances().angle),
        acc_(range, ctx.pair->tolerances().length) {}

  Slab Point(const Eigen::Vector3d& p) const { return frame_.Point(p); }
  // The slab of the segment [p0, p1] from its ends' slabs: their box.
  Slab Segment(const Eigen::Vector3d& /*p0*/, const Eigen::Vector3d& /*p1*/, const Slab& b0,
               const Slab& b1) const {
    return Hull(b0, b1);
  }
  template <typename VertexSlab>
  Slab FaceBound(const Face& face, VertexSlab&& vertex_slab, const Eigen::Vector3d& /*center_B*/,
                 double /*radius*/) const {
    return FaceSlab(face, vertex_slab);
  }
  // Within the anchored interval found so far (a translation beyond it is not looked at).
  bool MayMeet(const Slab& a, const Slab& b) const {
    return a.Meets(b, acc_.anchored().lo, acc_.anchored().hi, etol_);
  }
  Eigen::AlignedBox3d Box(const Slab& s, double reach) const {
    return frame_.Box(s, acc_.anchored().lo, acc_.anchored().hi, reach);
  }

  VertexOfA MovingVertex(const Eigen::Vector3d& q_B) const { return q_B; }
  FaceOfB FixedFace(const Face& face_B) const {
    return {face_B.n_P, face_B.offset, face_B.n_P.dot(v_)};
  }
  Linear VertexOnFace(const Eigen::Vector3d& q_B, const FaceOfB& face) const {
    return {face.n.dot(q_B) - face.offset, face.k1};
  }
  Eigen::Vector3d PointOfA(const Eigen::Vector3d& q_B, double d) const { return q_B + d * v_; }
  // Moving A by d v moves B's vertex by -d v relative to A.
  FaceOfA MovingFace(const Face& face, const FacePolygon& /*poly*/) const {
    return {&face, -face.n_P.dot(v_A_)};
  }
  VertexOfB FixedVertex(const Eigen::Vector3d& p_B) const { return X_AB_ * p_B; }
  Linear FaceOnVertex(const FaceOfA& face, const Eigen::Vector3d& p_A) const {
    return {face.face->n_P.dot(p_A) - face.face->offset, face.k1};
  }
  Eigen::Vector3d PointOfBInA(const Eigen::Vector3d& p_B, double d) const {
    return X_AB_ * p_B - d * v_A_;
  }
  EdgeOfA MovingEdge(const Eigen::Vector3d& q0, const Eigen::Vector3d& q1, double length) const {
    return {(q1 - q0) / length, q0};
  }
  EdgeOfB FixedEdge(const Edge& edge_b, const Eigen::Vector3d& p0) const {
    return {edge_b.direction_P, p0};
  }
  // False for parallel edges (no isolated event).
  bool EdgeOnEdge(const EdgeOfA& edge_a, const EdgeOfB& edge_b, Linear* f) const {
    const Eigen::Vector3d uw = edge_a.u.cross(edge_b.w);
    if (uw.norm() < angle_tol_) return false;
    const Eigen::Vector3d nuw = uw.normalized();
    *f = {(edge_a.q0 - edge_b.p0).dot(nuw), v_.dot(nuw)};
    return true;
  }
  // A's pose after the translation by d.
  Eigen::Isometry3d PoseAt(double d) const {
    Eigen::Isometry3d X = X_BA_;
    X.translation() += d * v_;
    return X;
  }
  template <typename Judge>
  void Add(const Linear& f, Judge&& judge) {
    acc_.AddRoot(f, judge);
  }

  // Every edge direction: VertexOnEdge tests whether the vertex's path lies in a plane with it.
  bool InPlane(const Eigen::Vector3d& /*direction*/) const { return true; }
  void VertexOfAOnEdgeOfB(const Eigen::Vector3d& x_B, const Eigen::Vector3d& p0,
                          const Eigen::Vector3d& p1) {
    VertexOnEdge(x_B, p0, p1, 1.0);
  }
  // Moving A by d v moves B's vertex by -d v relative to A's edge.
  void VertexOfBOnEdgeOfA(const Eigen::Vector3d& p, const Eigen::Vector3d& q0,
                          const Eigen::Vector3d& q1) {
    VertexOnEdge(p, q0, q1, -1.0);
  }
  TranslationIntervals Result() const { return acc_.Result(); }

 private:
  // The point x, moving by sign d v, reaching the edge [p0, p1] while its path lies in one plane
  // with the edge.
  void VertexOnEdge(const Eigen::Vector3d& x, const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                    double sign);

  const Eigen::Isometry3d X_BA_, X_AB_;
  const Eigen::Vector3d v_, v_A_;
  const SlabFrame frame_;
  const double etol_, angle_tol_;
  TranslationAccumulator acc_;
};

}  // namespace cfplan::sampling_internal
