#include "paper_sampler.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <Eigen/SVD>

#include "cfplan/core/constants.h"
#include "cfplan/core/contact_constraints.h"
#include "cfplan/core/error.h"
#include "cfplan/core/polyhedron.h"
#include "cfplan/core/projection.h"
#include "cfplan/sampling/sampling_tolerances.h"

namespace cfplan::sampling_internal {
namespace {

// A unit vector orthogonal to unit n.
Eigen::Vector3d AnyOrthogonal(const Eigen::Vector3d& n) {
  const Eigen::Vector3d t =
      std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return n.cross(t).normalized();
}

// A random unit vector orthogonal to unit n (uniform angle in the plane).
Eigen::Vector3d RandomOrthogonal(const Eigen::Vector3d& n, RandomGenerator& rng) {
  const Eigen::Vector3d e1 = AnyOrthogonal(n);
  const Eigen::Vector3d e2 = n.cross(e1);
  const double phi = rng.Uniform(-kPi, kPi);
  return std::cos(phi) * e1 + std::sin(phi) * e2;
}

double UniformIn(const Interval& iv, RandomGenerator& rng) {
  return iv.length() > 0.0 ? rng.Uniform(iv.lo, iv.hi) : 0.0;
}

int RotationalDofs(const PrincipalContact& pc) {
  switch (pc.contact_class()) {
    case ContactClass::kPlane: return 1;
    case ContactClass::kLine: return 2;
    case ContactClass::kPoint: return 3;
  }
  return 0;
}

void RecordHybrid(SampleStats& stats, SampleStrategy strategy, int iterations) {
  if (strategy == SampleStrategy::kConverge) {
    stats.convergent_iterations_total += iterations;
    stats.convergent_iterations_max = std::max(stats.convergent_iterations_max, iterations);
  } else {
    stats.resamplings_total += iterations;
    stats.resamplings_max = std::max(stats.resamplings_max, iterations);
  }
}

// The Hybrid Method's loop over one variable: `draw` samples a value, `pose` maps it to a
// candidate (nullopt: none for this value); an invalid candidate is redrawn (resampling) or its
// value scaled by k towards the previous sample (convergent iteration).
template <typename Draw, typename Pose>
std::optional<Candidate> HybridLoop(SamplerState& s, SampleStrategy strategy, Draw&& draw,
                                    Pose&& pose) {
  double value = draw();
  for (int it = 0; it < s.request.max_hybrid_iterations; ++it) {
    const std::optional<Eigen::Isometry3d> Y = pose(value);
    if (Y && s.IsValid(*Y)) {
      RecordHybrid(s.stats, strategy, it);
      return Candidate{*Y, true};
    }
    value = strategy == SampleStrategy::kResample ? draw() : value * s.request.k;
  }
  RecordHybrid(s.stats, strategy, s.request.max_hybrid_iterations);
  return std::nullopt;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Single PC (§3.1)

Eigen::Isometry3d Trans1PC(SamplerState& s, const Eigen::Isometry3d& X_BA,
                           const PrincipalContact& pc, Eigen::Vector3d* p_meet_B) {
  const Eigen::Vector3d p1_A = RandomPointOnElement(s.pair.moving(), s.tables_A, pc.a, s.rng);
  const Eigen::Vector3d p2_B = RandomPointOnElement(s.pair.fixed(), s.tables_B, pc.b, s.rng);
  *p_meet_B = p2_B;
  return Translated(X_BA, p2_B - X_BA * p1_A);
}

namespace {

// An extended element's centre and radius in its polyhedron's frame: a face's bounding sphere,
// an edge's midpoint and half length.
std::pair<Eigen::Vector3d, double> CentreAndRadius(const Polyhedron& P,
                                                   const PolyhedronTables& tables,
                                                   const ElementRef& e) {
  if (e.kind == ElementKind::kFace) {
    const FacePolygon& face = tables.faces[e.face()];
    return {face.center_P, face.radius};
  }
  const Edge& edge = P.edge(e.edge());
  const Eigen::Vector3d p0 = P.vertex(edge.v0).p_P, p1 = P.vertex(edge.v1).p_P;
  return {0.5 * (p0 + p1), 0.5 * (p1 - p0).norm()};
}

// A point uniform in face `f`'s bounding box widened by `margin`, in the face's plane (in P).
Eigen::Vector3d UniformInWidenedBox(const FacePolygon& face, double margin, RandomGenerator& rng) {
  const Eigen::Vector2d lo = face.box_F.min().array() - margin;
  const Eigen::Vector2d hi = face.box_F.max().array() + margin;
  const Eigen::Vector3d q_F(rng.Uniform(lo.x(), hi.x()), rng.Uniform(lo.y(), hi.y()), 0.0);
  return face.R_PF * q_F + face.p_PF;
}

}  // namespace

bool MeasureMatters(const PrincipalContact& pc) {
  const ContactType t = pc.type();
  return t == ContactType::kFaceFace || t == ContactType::kEdgeFace || t == ContactType::kFaceEdge;
}

Eigen::Isometry3d UniformTrans1PC(SamplerState& s, const Eigen::Isometry3d& X_BA,
                                  const PrincipalContact& pc) {
  Eigen::Vector3d d_B;
  if (pc.b.kind == ElementKind::kFace) {  // f-f, e-f: B's face is the base, A's element moves
    const auto [c_A, r_A] = CentreAndRadius(s.pair.moving(), s.tables_A, pc.a);
    const Eigen::Vector3d q_B = UniformInWidenedBox(s.tables_B.faces[pc.b.face()], r_A, s.rng);
    d_B = q_B - X_BA * c_A;
  } else {  // f-e: A's face is the base, B's edge is met at a point of A's widened face box
    const auto [c_B, r_B] = CentreAndRadius(s.pair.fixed(), s.tables_B, pc.b);
    const Eigen::Vector3d q_A = UniformInWidenedBox(s.tables_A.faces[pc.a.face()], r_B, s.rng);
    d_B = c_B - X_BA * q_A;
  }
  const Eigen::Vector3d n = ContactNormal(s.pair, pc, X_BA);
  return Translated(X_BA, d_B - n.dot(d_B) * n);  // stay in the contact plane
}

Eigen::Vector3d GetAxis(SamplerState& s, const Eigen::Isometry3d& X_BA, int l,
                        const PrincipalContact& pc, const Eigen::Vector3d& previous_axis_B) {
  const Eigen::Vector3d n = ContactNormal(s.pair, pc, X_BA);
  if (l == 1) return n;
  if (l == 2) {
    switch (pc.type()) {
      case ContactType::kEdgeFace:
        return X_BA.linear() * s.pair.moving().edge(pc.a.edge()).direction_P;
      case ContactType::kFaceEdge: return s.pair.fixed().edge(pc.b.edge()).direction_P;
      default: return RandomOrthogonal(n, s.rng);
    }
  }
  return n.cross(previous_axis_B).normalized();
}

Interval FindAngleRange(const EventContext& events, const Eigen::Isometry3d& X_BA,
                        const Eigen::Vector3d& r_B, const Eigen::Vector3d& c_B) {
  return FreeRotationInterval(events, X_BA, r_B, c_B);
}

Eigen::Isometry3d Rotate1PC(SamplerState& s, const Eigen::Isometry3d& X_BA,
                            const PrincipalContact& pc, const Eigen::Vector3d& p_contact_B) {
  Eigen::Isometry3d C = X_BA;
  Eigen::Vector3d axis2 = Eigen::Vector3d::Zero();
  const int d = RotationalDofs(pc);
  // The PC holds throughout: rotation about a point of it.
  const EventContext& events = s.Events(&pc);
  for (int l = 1; l <= d; ++l) {
    const Eigen::Vector3d r = GetAxis(s, C, l, pc, axis2);
    if (l == 2) axis2 = r;
    const Interval iv = FindAngleRange(events, C, r, p_contact_B);
    C = RotateAbout(C, r, p_contact_B, UniformIn(iv, s.rng));
  }
  return Orthonormalized(C);
}

std::optional<Candidate> RandomSample1PC(SamplerState& s, const Eigen::Isometry3d& X_seed,
                                         const PrincipalContact& pc) {
  if (s.last_rejected) {
    // Local translation within FindTransRange along a random direction of the contact plane,
    // then rotation about a point of the contact region.
    const Eigen::Vector3d v = RandomOrthogonal(ContactNormal(s.pair, pc, X_seed), s.rng);
    const Interval iv = FindTransRange(s.events, X_seed, v, s.limit);
    const Eigen::Isometry3d C = Translated(X_seed, UniformIn(iv, s.rng) * v);
    const PcGeometry g = s.Geometry(pc, C);
    return Candidate{Rotate1PC(s, C, pc, g.p_B), false, g.witness_found};
  }
  Eigen::Vector3d p;
  Eigen::Isometry3d C;
  if (s.request.measure == SampleMeasure::kConfiguration && MeasureMatters(pc)) {
    C = UniformTrans1PC(s, X_seed, pc);
    const PcGeometry g = s.Geometry(pc, C);
    if (!g.witness_found) return std::nullopt;  // the elements do not meet there: draw again
    p = g.p_B;
  } else {
    C = Trans1PC(s, X_seed, pc, &p);
  }
  // The jump is valid by construction when the straight translation to it meets no contact
  // event (only worth computing when unchecked direct samples are asked for). Otherwise the
  // jump itself is judged before any rotation is computed; a valid one makes the rotated
  // candidate valid by construction again.
  bool by_construction = false;
  if (!s.request.verify_direct && !s.request.globally_valid) {
    const Eigen::Vector3d delta = C.translation() - X_seed.translation();
    const double length = delta.norm();
    // The end point is in the PC's region (p1 = p2). Only the events on the way are looked for:
    // the search within [0, just over length] (at most s.limit) finds the same first one as
    // within [-s.limit, s.limit], at the cost of the pairs that can meet on the way.
    const Interval way{0.0, std::min(s.limit, std::nextafter(length, s.limit + length))};
    by_construction =
        length <= s.pair.tolerances().length ||
        length <
            FreeTranslationIntervalsWithin(s.Events(&pc), X_seed, delta / length, way).anchored.hi;
    if (!by_construction) {
      if (!s.IsValid(C)) return std::nullopt;
      by_construction = true;
    }
  }
  return Candidate{Rotate1PC(s, C, pc, p), false, by_construction};
}

// ---------------------------------------------------------------------------------------------
// Two PCs (§3.2)

TwoPcKind ClassifyTwoPc(SamplerState& s, const Eigen::Isometry3d& X_BA, const PrincipalContact& pc1,
                        const PrincipalContact& pc2) {
  const ContactClass c1 = pc1.contact_class(), c2 = pc2.contact_class();
  const Eigen::Vector3d n1 = ContactNormal(s.pair, pc1, X_BA);
  const Eigen::Vector3d n2 = ContactNormal(s.pair, pc2, X_BA);
  const bool parallel = n1.cross(n2).norm() < kParallelContactPlaneSine;
  auto count = [&](ContactClass c) { return (c1 == c ? 1 : 0) + (c2 == c ? 1 : 0); };
  const int points = count(ContactClass::kPoint);
  const int lines = count(ContactClass::kLine);
  const int planes = count(ContactClass::kPlane);
  const double tol = s.events.on_element_tol;
  if (parallel) {
    if (points == 2) return TwoPcKind::kParallelTwoPoints;
    if (planes == 0) {
      const PcGeometry g1 = s.Geometry(pc1, X_BA);
      const PcGeometry g2 = s.Geometry(pc2, X_BA);
      auto dist_to_line = [](const Eigen::Vector3d& p, const PcGeometry& g) {
        const Eigen::Vector3d d = p - g.p_B;
        return (d - g.line_B * g.line_B.dot(d)).norm();
      };
      if (lines == 1) {
        const PcGeometry& line = g1.has_line ? g1 : g2;
        const PcGeometry& point = g1.has_line ? g2 : g1;
        if (dist_to_line(point.p_B, line) < tol) return TwoPcKind::kParallelCollinear;
      } else if (lines == 2 && g1.line_B.cross(g2.line_B).norm() < kParallelContactPlaneSine &&
                 dist_to_line(g2.p_B, g1) < tol) {
        return TwoPcKind::kParallelCollinear;
      }
    }
    return TwoPcKind::kParallelOther;
  }
  if (planes == 2) return TwoPcKind::kTwoPlanes;
  if (planes == 1 && lines == 1) return TwoPcKind::kLinePlane;
  if (planes == 1) return TwoPcKind::kPointPlane;
  if (lines == 2) {
    const PcGeometry g1 = s.Geometry(pc1, X_BA);
    const PcGeometry g2 = s.Geometry(pc2, X_BA);
    return g1.line_B.cross(g2.line_B).norm() < kParallelContactPlaneSine
               ? TwoPcKind::kTwoParallelLines
               : TwoPcKind::kTwoNonParallelLines;
  }
  if (lines == 1) return TwoPcKind::kPointLine;
  return TwoPcKind::kTwoPoints;
}

namespace {

bool IsParallelKind(TwoPcKind kind) {
  return kind == TwoPcKind::kParallelTwoPoints || kind == TwoPcKind::kParallelCollinear ||
         kind == TwoPcKind::kParallelOther;
}

// The rotation axes (l = 1, 2, 3) of the paper's Table 1 for a kind.
std::vector<int> AxesOf(TwoPcKind kind) {
  switch (kind) {
    case TwoPcKind::kParallelTwoPoints:
    case TwoPcKind::kParallelCollinear: return {1, 3};
    case TwoPcKind::kParallelOther:
    case TwoPcKind::kPointPlane: return {1};
    case TwoPcKind::kTwoParallelLines: return {2};
    case TwoPcKind::kPointLine: return {1, 2};
    case TwoPcKind::kTwoPoints: return {1, 2, 3};
    default: return {};
  }
}

}  // namespace

Interval FindTransRange(const EventContext& events, const Eigen::Isometry3d& X_BA,
                        const Eigen::Vector3d& v_B, double limit) {
  return FreeTranslationIntervals(events, X_BA, v_B, limit).anchored;
}

namespace {

// Translations d along unit v_B for which the elements of a PC (anchor: its elements and their
// closures) still overlap along v_B (their extents along v_B intersect): a necessary condition for
// the PC's region to be non-empty.
Interval OverlapAlong(const SamplerState& s, const Eigen::Isometry3d& X_BA,
                      const Eigen::Vector3d& v_B, const EventContext::Anchor& pc) {
  auto extent = [&](const Polyhedron& P, const Closure& closure, const Eigen::Isometry3d& X) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (int v : closure.vertices) {
      const double x = v_B.dot(X * P.vertex(VertexIndex(v)).p_P);
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
    return std::pair{lo, hi};
  };
  const auto [a_lo, a_hi] = extent(s.pair.moving(), pc.closure_a, X_BA);
  const auto [b_lo, b_hi] = extent(s.pair.fixed(), pc.closure_b, Eigen::Isometry3d::Identity());
  const double tol = s.pair.tolerances().length;
  return {b_lo - a_hi - tol, b_hi - a_lo + tol};
}

}  // namespace

Candidate Trans2PC(SamplerState& s, const Eigen::Isometry3d& X_BA, const Eigen::Vector3d& v_B,
                   const PrincipalContact& pc1, const PrincipalContact& pc2) {
  // The paper's range (`strict`): no contact event at all, valid by construction. Beyond the
  // paper (`loose`): the range that ignores the PCs' regions sliding over a convex rim of their
  // elements (an event of measure zero: the region is cut, not left, e.g. a contact edge
  // overhanging the end of a face), within the translations that keep both PCs' elements
  // overlapping. Drawn uniformly; a value outside the paper's range is checked by
  // identification and redrawn when invalid, so the samples are uniform over the valid part.
  const EventContext& anchored = s.Events(&pc1, &pc2);
  const TranslationIntervals ranges = FreeTranslationIntervals(anchored, X_BA, v_B, s.limit);
  const Interval strict = ranges.strict;
  Interval loose = ranges.anchored;
  for (const EventContext::Anchor& pc : anchored.anchors) {
    const Interval overlap = OverlapAlong(s, X_BA, v_B, pc);
    loose.lo = std::max(loose.lo, overlap.lo);
    loose.hi = std::min(loose.hi, overlap.hi);
  }
  loose.lo = std::min(loose.lo, strict.lo);
  loose.hi = std::max(loose.hi, strict.hi);
  if (loose.length() > strict.length()) {
    for (int it = 0; it < s.request.max_hybrid_iterations; ++it) {
      const double d = UniformIn(loose, s.rng);
      const Eigen::Isometry3d Y = Translated(X_BA, d * v_B);
      if (d >= strict.lo && d <= strict.hi) return Candidate{Y, false, true};
      if (s.IsValid(Y)) return Candidate{Y, true, false};
    }
  }
  return Candidate{Translated(X_BA, UniformIn(strict, s.rng) * v_B), false, true};
}

YStep PrepareYStep(SamplerState& s, const Eigen::Isometry3d& X, const PrincipalContact& pc1,
                   const PrincipalContact& pc2) {
  // Combined translation d along v (on CP1, perpendicular to CL) and a guarded rotation about
  // the contact line of PC1 (or the line through PC1's point parallel to CL).
  const Eigen::Vector3d n1 = ContactNormal(s.pair, pc1, X);
  const Eigen::Vector3d cl = n1.cross(ContactNormal(s.pair, pc2, X)).normalized();
  const PcGeometry g1 = s.Geometry(pc1, X);
  YStep y;
  y.motion = MakeGuardedRestoration(s.pair, pc2, X, n1.cross(cl).normalized(),
                                    g1.has_line ? g1.line_B.normalized() : cl, g1.p_B);
  // d keeps PC1 (the paper's Direct Calculation with PC1 only) and lets the guarded rotation
  // restore PC2 (computed directly, RestorableTranslations).
  const Interval iv = FindTransRange(s.Events(nullptr, nullptr, &pc2), X, y.motion.v_B, s.limit);
  y.restorable = RestorableTranslations(y.motion, iv);
  return y;
}

std::optional<Candidate> Rotate1Dof(SamplerState& s, int l, const Candidate& C,
                                    const PrincipalContact& pc1, const PrincipalContact& pc2) {
  const Eigen::Isometry3d& X = C.X_BA;
  const SampleStrategy strategy = s.request.strategy;
  const Eigen::Vector3d n1 = ContactNormal(s.pair, pc1, X);
  if (l == 1) {
    // X: along the normal of CP1 through a point of PC2.
    const PcGeometry g2 = s.Geometry(pc2, X);
    // PC2 holds throughout: the axis passes through it.
    const EventContext& events = s.Events(&pc2);
    if (strategy == SampleStrategy::kDirect) {
      const Interval iv = FindAngleRange(events, X, n1, g2.p_B);
      return Candidate{Orthonormalized(RotateAbout(X, n1, g2.p_B, UniformIn(iv, s.rng))), false,
                       (C.validated || C.by_construction) && g2.witness_found};
    }
    // Hybrid: the range keeps PC2 and creates no contact except with PC1's element of B; PC1
    // (anchored: its region may slide over a convex rim of its face, or vanish) is checked
    // afterwards. Excluding PC1's element of A as well would let A's other elements of PC1 (the
    // vertices of a face or edge on CP1) swing into PC2's face or elsewhere into B unseen.
    const EventContext& pc2_only = s.Events(&pc1, &pc2, nullptr, &pc1);
    const Interval iv = FindAngleRange(pc2_only, X, n1, g2.p_B);
    return HybridLoop(
        s, strategy, [&] { return UniformIn(iv, s.rng); },
        [&](double theta) -> std::optional<Eigen::Isometry3d> {
          return Orthonormalized(RotateAbout(X, n1, g2.p_B, theta));
        });
  }
  if (l == 2) {
    // Y: drawn from the translations whose result can be valid (ValidRestorations); the rest
    // is checked.
    const YStep y = PrepareYStep(s, X, pc1, pc2);
    const std::vector<Segment> drawn = ValidRestorations(y.motion, pc1, s.tables_B, y.restorable);
    const SampleStrategy hybrid = strategy == SampleStrategy::kConverge ? SampleStrategy::kConverge
                                                                        : SampleStrategy::kResample;
    return HybridLoop(
        s, hybrid, [&] { return UniformInUnion(drawn, s.rng); },
        [&](double d) { return y.motion.Pose(d); });
  }
  // Z: through the two contact points, or along the common contact line (Direct Calculation).
  const PcGeometry g1 = s.Geometry(pc1, X);
  const PcGeometry g2 = s.Geometry(pc2, X);
  Eigen::Vector3d r, c;
  if (g1.has_line || g2.has_line) {
    const PcGeometry& line = g1.has_line ? g1 : g2;
    r = line.line_B.normalized();
    c = line.p_B;
  } else {
    r = g2.p_B - g1.p_B;
    if (r.norm() <= s.pair.tolerances().length) return std::nullopt;
    r.normalize();
    c = g1.p_B;
  }
  // Both PCs hold throughout: the axis passes through both.
  const Interval iv = FindAngleRange(s.Events(&pc1, &pc2), X, r, c);
  return Candidate{Orthonormalized(RotateAbout(X, r, c, UniformIn(iv, s.rng))), false,
                   (C.validated || C.by_construction) && g1.witness_found && g2.witness_found};
}

std::optional<Candidate> RandomSample2PC(SamplerState& s, const Eigen::Isometry3d& X_seed,
                                         const PrincipalContact& pc1, const PrincipalContact& pc2) {
  const TwoPcKind kind = ClassifyTwoPc(s, X_seed, pc1, pc2);
  const Eigen::Vector3d n1 = ContactNormal(s.pair, pc1, X_seed);
  Eigen::Vector3d v;
  if (IsParallelKind(kind)) {
    v = RandomOrthogonal(n1, s.rng);  // 2 translational dofs: a random direction on CP1
  } else {
    v = n1.cross(ContactNormal(s.pair, pc2, X_seed)).normalized();  // along CL
  }
  Candidate C = Trans2PC(s, X_seed, v, pc1, pc2);
  for (int l : AxesOf(kind)) {
    std::optional<Candidate> next = Rotate1Dof(s, l, C, pc1, pc2);
    if (!next) return std::nullopt;
    C = *next;
  }
  return C;
}

// ---------------------------------------------------------------------------------------------
// Projection (beyond the paper)

std::optional<Candidate> ProjectionSample(SamplerState& s, const Eigen::Isometry3d& X_prev,
                                          const ContactFormation& cf) {
  const double scale = s.pair.moving().diagonal();
  Eigen::Matrix<double, 6, 1> xi;
  for (int i = 0; i < 3; ++i) xi[i] = s.projection_translation * s.rng.Normal();
  for (int i = 3; i < 6; ++i) xi[i] = s.projection_rotation * scale * s.rng.Normal();
  const Eigen::Vector3d o = X_prev * s.pair.moving().bounding_box().center();
  const std::optional<Eigen::Isometry3d> X =
      ProjectOntoContactFormation(s.pair, cf, ApplyTwist(X_prev, xi, o, scale));
  // Adapt the step: shrink after a failure, grow back after a success.
  const double max_t = 4.0 * kProjectionInitialTranslation * scale;
  const double max_r = 4.0 * kProjectionInitialRotation;
  if (X && s.IsValid(*X)) {
    s.projection_translation = std::min(max_t, 1.1 * s.projection_translation);
    s.projection_rotation = std::min(max_r, 1.1 * s.projection_rotation);
    return Candidate{*X, true};
  }
  // Shrink, but never below a thousandth of the initial step.
  s.projection_translation =
      std::max(1e-3 * kProjectionInitialTranslation * scale, 0.8 * s.projection_translation);
  s.projection_rotation = std::max(1e-3 * kProjectionInitialRotation, 0.8 * s.projection_rotation);
  return std::nullopt;
}

}  // namespace cfplan::sampling_internal
