#include "test_utilities/constructed_contacts.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>

#include <Eigen/SVD>

#include "cfplan/core/random.h"
#include "test_utilities/contact_fixtures.h"
#include "test_utilities/convex_shape.h"
#include "test_utilities/model_fixtures.h"
#include "test_utilities/plane_geometry.h"

namespace cfplan::testing {
namespace {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

// Heights below this are "in the plane": a construction's rounding is ~1e-14 [model units].
constexpr double kInPlane = 1e-9;
// Distances that must stay clear of a degeneracy (a vertex on an edge, a crossing at an end)
// [model units]; ~2e4 contact tolerances on these models.
constexpr double kMargin = 2e-3;
// Vertices of A not in the contact stay at least this far from a touched plane [model units].
constexpr double kGap = 1e-2;
constexpr double kTwoPi = 6.283185307179586;

enum class Where {
  kInterior,
  kOuterBoundary,
  kHoleRim,
  kConcaveEdge,
  kMixedVertex,  // a vertex where concave and convex edges meet
  kConcaveCorner,
  kConvexCorner,
};

const char* WhereName(Where w) {
  switch (w) {
    case Where::kInterior: return "interior";
    case Where::kOuterBoundary: return "outer boundary";
    case Where::kHoleRim: return "hole rim";
    case Where::kConcaveEdge: return "concave edge";
    case Where::kMixedVertex: return "concave-convex vertex";
    case Where::kConcaveCorner: return "concave corner";
    case Where::kConvexCorner: return "convex corner";
  }
  return "?";
}

// A planar piece of B's surface bounding a domain: a face (outer loop and holes, each convex),
// an edge (its two ends) or a vertex, in the plane of `frame` (normal out of B).
struct SurfacePatch {
  ElementKind kind = ElementKind::kFace;
  ElementRef b;
  PlaneFrame frame;
  std::vector<std::vector<Vec3>> loops;
  // Face patches: per loop, the neighbourhood of each segment (i -> i + 1) and of each corner.
  std::vector<std::vector<Where>> segment_where, corner_where;
  // Edge and vertex patches: where B's element is; edge patches also where its ends are.
  Where where = Where::kOuterBoundary;
  Where ends_where = Where::kConvexCorner;
};

// A convex region of free space next to B: A inside it (every vertex on the free side of every
// patch's plane and of every bound) touches B only in the patches.
struct Domain {
  std::vector<SurfacePatch> patches;
  std::vector<std::pair<Vec3, double>> bounds;  // n . x >= offset + kMargin
};

using DomainSource = std::function<Domain(RandomGenerator&)>;

struct Family {
  int pair = 0;
  DomainSource domain;
  std::vector<int> touch;          // patches A touches, primary first
  std::vector<ElementKind> kinds;  // A's element on each; kinds[0] sets the rotation
  bool align_second = false;       // a face of A flat on the second patch
  std::vector<Where> targets;      // where on the primary patch to aim
  std::string where_label;         // multi-PC families: one label
};

// What a placement found, before displacement.
struct Base {
  Eigen::Isometry3d X_BA = Eigen::Isometry3d::Identity();
  std::vector<std::vector<PrincipalContact>> pcs;          // per touched patch
  std::vector<std::vector<std::pair<Vec3, Vec3>>> points;  // per touched patch: (p, n) rows
  std::vector<Vec3> normals;                               // per touched patch
  std::vector<std::vector<Vec3>> overlaps;                 // per touched patch (line, plane)
};

// ---------------------------------------------------------------------------------------------
// 2-D helpers in a patch's plane.

bool InsideConvex(const ConvexPolygon2& polygon, const Vec2& p) {
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const Vec2 e = polygon[(k + 1) % polygon.size()] - polygon[k];
    const Vec2 r = p - polygon[k];
    if (e.x() * r.y() - e.y() * r.x() < 0.0) return false;
  }
  return true;
}

double SegmentLengthInside(const Vec2& a, const Vec2& b, const ConvexPolygon2& polygon) {
  const auto interval = ClipSegment(a, b, polygon);
  return interval ? (interval->second - interval->first) * (b - a).norm() : 0.0;
}

double SegmentDistance(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  if (const auto cross = LineCrossing(a, b, c, d)) {
    if (cross->first >= 0 && cross->first <= 1 && cross->second >= 0 && cross->second <= 1) {
      return 0.0;
    }
  }
  return std::min({DistanceToSegment(a, c, d), DistanceToSegment(b, c, d),
                   DistanceToSegment(c, a, b), DistanceToSegment(d, a, b)});
}

struct PatchIn2d {
  std::vector<ConvexPolygon2> loops;  // all counter-clockwise; loops[1..] are holes
  // Segments and corners that must stay clear (not on another touched plane).
  std::vector<std::pair<Vec2, Vec2>> segments;
  std::vector<Vec2> corners;
};

PatchIn2d ProjectPatch(const SurfacePatch& patch, const std::vector<const PlaneFrame*>& others) {
  auto on_other = [&](const Vec3& p) {
    for (const PlaneFrame* f : others) {
      if (std::abs(f->Height(p)) <= kInPlane) return true;
    }
    return false;
  };
  PatchIn2d out;
  for (const std::vector<Vec3>& loop : patch.loops) {
    ConvexPolygon2 polygon;
    for (const Vec3& p : loop) polygon.push_back(patch.frame.To2d(p));
    const int n = static_cast<int>(loop.size());
    for (int i = 0; i < n && n > 1; ++i) {
      const Vec3& p = loop[i];
      const Vec3& q = loop[(i + 1) % n];
      if (n == 2 && i == 1) break;
      if (!(on_other(p) && on_other(q)))
        out.segments.emplace_back(polygon[i], polygon[(i + 1) % n]);
    }
    for (int i = 0; i < n; ++i) {
      if (!on_other(loop[i])) out.corners.push_back(polygon[i]);
    }
    out.loops.push_back(patch.kind == ElementKind::kFace ? CounterClockwise(polygon) : polygon);
  }
  return out;
}

bool ClearOfSegments(const Vec2& p, const PatchIn2d& patch) {
  for (const auto& [a, b] : patch.segments) {
    if (DistanceToSegment(p, a, b) < kMargin) return false;
  }
  return true;
}

bool CornersClearOf(const Vec2& a, const Vec2& b, const PatchIn2d& patch) {
  for (const Vec2& c : patch.corners) {
    if (DistanceToSegment(c, a, b) < kMargin) return false;
  }
  return true;
}

// The contact of A's element (its points in the patch's plane, a polygon counter-clockwise) with
// a patch: its type, or nullopt for no contact; `generic` false when too close to call.
struct Touch {
  std::optional<ContactType> type;
  bool generic = true;
  std::vector<Vec2> region;   // points of the contact element (rank rows)
  std::vector<Vec2> overlap;  // corners of the region where the elements overlap (line, plane)
};

Touch TouchFace(const std::vector<Vec2>& a, const PatchIn2d& patch) {
  Touch t;
  for (const Vec2& p : a) t.generic = t.generic && ClearOfSegments(p, patch);
  const int n = static_cast<int>(a.size());
  for (int i = 0; i < n && n > 1; ++i) {
    if (n == 2 && i == 1) break;
    t.generic = t.generic && CornersClearOf(a[i], a[(i + 1) % n], patch);
  }
  if (!t.generic) return t;
  const ConvexPolygon2& outer = patch.loops[0];
  if (n == 1) {
    bool inside = InsideConvex(outer, a[0]);
    for (std::size_t h = 1; h < patch.loops.size(); ++h)
      inside = inside && !InsideConvex(patch.loops[h], a[0]);
    if (inside) t.type = ContactType::kVertexFace;
  } else if (n == 2) {
    double length = SegmentLengthInside(a[0], a[1], outer);
    for (std::size_t h = 1; h < patch.loops.size(); ++h) {
      length -= SegmentLengthInside(a[0], a[1], patch.loops[h]);
    }
    if (length > kMargin) {
      t.type = ContactType::kEdgeFace;
      if (const auto in = ClipSegment(a[0], a[1], outer)) {
        t.overlap = {a[0] + in->first * (a[1] - a[0]), a[0] + in->second * (a[1] - a[0])};
      }
    } else if (length > 0.0) {
      t.generic = false;
    }
  } else {
    const ConvexPolygon2 in_outer = ClipConvex(a, outer);
    double area = in_outer.size() >= 3 ? Area(in_outer) : 0.0;
    for (std::size_t h = 1; h < patch.loops.size(); ++h) {
      const ConvexPolygon2 in_hole = ClipConvex(in_outer, patch.loops[h]);
      if (in_hole.size() >= 3) area -= Area(in_hole);
    }
    if (area > kMargin * kMargin) {
      t.type = ContactType::kFaceFace;
      t.overlap = in_outer;
    } else if (area > 0.0) {
      t.generic = false;
    }
  }
  t.region = a;
  return t;
}

Touch TouchEdge(const std::vector<Vec2>& a, const Vec2& c, const Vec2& d) {
  Touch t;
  if (a.size() == 2) {
    const auto cross = LineCrossing(a[0], a[1], c, d);
    if (!cross) return {std::nullopt, false, {}, {}};
    const double la = (a[1] - a[0]).norm(), lb = (d - c).norm();
    const double s = cross->first * la, u = cross->second * lb;
    const bool crosses =
        cross->first >= 0 && cross->first <= 1 && cross->second >= 0 && cross->second <= 1;
    if (crosses) {
      t.generic = s >= kMargin && la - s >= kMargin && u >= kMargin && lb - u >= kMargin;
      t.type = ContactType::kEdgeEdgeCross;
      t.region = {a[0] + cross->first * (a[1] - a[0])};
    } else {
      t.generic = SegmentDistance(a[0], a[1], c, d) >= kMargin;
    }
    return t;
  }
  if (a.size() < 3) return {std::nullopt, false, {}, {}};
  const ConvexPolygon2 polygon = CounterClockwise(a);
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2& p = polygon[i];
    const Vec2& q = polygon[(i + 1) % polygon.size()];
    t.generic = t.generic && DistanceToSegment(c, p, q) >= kMargin &&
                DistanceToSegment(d, p, q) >= kMargin && DistanceToSegment(p, c, d) >= kMargin;
  }
  if (!t.generic) return t;
  const auto interval = ClipSegment(c, d, polygon);
  if (interval && (interval->second - interval->first) * (d - c).norm() > kMargin) {
    t.type = ContactType::kFaceEdge;
    t.region = {c + interval->first * (d - c), c + interval->second * (d - c)};
    t.overlap = t.region;
  } else if (interval) {
    t.generic = false;
  }
  return t;
}

Touch TouchVertex(const std::vector<Vec2>& a, const Vec2& c) {
  Touch t;
  if (a.size() < 3) return {std::nullopt, false, {}, {}};
  const ConvexPolygon2 polygon = CounterClockwise(a);
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    t.generic =
        t.generic && DistanceToSegment(c, polygon[i], polygon[(i + 1) % polygon.size()]) >= kMargin;
  }
  if (t.generic && InsideConvex(polygon, c)) {
    t.type = ContactType::kFaceVertex;
    t.region = {c};
  }
  return t;
}

int RankOfRows(const std::vector<std::pair<Vec3, Vec3>>& rows, double scale) {
  if (rows.empty()) return 0;
  Vec3 centre = Vec3::Zero();
  for (const auto& [p, n] : rows) centre += p;
  centre /= static_cast<double>(rows.size());
  Eigen::MatrixXd J(rows.size(), 6);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    J.row(i).head<3>() = rows[i].second.transpose();
    J.row(i).tail<3>() = ((rows[i].first - centre).cross(rows[i].second) / scale).transpose();
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
  const Eigen::VectorXd& sigma = svd.singularValues();
  int rank = 0;
  for (int i = 0; i < sigma.size(); ++i) rank += sigma(i) > 1e-9 * sigma(0);
  return rank;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

struct ConstructedCaseGenerator::Impl {
  struct Entry {
    std::string name;
    const ConvexShape* shape = nullptr;
    std::unique_ptr<ContactPair> pair;
  };
  std::vector<ConvexShape> shapes;
  std::vector<Entry> pairs;
  std::vector<Family> families;

  void AddFamilies(int pair, const std::vector<DomainSource>& sites, bool convex_b);
  void AddHoleFamilies(int pair, const DomainSource& hole, bool has_floor);
  void AddQuadrantFamilies(int pair, const DomainSource& quadrant);
  std::optional<Base> Place(const Family& family, Where target, RandomGenerator& rng) const;
};

namespace {

// Element choice on A: its vertices, a direction in its normal cone (A's side facing B) and a
// reference point on it.
struct ElementChoice {
  std::vector<int> vertices;
  Vec3 down;
  Vec3 p_ref;
};

ElementChoice ChooseElement(const ConvexShape& S, ElementKind kind, RandomGenerator& rng) {
  ElementChoice c;
  c.down = Vec3::Zero();
  auto w = [&] { return rng.Uniform(0.2, 1.0); };
  if (kind == ElementKind::kVertex) {
    const int v = static_cast<int>(rng.UniformIndex(S.points.size()));
    for (int f : S.FacesOfVertex(v)) c.down += w() * S.faces[f].n;
    c.vertices = {v};
    c.p_ref = S.points[v];
  } else if (kind == ElementKind::kEdge) {
    const int e = static_cast<int>(rng.UniformIndex(S.edges.size()));
    for (int f : S.edge_faces[e]) c.down += w() * S.faces[f].n;
    c.vertices = {S.edges[e][0], S.edges[e][1]};
    const double s = rng.Uniform(0.1, 0.9);
    c.p_ref = (1 - s) * S.points[c.vertices[0]] + s * S.points[c.vertices[1]];
  } else {
    const int f = static_cast<int>(rng.UniformIndex(S.faces.size()));
    c.down = S.faces[f].n;
    c.vertices = S.faces[f].loop;
    double total = 0.0;
    c.p_ref = Vec3::Zero();
    for (int v : c.vertices) {
      const double weight = rng.Uniform01() + 0.05;
      c.p_ref += weight * S.points[v];
      total += weight;
    }
    c.p_ref /= total;
  }
  c.down.normalize();
  return c;
}

// The rotation by the smallest angle taking unit `from` to unit `to`, exactly orthonormal.
Eigen::Matrix3d RotationBetween(const Vec3& from, const Vec3& to) {
  const Vec3 cross = from.cross(to);
  const double sine = cross.norm();
  const Vec3 axis = sine > 1e-9 ? Vec3(cross / sine) : from.unitOrthogonal();
  return Eigen::AngleAxisd(std::atan2(sine, from.dot(to)), axis).toRotationMatrix();
}

// A point of the primary patch's plane near `target`, or nullopt when the patch has none.
std::optional<Vec3> TargetPoint(const SurfacePatch& patch, Where target, double size,
                                RandomGenerator& rng) {
  const PlaneFrame& F = patch.frame;
  if (patch.kind == ElementKind::kVertex) return patch.loops[0][0];
  if (patch.kind == ElementKind::kEdge) {
    const Vec3& p = patch.loops[0][0];
    const Vec3& q = patch.loops[0][1];
    const double length = (q - p).norm();
    double s = rng.Uniform(0.1, 0.9);
    if (target == patch.ends_where && target != Where::kInterior) {
      const double from_end = std::min(0.4 * size, 0.5 * length) * rng.Uniform(0.05, 1.0) / length;
      s = rng.Uniform01() < 0.5 ? from_end : 1.0 - from_end;
    }
    return p + s * (q - p);
  }
  std::vector<ConvexPolygon2> loops;
  for (const auto& loop : patch.loops) {
    ConvexPolygon2 polygon;
    for (const Vec3& p : loop) polygon.push_back(F.To2d(p));
    loops.push_back(CounterClockwise(polygon));
  }
  if (target == Where::kInterior) {
    Eigen::AlignedBox2d box;
    for (const Vec2& p : loops[0]) box.extend(p);
    for (int attempt = 0; attempt < 50; ++attempt) {
      const Vec2 q(rng.Uniform(box.min().x(), box.max().x()),
                   rng.Uniform(box.min().y(), box.max().y()));
      bool ok = InsideConvex(loops[0], q);
      for (std::size_t h = 1; h < loops.size() && ok; ++h) ok = !InsideConvex(loops[h], q);
      for (const ConvexPolygon2& loop : loops) {
        for (std::size_t i = 0; i < loop.size() && ok; ++i) {
          ok = DistanceToSegment(q, loop[i], loop[(i + 1) % loop.size()]) >= 0.6 * size;
        }
      }
      if (ok) return F.To3d(q);
    }
    return std::nullopt;
  }
  // Segments or corners of this neighbourhood.
  std::vector<std::pair<int, int>> segments, corners;
  for (std::size_t l = 0; l < patch.loops.size(); ++l) {
    for (std::size_t i = 0; i < patch.loops[l].size(); ++i) {
      if (patch.segment_where[l][i] == target) segments.emplace_back(l, i);
      if (patch.corner_where[l][i] == target) corners.emplace_back(l, i);
    }
  }
  if (!segments.empty()) {
    const auto [l, i] = segments[rng.UniformIndex(segments.size())];
    const Vec3& p = patch.loops[l][i];
    const Vec3& q = patch.loops[l][(i + 1) % patch.loops[l].size()];
    const Vec3 along = p + rng.Uniform(0.05, 0.95) * (q - p);
    // Toward the face's side of the segment: the face is left of an outer loop's segment and
    // right of a hole's (holes are stored clockwise about the normal, as in a face).
    Vec3 inward = F.n.cross(q - p).normalized();
    return along + rng.Uniform(-0.4, 0.4) * size * inward;
  }
  if (!corners.empty()) {
    const auto [l, i] = corners[rng.UniformIndex(corners.size())];
    const double angle = rng.Uniform(0.0, kTwoPi), radius = 0.4 * size * std::sqrt(rng.Uniform01());
    return patch.loops[l][i] + radius * (std::cos(angle) * F.u + std::sin(angle) * F.v);
  }
  return std::nullopt;
}

// The base pose turned about an axis in the contact plane through the middle of the single
// PC's overlap, by the angle that lifts the overlap's farthest corner by `deviation` (and sinks the
// opposite one): a line PC about the axis across its segment, a plane PC about a random axis.
std::optional<Eigen::Isometry3d> TiltedWithin(const Base& base, double deviation,
                                              RandomGenerator& rng) {
  const std::vector<Vec3>& overlap = base.overlaps[0];
  const Vec3& n = base.normals[0];
  Vec3 centre = Vec3::Zero();
  for (const Vec3& p : overlap) centre += p;
  centre /= static_cast<double>(overlap.size());
  Vec3 axis;
  if (overlap.size() == 2) {
    axis = n.cross(overlap[1] - overlap[0]).normalized();
    centre = 0.5 * (overlap[0] + overlap[1]);
  } else {
    const double angle = rng.Uniform(0.0, kTwoPi);
    const Vec3 u = n.unitOrthogonal(), v = n.cross(u);
    axis = std::cos(angle) * u + std::sin(angle) * v;
  }
  double reach = 0.0;
  for (const Vec3& p : overlap) {
    const Vec3 r = p - centre;
    reach = std::max(reach, (r - axis * axis.dot(r)).norm());
  }
  if (!(reach > kMargin)) return std::nullopt;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(deviation / reach, axis).toRotationMatrix();
  Eigen::Isometry3d X = base.X_BA;
  X.linear() = R * base.X_BA.linear();
  X.translation() = centre + R * (base.X_BA.translation() - centre);
  return X;
}

std::vector<Where> TargetsOf(const SurfacePatch& patch) {
  std::vector<Where> out;
  if (patch.kind == ElementKind::kFace) {
    out.push_back(Where::kInterior);
    for (std::size_t l = 0; l < patch.loops.size(); ++l) {
      for (Where w : patch.segment_where[l]) out.push_back(w);
      for (Where w : patch.corner_where[l]) out.push_back(w);
    }
  } else {
    out.push_back(Where::kInterior);
    if (patch.kind == ElementKind::kEdge) out.push_back(patch.ends_where);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

Where LabelOf(const SurfacePatch& patch, Where target) {
  if (patch.kind == ElementKind::kFace) return target;
  if (patch.kind == ElementKind::kVertex) return patch.where;
  return target == Where::kInterior ? patch.where : target;
}

}  // namespace

std::optional<Base> ConstructedCaseGenerator::Impl::Place(const Family& family, Where target,
                                                          RandomGenerator& rng) const {
  const Entry& entry = pairs[family.pair];
  const ConvexShape& S = *entry.shape;
  const Polyhedron& PA = entry.pair->moving();
  const double size = S.Size();
  const Domain domain = family.domain(rng);
  const SurfacePatch& primary = domain.patches[family.touch[0]];

  const ElementChoice choice = ChooseElement(S, family.kinds[0], rng);
  Eigen::Matrix3d R = Eigen::AngleAxisd(rng.Uniform(0.0, kTwoPi), -primary.frame.n) *
                      RotationBetween(choice.down, -primary.frame.n);
  if (family.align_second) {
    std::vector<int> side;
    for (int f = 0; f < static_cast<int>(S.faces.size()); ++f) {
      if (std::abs(S.faces[f].n.dot(choice.down)) < 1e-12) side.push_back(f);
    }
    if (side.empty()) return std::nullopt;
    const Vec3 w = R * S.faces[side[rng.UniformIndex(side.size())]].n;
    const Vec3 goal = -domain.patches[family.touch[1]].frame.n;
    const Vec3 axis = -primary.frame.n;
    R = Eigen::AngleAxisd(std::atan2(w.cross(goal).dot(axis), w.dot(goal)), axis) * R;
  }
  const std::optional<Vec3> q = TargetPoint(primary, target, size, rng);
  if (!q) return std::nullopt;
  Vec3 t = *q - R * choice.p_ref;
  std::vector<Vec3> P(S.points.size());
  auto place = [&] {
    for (std::size_t i = 0; i < P.size(); ++i) P[i] = R * S.points[i] + t;
  };
  place();
  for (int k : family.touch) {
    const PlaneFrame& F = domain.patches[k].frame;
    double lowest = std::numeric_limits<double>::infinity();
    for (const Vec3& p : P) lowest = std::min(lowest, F.Height(p));
    t -= lowest * F.n;
    place();
  }

  // Every vertex on the free side of every bound; untouched patches clear.
  for (const auto& [n, offset] : domain.bounds) {
    for (const Vec3& p : P) {
      if (n.dot(p) < offset + kMargin) return std::nullopt;
    }
  }
  Base base;
  base.X_BA.linear() = R;
  base.X_BA.translation() = t;
  std::vector<const PlaneFrame*> touched;
  for (int k : family.touch) touched.push_back(&domain.patches[k].frame);
  for (int k = 0; k < static_cast<int>(domain.patches.size()); ++k) {
    const SurfacePatch& patch = domain.patches[k];
    const auto it = std::find(family.touch.begin(), family.touch.end(), k);
    std::vector<int> on_plane;
    for (int i = 0; i < static_cast<int>(P.size()); ++i) {
      const double h = patch.frame.Height(P[i]);
      if (h < -kInPlane) return std::nullopt;
      if (h <= kInPlane)
        on_plane.push_back(i);
      else if (h < (it == family.touch.end() ? kMargin : kGap))
        return std::nullopt;
    }
    if (it == family.touch.end()) {
      if (!on_plane.empty()) return std::nullopt;
      continue;
    }
    const int slot = static_cast<int>(it - family.touch.begin());
    // A's element in the plane, as a vertex, an edge or a face of A.
    ElementRef a;
    std::vector<int> loop = on_plane;
    if (on_plane.size() == 1) {
      a = VertexAt(PA, S.points[on_plane[0]]);
    } else if (on_plane.size() == 2) {
      if (S.EdgeBetween(on_plane[0], on_plane[1]) < 0) return std::nullopt;
      a = EdgeAt(PA, S.points[on_plane[0]], S.points[on_plane[1]]);
    } else {
      const int f = S.FaceWith(on_plane);
      if (f < 0) return std::nullopt;
      loop = S.faces[f].loop;
      a = FaceAt(PA, S.faces[f].n, S.points[loop[0]]);
    }
    if (a.kind != family.kinds[slot]) return std::nullopt;
    std::vector<const PlaneFrame*> others;
    for (const PlaneFrame* f : touched) {
      if (f != &patch.frame) others.push_back(f);
    }
    // An element of A lying wholly on a concave edge (in two touched planes) makes a degenerate
    // contact there (a vertex or edge along B's edge): not a case of known PCs.
    for (const PlaneFrame* f : others) {
      bool all_on = true;
      for (int i : on_plane) all_on = all_on && std::abs(f->Height(P[i])) <= kInPlane;
      if (all_on) return std::nullopt;
    }
    const PatchIn2d patch2d = ProjectPatch(patch, others);
    std::vector<Vec2> a2d;
    for (int i : loop) a2d.push_back(patch.frame.To2d(P[i]));
    Touch touch;
    if (patch.kind == ElementKind::kFace) {
      if (a2d.size() >= 3) a2d = CounterClockwise(a2d);
      touch = TouchFace(a2d, patch2d);
    } else if (patch.kind == ElementKind::kEdge) {
      touch = TouchEdge(a2d, patch2d.loops[0][0], patch2d.loops[0][1]);
    } else {
      touch = TouchVertex(a2d, patch2d.loops[0][0]);
    }
    if (!touch.generic || !touch.type) return std::nullopt;
    base.pcs.push_back({PrincipalContact{a, patch.b}});
    base.normals.push_back(patch.frame.n);
    std::vector<std::pair<Vec3, Vec3>> rows;
    for (const Vec2& r : touch.region) rows.emplace_back(patch.frame.To3d(r), patch.frame.n);
    base.points.push_back(rows);
    std::vector<Vec3> overlap;
    for (const Vec2& r : touch.overlap) overlap.push_back(patch.frame.To3d(r));
    base.overlaps.push_back(overlap);
    if (base.pcs.back()[0].type() != *touch.type) return std::nullopt;
  }
  if (base.pcs.size() != family.touch.size()) return std::nullopt;
  // Reorder to the touch order (patches were visited by index).
  std::vector<int> order(family.touch.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(),
            [&](int x, int y) { return family.touch[x] < family.touch[y]; });
  Base sorted = base;
  for (std::size_t i = 0; i < order.size(); ++i) {
    sorted.pcs[order[i]] = base.pcs[i];
    sorted.points[order[i]] = base.points[i];
    sorted.normals[order[i]] = base.normals[i];
    sorted.overlaps[order[i]] = base.overlaps[i];
  }
  return sorted;
}

// ---------------------------------------------------------------------------------------------
// Sites: the domains of each B model, from its printed decimals.

namespace {

SurfacePatch FacePatch(const Polyhedron& B, const Vec3& n, std::vector<std::vector<Vec3>> loops,
                       std::vector<std::vector<Where>> segment_where,
                       std::vector<std::vector<Where>> corner_where) {
  SurfacePatch patch;
  patch.kind = ElementKind::kFace;
  patch.frame = PlaneFrame::Of(n, n.dot(loops[0][0]));
  patch.b = FaceAt(B, n, loops[0][0]);
  patch.loops = std::move(loops);
  patch.segment_where = std::move(segment_where);
  patch.corner_where = std::move(corner_where);
  return patch;
}

// A random unit direction strictly inside the cone of the given unit normals.
Vec3 InCone(const std::vector<Vec3>& normals, RandomGenerator& rng) {
  Vec3 d = Vec3::Zero();
  for (const Vec3& n : normals) d += rng.Uniform(0.1, 1.0) * n;
  return d.normalized();
}

SurfacePatch EdgePatch(const Polyhedron& B, const Vec3& p, const Vec3& q, const Vec3& n,
                       Where where, Where ends_where) {
  SurfacePatch patch;
  patch.kind = ElementKind::kEdge;
  patch.frame = PlaneFrame::Of(n, n.dot(p));
  patch.b = EdgeAt(B, p, q);
  patch.loops = {{p, q}};
  patch.where = where;
  patch.ends_where = ends_where;
  return patch;
}

SurfacePatch VertexPatch(const Polyhedron& B, const Vec3& p, const Vec3& n) {
  SurfacePatch patch;
  patch.kind = ElementKind::kVertex;
  patch.frame = PlaneFrame::Of(n, n.dot(p));
  patch.b = VertexAt(B, p);
  patch.loops = {{p}};
  patch.where = Where::kConvexCorner;
  return patch;
}

std::vector<Vec3> Rectangle(double x0, double y0, double x1, double y1, double z) {
  return {{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}};
}

// A box-shaped block [0, X] x [0, Y] x [z0, Z] seen from above, whose top face z = Z has a square
// hole [hx0, hx1] x [hy0, hy1]; `floor` is the hole's floor height, or nullopt for a through
// hole (open below z0). Sites: the top face, the hole (floor and walls), the rim edges, the
// outer top edges and corners.
struct HoledBlock {
  const Polyhedron* B;
  double x0, y0, z0, x1, y1, z1, hx0, hy0, hx1, hy1;
  std::optional<double> floor;

  DomainSource Top() const {
    const HoledBlock b = *this;
    return [b](RandomGenerator&) {
      using W = Where;
      Domain d;
      std::vector<Vec3> hole = Rectangle(b.hx0, b.hy0, b.hx1, b.hy1, b.z1);
      std::reverse(hole.begin(), hole.end());  // clockwise about +z, as a face's hole
      d.patches.push_back(
          FacePatch(*b.B, Vec3::UnitZ(), {Rectangle(b.x0, b.y0, b.x1, b.y1, b.z1), hole},
                    {std::vector<W>(4, W::kOuterBoundary), std::vector<W>(4, W::kHoleRim)},
                    {std::vector<W>(4, W::kConvexCorner), std::vector<W>(4, W::kMixedVertex)}));
      return d;
    };
  }

  // Floor (when blind) then the walls x = hx0, y = hy0, x = hx1, y = hy1 (normals into the hole).
  DomainSource Hole() const {
    const HoledBlock b = *this;
    return [b](RandomGenerator&) {
      using W = Where;
      Domain d;
      const double zb = b.floor ? *b.floor : b.z0;
      const Where bottom = b.floor ? W::kConcaveEdge : W::kOuterBoundary;
      const Where bottom_corner = b.floor ? W::kConcaveCorner : W::kMixedVertex;
      if (b.floor) {
        d.patches.push_back(FacePatch(
            *b.B, Vec3::UnitZ(), {Rectangle(b.hx0, b.hy0, b.hx1, b.hy1, zb)},
            {std::vector<W>(4, W::kConcaveEdge)}, {std::vector<W>(4, W::kConcaveCorner)}));
      }
      const Vec3 c0(b.hx0, b.hy0, 0), c1(b.hx1, b.hy0, 0), c2(b.hx1, b.hy1, 0), c3(b.hx0, b.hy1, 0);
      const std::array<std::pair<Vec3, Vec3>, 4> walls = {{{c3, c0}, {c0, c1}, {c1, c2}, {c2, c3}}};
      for (const auto& [p, q] : walls) {
        const Vec3 n = Vec3::UnitZ().cross(q - p).normalized();  // into the hole
        auto at = [&](const Vec3& xy, double z) { return Vec3(xy.x(), xy.y(), z); };
        // Counter-clockwise about n: bottom p -> bottom q -> top q -> top p.
        std::vector<Vec3> loop = {at(p, zb), at(q, zb), at(q, b.z1), at(p, b.z1)};
        if ((loop[1] - loop[0]).cross(loop[2] - loop[1]).dot(n) < 0)
          std::reverse(loop.begin(), loop.end());
        std::vector<W> segments, corners;
        for (std::size_t i = 0; i < 4; ++i) {
          const Vec3& s = loop[i];
          const Vec3& e = loop[(i + 1) % 4];
          const bool horizontal = std::abs(s.z() - e.z()) < 1e-12;
          segments.push_back(!horizontal ? W::kConcaveEdge : s.z() == b.z1 ? W::kHoleRim : bottom);
          corners.push_back(s.z() == b.z1 ? W::kMixedVertex : bottom_corner);
        }
        d.patches.push_back(FacePatch(*b.B, n, {loop}, {segments}, {corners}));
      }
      return d;
    };
  }

  // The rim edge i (0: x = hx0, 1: y = hy0, 2: x = hx1, 3: y = hy1) under a supporting plane
  // tilted between the top face and the wall; A stays within the hole's span along the edge and
  // short of the opposite wall and of the floor.
  DomainSource Rim(int i) const {
    const HoledBlock b = *this;
    return [b, i](RandomGenerator& rng) {
      const Vec3 c[4] = {
          {b.hx0, b.hy0, b.z1}, {b.hx1, b.hy0, b.z1}, {b.hx1, b.hy1, b.z1}, {b.hx0, b.hy1, b.z1}};
      const Vec3 p = c[(i + 3) % 4], q = c[i];
      const Vec3 along = (q - p).normalized();
      const Vec3 into_hole = Vec3::UnitZ().cross(along);
      Domain d;
      d.patches.push_back(EdgePatch(*b.B, p, q, InCone({Vec3::UnitZ(), into_hole}, rng),
                                    Where::kHoleRim, Where::kMixedVertex));
      d.bounds.push_back({along, along.dot(p)});
      d.bounds.push_back({-along, -along.dot(q)});
      const double width = into_hole.dot(c[(i + 1) % 4] - q);
      d.bounds.push_back({-into_hole, -(into_hole.dot(p) + width)});
      if (b.floor) d.bounds.push_back({Vec3::UnitZ(), *b.floor});
      return d;
    };
  }

  DomainSource OuterEdge(int i) const {
    const HoledBlock b = *this;
    return [b, i](RandomGenerator& rng) {
      const Vec3 c[4] = {
          {b.x0, b.y0, b.z1}, {b.x1, b.y0, b.z1}, {b.x1, b.y1, b.z1}, {b.x0, b.y1, b.z1}};
      const Vec3 p = c[i], q = c[(i + 1) % 4];
      const Vec3 out = (q - p).normalized().cross(Vec3::UnitZ());
      Domain d;
      d.patches.push_back(EdgePatch(*b.B, p, q, InCone({Vec3::UnitZ(), out}, rng),
                                    Where::kOuterBoundary, Where::kConvexCorner));
      return d;
    };
  }

  DomainSource OuterCorner(int i) const {
    const HoledBlock b = *this;
    return [b, i](RandomGenerator& rng) {
      const Vec3 c[4] = {
          {b.x0, b.y0, b.z1}, {b.x1, b.y0, b.z1}, {b.x1, b.y1, b.z1}, {b.x0, b.y1, b.z1}};
      const Vec3 sx = Vec3(c[i].x() == b.x0 ? -1 : 1, 0, 0),
                 sy = Vec3(0, c[i].y() == b.y0 ? -1 : 1, 0);
      Domain d;
      d.patches.push_back(VertexPatch(*b.B, c[i], InCone({Vec3::UnitZ(), sx, sy}, rng)));
      return d;
    };
  }
};

// Every face, edge and vertex of a convex B under supporting planes.
std::vector<DomainSource> ConvexSites(const Polyhedron& B, const ConvexShape& hull) {
  std::vector<DomainSource> sites;
  const Polyhedron* b = &B;
  for (const ConvexShape::Facet& f : hull.faces) {
    std::vector<Vec3> loop;
    for (int v : f.loop) loop.push_back(hull.points[v]);
    sites.push_back([b, f, loop](RandomGenerator&) {
      Domain d;
      d.patches.push_back(FacePatch(*b, f.n, {loop},
                                    {std::vector<Where>(loop.size(), Where::kOuterBoundary)},
                                    {std::vector<Where>(loop.size(), Where::kConvexCorner)}));
      return d;
    });
  }
  for (std::size_t e = 0; e < hull.edges.size(); ++e) {
    const Vec3 p = hull.points[hull.edges[e][0]], q = hull.points[hull.edges[e][1]];
    const Vec3 n1 = hull.faces[hull.edge_faces[e][0]].n, n2 = hull.faces[hull.edge_faces[e][1]].n;
    sites.push_back([b, p, q, n1, n2](RandomGenerator& rng) {
      Domain d;
      d.patches.push_back(
          EdgePatch(*b, p, q, InCone({n1, n2}, rng), Where::kOuterBoundary, Where::kConvexCorner));
      return d;
    });
  }
  for (std::size_t v = 0; v < hull.points.size(); ++v) {
    std::vector<Vec3> normals;
    for (int f : hull.FacesOfVertex(static_cast<int>(v))) normals.push_back(hull.faces[f].n);
    const Vec3 p = hull.points[v];
    sites.push_back([b, p, normals](RandomGenerator& rng) {
      Domain d;
      d.patches.push_back(VertexPatch(*b, p, InCone(normals, rng)));
      return d;
    });
  }
  return sites;
}

}  // namespace

void ConstructedCaseGenerator::Impl::AddFamilies(int pair, const std::vector<DomainSource>& sites,
                                                 bool /*convex_b*/) {
  RandomGenerator probe(0);
  for (const DomainSource& site : sites) {
    const Domain d = site(probe);
    for (int k = 0; k < static_cast<int>(d.patches.size()); ++k) {
      const SurfacePatch& patch = d.patches[k];
      std::vector<ElementKind> kinds;
      if (patch.kind == ElementKind::kFace)
        kinds = {ElementKind::kVertex, ElementKind::kEdge, ElementKind::kFace};
      if (patch.kind == ElementKind::kEdge) kinds = {ElementKind::kEdge, ElementKind::kFace};
      if (patch.kind == ElementKind::kVertex) kinds = {ElementKind::kFace};
      for (ElementKind kind : kinds) {
        Family family;
        family.pair = pair;
        family.domain = site;
        family.touch = {k};
        family.kinds = {kind};
        family.targets = TargetsOf(patch);
        families.push_back(family);
      }
    }
  }
}

void ConstructedCaseGenerator::Impl::AddHoleFamilies(int pair, const DomainSource& hole,
                                                     bool has_floor) {
  using K = ElementKind;
  RandomGenerator probe(0);
  const int walls_begin = has_floor ? 1 : 0;
  const int num_walls = 4;
  struct Variant {
    std::vector<K> kinds;
    bool align;
  };
  const std::vector<Variant> two = {
      {{K::kFace, K::kFace}, true},      {{K::kFace, K::kEdge}, false},
      {{K::kVertex, K::kVertex}, false}, {{K::kEdge, K::kVertex}, false},
      {{K::kFace, K::kVertex}, false},   {{K::kEdge, K::kEdge}, false}};
  auto add = [&](std::vector<int> touch, const Variant& v, const char* label) {
    Family family;
    family.pair = pair;
    family.domain = hole;
    family.touch = std::move(touch);
    family.kinds = v.kinds;
    family.align_second = v.align;
    family.targets = {Where::kConcaveEdge};
    family.where_label = label;
    families.push_back(family);
  };
  for (int w = 0; w < num_walls; ++w) {
    const int wall = walls_begin + w;
    const int next = walls_begin + (w + 1) % num_walls;
    for (const Variant& v : two) {
      if (has_floor) add({0, wall}, v, "concave edge");
      add({wall, next}, v, "concave edge");
    }
    if (has_floor) {
      add({0, wall, next}, {{K::kFace, K::kFace, K::kFace}, true}, "concave corner");
      add({0, wall, next}, {{K::kFace, K::kEdge, K::kEdge}, false}, "concave corner");
      add({0, wall, next}, {{K::kVertex, K::kVertex, K::kVertex}, false}, "concave corner");
    }
  }
}

void ConstructedCaseGenerator::Impl::AddQuadrantFamilies(int pair, const DomainSource& quadrant) {
  using K = ElementKind;
  const std::vector<std::pair<std::vector<K>, bool>> two = {
      {{K::kFace, K::kFace}, true},      {{K::kFace, K::kEdge}, false},
      {{K::kVertex, K::kVertex}, false}, {{K::kEdge, K::kVertex}, false},
      {{K::kFace, K::kVertex}, false},   {{K::kEdge, K::kEdge}, false}};
  for (const auto& [kinds, align] : two) {
    for (const std::vector<int>& touch : {std::vector<int>{0, 1}, std::vector<int>{1, 0}}) {
      Family family;
      family.pair = pair;
      family.domain = quadrant;
      family.touch = touch;
      family.kinds = kinds;
      family.align_second = align;
      family.targets = {Where::kConcaveEdge};
      family.where_label = "concave edge";
      families.push_back(family);
    }
  }
}

namespace {}  // namespace

ConstructedCaseGenerator::ConstructedCaseGenerator() : impl_(std::make_unique<Impl>()) {
  Impl& g = *impl_;
  using V = Vec3;
  g.shapes.push_back(ConvexShape::FromPoints(
      "box 6.2 x 4.3 x 9.1",
      {V(-3.1, -2.15, -4.55), V(3.1, -2.15, -4.55), V(3.1, 2.15, -4.55), V(-3.1, 2.15, -4.55),
       V(-3.1, -2.15, 4.55), V(3.1, -2.15, 4.55), V(3.1, 2.15, 4.55), V(-3.1, 2.15, 4.55)}));
  g.shapes.push_back(ConvexShape::FromPoints(
      "tetrahedron", {V(0, 0, 0), V(7.3, 0.4, 0.2), V(1.1, 6.7, -0.3), V(2.2, 1.9, 5.9)}));
  // A parallelepiped whose top overhangs its bottom: standing on its bottom face, a top corner
  // or edge is what reaches a wall.
  g.shapes.push_back(ConvexShape::FromPoints(
      "sheared block", {V(0, 0, 0), V(4.1, 0, 0), V(4.1, 3.3, 0), V(0, 3.3, 0), V(2.7, 0.4, 5.2),
                        V(6.8, 0.4, 5.2), V(6.8, 3.7, 5.2), V(2.7, 3.7, 5.2)}));
  g.shapes.push_back(ConvexShape::FromPoints(
      "triangular prism", {V(0, 0, 0), V(5.3, 1.2, 0), V(1.4, 4.6, 0), V(0, 0, 6.8),
                           V(5.3, 1.2, 6.8), V(1.4, 4.6, 6.8)}));

  struct Model {
    std::string name;
    Polyhedron B;
  };
  std::vector<Model> models;
  models.push_back({"blind-hole block", LoadModel("constructed/blind_hole_block.obj")});
  models.push_back({"wedge", LoadModel("constructed/wedge.obj")});
  models.push_back({"L-shape", LoadModel("paper/l_shape.obj")});
  models.push_back(
      {"AGH square hole block", LoadModel("third_party/agh-scene-props/holes/4gon_box_t5mm.stl")});
  models.push_back({"paper cube", LoadModel("paper/cube.obj")});

  for (std::size_t s = 0; s < g.shapes.size(); ++s) {
    for (Model& m : models) {
      Impl::Entry entry;
      entry.name = g.shapes[s].name + " on " + m.name;
      entry.shape = &g.shapes[s];
      entry.pair = std::make_unique<ContactPair>(g.shapes[s].ToPolyhedron(), m.B);
      g.pairs.push_back(std::move(entry));
    }
  }
  const int num_models = static_cast<int>(models.size());
  for (int s = 0; s < static_cast<int>(g.shapes.size()); ++s) {
    auto pair_of = [&](int m) { return s * num_models + m; };
    auto B_of = [&](int m) -> const Polyhedron& { return g.pairs[pair_of(m)].pair->fixed(); };
    // Blind-hole block: data/models/constructed/blind_hole_block.obj.
    const HoledBlock block{&B_of(0), 0, 0, 0, 60.3, 50.7, 20.1, 19.75, 15.3, 40.6, 35.4, 7.85};
    std::vector<DomainSource> sites = {block.Top(), block.Hole()};
    for (int i = 0; i < 4; ++i) {
      sites.push_back(block.Rim(i));
      sites.push_back(block.OuterEdge(i));
      sites.push_back(block.OuterCorner(i));
    }
    g.AddFamilies(pair_of(0), sites, false);
    g.AddHoleFamilies(pair_of(0), block.Hole(), true);
    // Wedge: data/models/constructed/wedge.obj.
    const ConvexShape wedge =
        ConvexShape::FromPoints("wedge", {V(0, 0, 0), V(35.5, 0, 0), V(12.25, 0, 14.7),
                                          V(0, 22.6, 0), V(35.5, 22.6, 0), V(12.25, 22.6, 14.7)});
    g.AddFamilies(pair_of(1), ConvexSites(B_of(1), wedge), true);
    // L-shape: the free quadrant x >= 20, z >= 20 over the floor and beside the wall.
    const Polyhedron* L = &B_of(2);
    const DomainSource quadrant = [L](RandomGenerator&) {
      using W = Where;
      Domain d;
      d.patches.push_back(
          FacePatch(*L, V::UnitZ(), {{V(20, 0, 20), V(80, 0, 20), V(80, 80, 20), V(20, 80, 20)}},
                    {{W::kOuterBoundary, W::kOuterBoundary, W::kOuterBoundary, W::kConcaveEdge}},
                    {{W::kMixedVertex, W::kConvexCorner, W::kConvexCorner, W::kMixedVertex}}));
      d.patches.push_back(
          FacePatch(*L, V::UnitX(), {{V(20, 0, 20), V(20, 80, 20), V(20, 80, 80), V(20, 0, 80)}},
                    {{W::kConcaveEdge, W::kOuterBoundary, W::kOuterBoundary, W::kOuterBoundary}},
                    {{W::kMixedVertex, W::kMixedVertex, W::kConvexCorner, W::kConvexCorner}}));
      return d;
    };
    g.AddFamilies(pair_of(2), {quadrant}, false);
    g.AddQuadrantFamilies(pair_of(2), quadrant);
    // AGH block: 60 x 60 x 50 centred, through hole of half-side 14.4957 (its ASCII STL).
    const double h = 14.4957;
    const HoledBlock agh{&B_of(3), -30, -30, -25, 30, 30, 25, -h, -h, h, h, std::nullopt};
    std::vector<DomainSource> agh_sites = {agh.Top(), agh.Hole()};
    for (int i = 0; i < 4; ++i) {
      agh_sites.push_back(agh.Rim(i));
      agh_sites.push_back(agh.OuterEdge(i));
      agh_sites.push_back(agh.OuterCorner(i));
    }
    g.AddFamilies(pair_of(3), agh_sites, false);
    g.AddHoleFamilies(pair_of(3), agh.Hole(), false);
    // Paper cube as a convex B.
    const ConvexShape cube = ConvexShape::FromPoints(
        "cube", {V(-10, -10, -10), V(10, -10, -10), V(10, 10, -10), V(-10, 10, -10),
                 V(-10, -10, 10), V(10, -10, 10), V(10, 10, 10), V(-10, 10, 10)});
    g.AddFamilies(pair_of(4), ConvexSites(B_of(4), cube), true);
  }
}

ConstructedCaseGenerator::~ConstructedCaseGenerator() = default;

const ContactPair& ConstructedCaseGenerator::pair(int i) const { return *impl_->pairs[i].pair; }
const std::string& ConstructedCaseGenerator::pair_name(int i) const { return impl_->pairs[i].name; }
int ConstructedCaseGenerator::num_pairs() const { return static_cast<int>(impl_->pairs.size()); }

std::vector<ConstructedCase> ConstructedCaseGenerator::Generate(int per_family,
                                                                std::uint64_t seed) const {
  std::vector<ConstructedCase> cases;
  RandomGenerator rng(seed);
  for (const Family& family : impl_->families) {
    const ContactPair& pair = *impl_->pairs[family.pair].pair;
    const double tol = pair.tolerances().length;
    const double scale = pair.tolerances().scale;
    RandomGenerator probe(0);
    const SurfacePatch primary = family.domain(probe).patches[family.touch[0]];
    for (Where target : family.targets) {
      int found = 0;
      for (int attempt = 0; attempt < 60 * per_family && found < per_family; ++attempt) {
        const std::optional<Base> base = impl_->Place(family, target, rng);
        if (!base) continue;
        ++found;
        std::vector<PrincipalContact> all;
        std::vector<std::pair<Vec3, Vec3>> rows;
        for (std::size_t k = 0; k < base->pcs.size(); ++k) {
          all.insert(all.end(), base->pcs[k].begin(), base->pcs[k].end());
          rows.insert(rows.end(), base->points[k].begin(), base->points[k].end());
        }
        const ContactFormation cf(all);
        std::string label = family.where_label.empty()
                                ? std::string(ContactTypeName(all[0].type())) + "/" +
                                      WhereName(LabelOf(primary, target))
                                : cf.TypeSummary() + "/" + family.where_label;
        const int dof = 6 - RankOfRows(rows, scale);
        // A line or plane PC alone, tilted so that its overlap's far corners sit at 0.8
        // tolerances on either side of the plane: the whole overlap is within the tolerance, so
        // it is still that PC (whatever A's own corners beyond the overlap do).
        if (base->pcs.size() == 1 && base->overlaps[0].size() >= 2) {
          if (const std::optional<Eigen::Isometry3d> X = TiltedWithin(*base, 0.8 * tol, rng)) {
            ConstructedCase c;
            c.family = label + " tilted";
            c.pair = family.pair;
            c.X_BA = *X;
            c.cf = cf;
            c.dof = dof;
            cases.push_back(c);
          }
        }
        // Each touched patch in turn is the primary of the displaced copies.
        const std::size_t primaries = base->pcs.size();
        for (std::size_t k = 0; k < primaries; ++k) {
          std::vector<PrincipalContact> rest;
          std::vector<std::pair<Vec3, Vec3>> rest_rows;
          for (std::size_t j = 0; j < primaries; ++j) {
            if (j == k) continue;
            rest.insert(rest.end(), base->pcs[j].begin(), base->pcs[j].end());
            rest_rows.insert(rest_rows.end(), base->points[j].begin(), base->points[j].end());
          }
          for (double s : {0.0, 0.5, -0.5, 2.0, -2.0}) {
            if (s == 0.0 && k > 0) continue;
            ConstructedCase c;
            c.family = label;
            c.pair = family.pair;
            c.displacement = s;
            c.X_BA = base->X_BA;
            c.X_BA.translation() += s * tol * base->normals[k];
            if (s == 2.0) {
              c.cf = ContactFormation(rest);
              c.dof = 6 - RankOfRows(rest_rows, scale);
            } else if (s == -2.0) {
              c.penetrating = true;
            } else {
              c.cf = cf;
              c.dof = dof;
            }
            cases.push_back(c);
          }
        }
      }
    }
  }
  return cases;
}

}  // namespace cfplan::testing
