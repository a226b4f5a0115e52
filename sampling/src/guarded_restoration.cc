#include "guarded_restoration.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "cfplan/core/constants.h"
#include "cfplan/core/polyhedron.h"
#include "cfplan/core/predicates.h"

namespace cfplan::sampling_internal {
namespace {

// The roots t in (-pi, pi] of f(t) = a cos t + b sin t + c (none, one or two).
std::vector<double> Roots(const TrigTerms& f) {
  const double R = std::hypot(f.a, f.b);
  if (R <= 0.0 || std::abs(f.c) > R) return {};
  const double phi = std::atan2(f.b, f.a);
  const double delta = std::acos(std::clamp(-f.c / R, -1.0, 1.0));
  return {std::remainder(phi + delta, 2.0 * kPi), std::remainder(phi - delta, 2.0 * kPi)};
}

std::optional<AffineRestoring> AffineRestoringOf(const GuardedRestoration& y) {
  const std::optional<TrigTerms> f0 = y.Equation(0.0);
  const std::optional<TrigTerms> f1 = y.Equation(1.0);
  if (!f0 || !f1) return std::nullopt;
  TrigTerms df;
  df.a = f1->a - f0->a;
  df.b = f1->b - f0->b;
  df.c = f1->c - f0->c;
  return AffineRestoring{*f0, df};
}

// The in-face directions, perpendicular to edge e, into each of its two faces (in P).
std::array<Eigen::Vector3d, 2> IntoFaces(const Polyhedron& P, const Edge& e) {
  // `left` runs v0 -> v1 counter-clockwise about its normal: its inside is to the left.
  return {P.face(e.left).n_P.cross(e.direction_P), P.face(e.right).n_P.cross(-e.direction_P)};
}

// The directions from `pc`'s element of one part that must stay out of the face of the other
// part it touches, as conditions g(t) = n . R(t) w + slack >= 0 on the rotation angle t: the
// edges from a vertex, the faces at an edge (into them), of A's element on B's face (v-f, e-f)
// or of B's element on A's face (f-v, f-e; A's face normal turns). A valid result meets each.
void AddKeepOutConditions(const GuardedRestoration& y, const PrincipalContact& pc, double slack,
                          std::vector<TrigTerms>* out) {
  const Polyhedron& A = y.pair->moving();
  const Polyhedron& B = y.pair->fixed();
  const bool a_on_face = pc.b.kind == ElementKind::kFace && pc.a.kind != ElementKind::kFace;
  const bool b_on_face = pc.a.kind == ElementKind::kFace && pc.b.kind != ElementKind::kFace;
  if (!a_on_face && !b_on_face) return;
  const Polyhedron& P = a_on_face ? A : B;
  const ElementRef& element = a_on_face ? pc.a : pc.b;
  std::vector<Eigen::Vector3d> w_P;
  if (element.kind == ElementKind::kVertex) {
    const VertexIndex v = element.vertex();
    for (EdgeIndex e : P.vertex(v).edges) {
      const Edge& edge = P.edge(e);
      w_P.push_back(edge.v0 == v ? edge.direction_P : Eigen::Vector3d(-edge.direction_P));
    }
  } else {
    for (const Eigen::Vector3d& w : IntoFaces(P, P.edge(element.edge()))) w_P.push_back(w);
  }
  for (const Eigen::Vector3d& w : w_P) {
    TrigTerms g;
    if (a_on_face) {
      g.AddDotRotated(B.face(pc.b.face()).n_P, y.X_BA.linear() * w.normalized(), y.r_B, slack);
    } else {
      g.AddDotRotated(w.normalized(), y.X_BA.linear() * A.face(pc.a.face()).n_P, y.r_B, slack);
    }
    out->push_back(g);
  }
}

// Face f of P's plane frame: a point of P (on the plane) as 2-D coordinates.
Eigen::Vector2d InFace(const FacePolygon& face, const Eigen::Vector3d& p_P) {
  return (face.R_PF.transpose() * (p_P - face.p_PF)).head<2>();
}

// PC1's element that the rotation keeps in place (v-f: A's vertex at the axis; e-f: A's edge
// along it), as the segment it covers in B after the translation by d; false for other PCs.
bool KeptSegment(const GuardedRestoration& y, const PrincipalContact& pc1, double d,
                 Eigen::Vector3d* p0, Eigen::Vector3d* p1) {
  const Polyhedron& A = y.pair->moving();
  if (pc1.b.kind != ElementKind::kFace) return false;
  const Eigen::Vector3d shift = d * y.v_B;
  if (pc1.a.kind == ElementKind::kVertex) {
    *p0 = *p1 = y.X_BA * A.vertex(pc1.a.vertex()).p_P + shift;
    return true;
  }
  if (pc1.a.kind != ElementKind::kEdge) return false;
  const Edge& e = A.edge(pc1.a.edge());
  *p0 = y.X_BA * A.vertex(e.v0).p_P + shift;
  *p1 = y.X_BA * A.vertex(e.v1).p_P + shift;
  return true;
}

// Whether PC1's kept element, after the translation by d, still meets its face's interior.
bool KeptOnFace(const GuardedRestoration& y, const PrincipalContact& pc1,
                const PolyhedronTables& tables_B, double d) {
  Eigen::Vector3d p0, p1;
  if (!KeptSegment(y, pc1, d, &p0, &p1)) return true;
  const FacePolygon& face = tables_B.faces[static_cast<std::size_t>(pc1.b.face().value())];
  if (pc1.a.kind == ElementKind::kVertex) {
    return PointInFace(tables_B, pc1.b.face().value(), p0, 0.0, false);
  }
  return !ClipSegmentToPolygonInterior(face.loops, InFace(face, p0), InFace(face, p1), 0.0).empty();
}

// The translations in [lo, hi] at which PC1's kept element crosses its face's boundary: an end
// of the element crossing a boundary edge, or a boundary vertex crossing the element (2-D).
void AddBoundaryCrossings(const GuardedRestoration& y, const PrincipalContact& pc1,
                          const PolyhedronTables& tables_B, std::vector<double>* cuts) {
  Eigen::Vector3d p0, p1;
  if (!KeptSegment(y, pc1, 0.0, &p0, &p1)) return;
  const FacePolygon& face = tables_B.faces[static_cast<std::size_t>(pc1.b.face().value())];
  const Eigen::Vector2d a0 = InFace(face, p0), a1 = InFace(face, p1);
  const Eigen::Vector2d v = (face.R_PF.transpose() * y.v_B).head<2>();
  auto cross = [](const Eigen::Vector2d& x, const Eigen::Vector2d& z) {
    return x.x() * z.y() - x.y() * z.x();
  };
  // x + d v meets the segment [q0, q1]: x + d v = q0 + s (q1 - q0), s in [0, 1].
  auto meet = [&](const Eigen::Vector2d& x, const Eigen::Vector2d& q0, const Eigen::Vector2d& q1,
                  double sign) {
    const Eigen::Vector2d u = q1 - q0, w = sign * v;
    const double den = cross(w, u);
    if (den == 0.0) return;
    const double s = cross(w, x - q0) / den;
    if (s >= 0.0 && s <= 1.0) cuts->push_back(cross(q0 - x, u) / den);
  };
  for (const std::vector<Eigen::Vector2d>& loop : face.loops) {
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const Eigen::Vector2d& q0 = loop[i];
      const Eigen::Vector2d& q1 = loop[(i + 1) % loop.size()];
      meet(a0, q0, q1, 1.0);
      meet(a1, q0, q1, 1.0);
      if (a0 != a1) meet(q0, a0, a1, -1.0);  // the vertex, seen moving by -d v
    }
  }
}

}  // namespace

double UniformInUnion(const std::vector<Segment>& parts, RandomGenerator& rng) {
  double total = 0.0;
  for (const Segment& p : parts) total += p.hi - p.lo;
  if (total <= 0.0) return parts.empty() ? 0.0 : parts.front().lo;
  double u = rng.Uniform(0.0, total);
  for (const Segment& p : parts) {
    if (u <= p.hi - p.lo) return p.lo + u;
    u -= p.hi - p.lo;
  }
  return parts.back().hi;
}

std::optional<ContactConstraint> RestoringConstraint(const ContactPair& pair,
                                                     const PrincipalContact& pc) {
  if (pc.contact_class() == ContactClass::kPlane) return std::nullopt;
  return ConstraintsOf(pair, pc).front();
}

std::optional<double> SmallestRestoringAngle(const TrigTerms& f) {
  const std::vector<double> roots = Roots(f);
  if (roots.empty()) return std::nullopt;
  return std::abs(roots[0]) <= std::abs(roots[1]) ? roots[0] : roots[1];
}

std::optional<double> AffineRestoring::TranslationWithRoot(double t) const {
  const double cos_t = std::cos(t), sin_t = std::sin(t);
  const double slope = df.a * cos_t + df.b * sin_t + df.c;
  if (slope == 0.0) return std::nullopt;
  return -(f0.a * cos_t + f0.b * sin_t + f0.c) / slope;
}

GuardedRestoration MakeGuardedRestoration(const ContactPair& pair, const PrincipalContact& pc2,
                                          const Eigen::Isometry3d& X_BA, const Eigen::Vector3d& v_B,
                                          const Eigen::Vector3d& r_B, const Eigen::Vector3d& c_B) {
  GuardedRestoration y;
  y.pair = &pair;
  y.pc2 = &pc2;
  y.restoring = RestoringConstraint(pair, pc2);
  y.X_BA = X_BA;
  y.v_B = v_B;
  y.r_B = r_B;
  y.c_B = c_B;
  y.affine = AffineRestoringOf(y);
  return y;
}

std::optional<TrigTerms> GuardedRestoration::Equation(double d) const {
  if (!restoring) return std::nullopt;
  return ConstraintRotationTerms(*pair, *restoring, Translated(X_BA, d * v_B), r_B, c_B + d * v_B);
}

std::optional<double> GuardedRestoration::Angle(double d) const {
  const std::optional<TrigTerms> f = Equation(d);
  return f ? SmallestRestoringAngle(*f) : std::nullopt;
}

std::optional<Eigen::Isometry3d> GuardedRestoration::Pose(double d) const {
  const std::optional<double> theta = Angle(d);
  if (!theta) return std::nullopt;
  return Orthonormalized(RotateAbout(Translated(X_BA, d * v_B), r_B, c_B + d * v_B, *theta));
}

std::vector<Segment> RestorableTranslations(const GuardedRestoration& y, const Interval& iv) {
  const std::optional<AffineRestoring>& f = y.affine;
  if (!f) return {};
  const TrigTerms &f0 = f->f0, &df = f->df;
  auto q = [&](double d) {
    const double a = f0.a + d * df.a, b = f0.b + d * df.b, c = f0.c + d * df.c;
    return a * a + b * b - c * c;
  };
  // A root exists iff q(d) = a(d)^2 + b(d)^2 - c(d)^2 = q2 d^2 + q1 d + q0 >= 0.
  const double q2 = df.a * df.a + df.b * df.b - df.c * df.c;
  const double q1 = 2.0 * (f0.a * df.a + f0.b * df.b - f0.c * df.c);
  const double q0 = f0.a * f0.a + f0.b * f0.b - f0.c * f0.c;
  std::vector<double> cuts = {iv.lo, iv.hi};
  auto cut = [&](double d) {
    if (d > iv.lo && d < iv.hi) cuts.push_back(d);
  };
  if (q2 == 0.0) {
    if (q1 != 0.0) cut(-q0 / q1);
  } else {
    const double disc = q1 * q1 - 4.0 * q2 * q0;
    if (disc >= 0.0) {
      // Numerically stable pair of roots.
      const double w = -0.5 * (q1 + std::copysign(std::sqrt(disc), q1));
      if (w != 0.0) cut(q0 / w);
      cut(w / q2);
    }
  }
  std::sort(cuts.begin(), cuts.end());
  std::vector<Segment> parts;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    if (q(0.5 * (cuts[i] + cuts[i + 1])) < 0.0) continue;
    if (!parts.empty() && parts.back().hi == cuts[i]) {
      parts.back().hi = cuts[i + 1];
    } else {
      parts.push_back({cuts[i], cuts[i + 1]});
    }
  }
  return parts;
}

std::vector<Segment> ValidRestorations(const GuardedRestoration& y, const PrincipalContact& pc1,
                                       const PolyhedronTables& tables_B,
                                       const std::vector<Segment>& restorable) {
  const std::optional<AffineRestoring>& f = y.affine;
  if (!f || restorable.empty()) return restorable;
  // Slack: an element within the angular tolerance of the face it touches still counts as out.
  const double slack = 2.0 * std::sin(y.pair->tolerances().angle);
  std::vector<TrigTerms> keep_out;
  AddKeepOutConditions(y, pc1, slack, &keep_out);
  AddKeepOutConditions(y, *y.pc2, slack, &keep_out);
  // Where the rotation angle can change how a condition holds: where it reaches a condition's
  // root, where the smallest root changes between the two (b(d) = 0, or a root at pi), and where
  // PC1's kept element crosses its face's boundary.
  std::vector<double> cuts;
  cuts.reserve(2 * keep_out.size() + 16);
  std::vector<double> angles = {kPi};
  for (const TrigTerms& g : keep_out) {
    for (double t : Roots(g)) angles.push_back(t);
  }
  for (double t : angles) {
    if (const std::optional<double> d = f->TranslationWithRoot(t)) cuts.push_back(*d);
  }
  if (f->df.b != 0.0) cuts.push_back(-f->f0.b / f->df.b);
  AddBoundaryCrossings(y, pc1, tables_B, &cuts);
  std::sort(cuts.begin(), cuts.end());
  auto valid_at = [&](double d) {
    const std::optional<double> t = y.Angle(d);
    if (!t) return false;
    const double cos_t = std::cos(*t), sin_t = std::sin(*t);
    for (const TrigTerms& g : keep_out) {
      if (g.a * cos_t + g.b * sin_t + g.c < 0.0) return false;
    }
    return KeptOnFace(y, pc1, tables_B, d);
  };
  std::vector<Segment> parts;
  for (const Segment& s : restorable) {
    std::vector<double> ends;
    ends.reserve(cuts.size() + 2);
    ends.push_back(s.lo);
    for (double d : cuts) {
      if (d > s.lo && d < s.hi) ends.push_back(d);
    }
    ends.push_back(s.hi);
    for (std::size_t i = 0; i + 1 < ends.size(); ++i) {
      if (!valid_at(0.5 * (ends[i] + ends[i + 1]))) continue;
      if (!parts.empty() && parts.back().hi == ends[i]) {
        parts.back().hi = ends[i + 1];
      } else {
        parts.push_back({ends[i], ends[i + 1]});
      }
    }
  }
  return parts;
}

}  // namespace cfplan::sampling_internal
