#include "sampling_geometry.h"

#include <algorithm>
#include <cmath>

#include "cfplan/core/contact_constraints.h"
#include "cfplan/core/error.h"
#include "cfplan/core/polyhedron.h"
#include "cfplan/core/predicates.h"

namespace cfplan::sampling_internal {

PolyhedronTables BuildTables(const Polyhedron& P) {
  PolyhedronTables tables;
  tables.faces.resize(P.num_faces());
  for (int f = 0; f < P.num_faces(); ++f) {
    const Face& face = P.face(FaceIndex(f));
    FacePolygon& poly = tables.faces[f];
    const Eigen::Isometry3d X_PF = P.FaceFrame(FaceIndex(f));
    poly.R_PF = X_PF.linear();
    poly.p_PF = X_PF.translation();
    Eigen::AlignedBox3d box;
    for (const auto& loop : face.loops) {
      std::vector<Eigen::Vector2d> loop2d;
      loop2d.reserve(loop.size());
      for (VertexIndex v : loop) {
        const Eigen::Vector3d& p = P.vertex(v).p_P;
        box.extend(p);
        loop2d.push_back((poly.R_PF.transpose() * (p - poly.p_PF)).head<2>());
        if (poly.loops.empty()) poly.box_F.extend(loop2d.back());
      }
      poly.loops.push_back(std::move(loop2d));
    }
    tables.face_boxes.push_back(box);
    poly.center_P = box.center();
    poly.radius = 0.5 * box.diagonal().norm();
    double total = 0.0;
    for (const auto& t : face.triangles) {
      const Eigen::Vector3d& a = P.vertex(t[0]).p_P;
      const Eigen::Vector3d& b = P.vertex(t[1]).p_P;
      const Eigen::Vector3d& c = P.vertex(t[2]).p_P;
      total += 0.5 * (b - a).cross(c - a).norm();
      poly.cumulative_area.push_back(total);
    }
  }
  tables.edge_boxes.reserve(P.num_edges());
  for (const Edge& e : P.edges()) {
    Eigen::AlignedBox3d box(P.vertex(e.v0).p_P);
    tables.edge_boxes.push_back(box.extend(P.vertex(e.v1).p_P));
  }
  return tables;
}

bool SegmentApartFromBox(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                         const Eigen::AlignedBox3d& box, double tol) {
  const double scale = std::max({box.min().cwiseAbs().maxCoeff(), box.max().cwiseAbs().maxCoeff(),
                                 a0.cwiseAbs().maxCoeff(), a1.cwiseAbs().maxCoeff()});
  return ApartAlongAnAxis(a0, a1, box.min(), box.max(), ApartBeyond(tol, scale));
}

bool PointInFace(const PolyhedronTables& tables, int f, const Eigen::Vector3d& p_P, double tol,
                 bool inclusive) {
  const FacePolygon& poly = tables.faces[f];
  const Eigen::Vector2d q = (poly.R_PF.transpose() * (p_P - poly.p_PF)).head<2>();
  // Farther than tol outside the outer loop's box: neither inside nor near the boundary.
  if (poly.box_F.exteriorDistance(q) > tol) return false;
  // In the face by the crossing number; near the boundary decides when within tol of it.
  bool inside = false;
  for (const auto& loop : poly.loops) {
    const int n = static_cast<int>(loop.size());
    for (int i = 0, j = n - 1; i < n; j = i++) {
      const Eigen::Vector2d& a = loop[j];
      const Eigen::Vector2d& b = loop[i];
      if ((a.y() > q.y()) != (b.y() > q.y())) {
        const double x = a.x() + (q.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
        if (x > q.x()) inside = !inside;
      }
    }
  }
  if (inside == inclusive) return inside;  // inside and inclusive, or outside and strict
  // An edge whose box, widened by `reach`, misses q is farther than tol from it.
  const double reach = ApartBeyond(tol, std::max(poly.box_F.min().cwiseAbs().maxCoeff(),
                                                 poly.box_F.max().cwiseAbs().maxCoeff()));
  for (const auto& loop : poly.loops) {
    const int n = static_cast<int>(loop.size());
    for (int i = 0, j = n - 1; i < n; j = i++) {
      const Eigen::Vector2d& a = loop[j];
      const Eigen::Vector2d& b = loop[i];
      const Eigen::Vector2d lo = a.cwiseMin(b), hi = a.cwiseMax(b);
      if (ApartAlongAnAxis(q, q, lo, hi, reach)) continue;
      if (DistanceToSegment(q, a, b) <= tol) return inclusive;
    }
  }
  return inside;
}

Eigen::Vector3d RandomPointOnElement(const Polyhedron& P, const PolyhedronTables& tables,
                                     const ElementRef& e, RandomGenerator& rng) {
  switch (e.kind) {
    case ElementKind::kVertex: return P.vertex(e.vertex()).p_P;
    case ElementKind::kEdge: {
      const Edge& edge = P.edge(e.edge());
      const double s = rng.Uniform01();
      return (1.0 - s) * P.vertex(edge.v0).p_P + s * P.vertex(edge.v1).p_P;
    }
    case ElementKind::kFace: {
      const Face& face = P.face(e.face());
      const std::vector<double>& cum = tables.faces[e.face()].cumulative_area;
      CFPLAN_DEMAND(!cum.empty(), "face without triangles");
      const double u = rng.Uniform01() * cum.back();
      const auto it = std::upper_bound(cum.begin(), cum.end(), u);
      const int t =
          std::min<int>(static_cast<int>(it - cum.begin()), static_cast<int>(cum.size()) - 1);
      const auto& tri = face.triangles[t];
      const double r1 = std::sqrt(rng.Uniform01());
      const double r2 = rng.Uniform01();
      return (1.0 - r1) * P.vertex(tri[0]).p_P + r1 * (1.0 - r2) * P.vertex(tri[1]).p_P +
             r1 * r2 * P.vertex(tri[2]).p_P;
    }
  }
  CFPLAN_DEMAND(false, "unknown element kind");
  return Eigen::Vector3d::Zero();
}

namespace {

Eigen::Vector3d EdgePoint(const Polyhedron& P, EdgeIndex e, double s) {
  const Edge& edge = P.edge(e);
  return (1.0 - s) * P.vertex(edge.v0).p_P + s * P.vertex(edge.v1).p_P;
}

// Tries random points of `sample_elem` (on `S`, mapped to B by X_BS) until one lies strictly in
// face `face` of `F` (mapped to B by X_BF). Returns the point in B.
std::optional<Eigen::Vector3d> RandomWitness(const Polyhedron& S, const PolyhedronTables& tables_S,
                                             const ElementRef& sample_elem,
                                             const Eigen::Isometry3d& X_BS,
                                             const PolyhedronTables& tables_F, FaceIndex face,
                                             const Eigen::Isometry3d& X_BF, double tol,
                                             RandomGenerator& rng) {
  constexpr int kWitnessTries = 64;
  const Eigen::Isometry3d X_FB = X_BF.inverse();
  for (int i = 0; i < kWitnessTries; ++i) {
    const Eigen::Vector3d p_B = X_BS * RandomPointOnElement(S, tables_S, sample_elem, rng);
    if (PointInFace(tables_F, face, X_FB * p_B, tol, false)) return p_B;
  }
  return std::nullopt;
}

}  // namespace

PcGeometry ComputePcGeometry(const ContactPair& pair, const PolyhedronTables& tables_A,
                             const PolyhedronTables& tables_B, const PrincipalContact& pc,
                             const Eigen::Isometry3d& X_BA, RandomGenerator& rng) {
  const Polyhedron& A = pair.moving();
  const Polyhedron& B = pair.fixed();
  const double tol = pair.tolerances().length;
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  PcGeometry g;
  g.witness_found = true;
  g.n_B = ContactNormal(pair, pc, X_BA);
  switch (pc.type()) {
    case ContactType::kVertexFace: g.p_B = X_BA * A.vertex(pc.a.vertex()).p_P; break;
    case ContactType::kFaceVertex: g.p_B = B.vertex(pc.b.vertex()).p_P; break;
    case ContactType::kFaceFace: {
      auto w = RandomWitness(A, tables_A, pc.a, X_BA, tables_B, pc.b.face(), I, tol, rng);
      g.witness_found = w.has_value();
      g.p_B = w.value_or(X_BA * A.vertex(A.face(pc.a.face()).loops[0][0]).p_P);
      break;
    }
    case ContactType::kEdgeFace: {
      g.has_line = true;
      g.line_B = X_BA.linear() * A.edge(pc.a.edge()).direction_P;
      auto w = RandomWitness(A, tables_A, pc.a, X_BA, tables_B, pc.b.face(), I, tol, rng);
      g.witness_found = w.has_value();
      g.p_B = w.value_or(X_BA * EdgePoint(A, pc.a.edge(), 0.5));
      break;
    }
    case ContactType::kFaceEdge: {
      g.has_line = true;
      g.line_B = B.edge(pc.b.edge()).direction_P;
      auto w = RandomWitness(B, tables_B, pc.b, I, tables_A, pc.a.face(), X_BA, tol, rng);
      g.witness_found = w.has_value();
      g.p_B = w.value_or(EdgePoint(B, pc.b.edge(), 0.5));
      break;
    }
    case ContactType::kEdgeEdgeCross: {
      const Edge& ea = A.edge(pc.a.edge());
      const Edge& eb = B.edge(pc.b.edge());
      const Eigen::Vector3d a0 = X_BA * A.vertex(ea.v0).p_P;
      const Eigen::Vector3d da = X_BA.linear() * ea.direction_P;
      const Eigen::Vector3d b0 = B.vertex(eb.v0).p_P;
      const Eigen::Vector3d db = eb.direction_P;
      const Eigen::Vector3d n = da.cross(db);
      const double nn = n.norm();
      if (nn < pair.tolerances().angle) {
        g.witness_found = false;
        g.p_B = b0;
        break;
      }
      // Closest points of the two lines.
      const Eigen::Vector3d w0 = a0 - b0;
      const double b = da.dot(db), d = da.dot(w0), e = db.dot(w0);
      const double denom = 1.0 - b * b;
      const double sa = (b * e - d) / denom;
      const double sb = (e - b * d) / denom;
      g.p_B = 0.5 * ((a0 + sa * da) + (b0 + sb * db));
      break;
    }
    default: CFPLAN_DEMAND(false, "degenerate PC type in sampler");
  }
  return g;
}

Eigen::Isometry3d Translated(const Eigen::Isometry3d& X_BA, const Eigen::Vector3d& d_B) {
  Eigen::Isometry3d Y = X_BA;
  Y.translation() += d_B;
  return Y;
}

Eigen::Isometry3d RotateAbout(const Eigen::Isometry3d& X_BA, const Eigen::Vector3d& r_B,
                              const Eigen::Vector3d& c_B, double angle) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, r_B).toRotationMatrix();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R * X_BA.linear();
  X.translation() = c_B + R * (X_BA.translation() - c_B);
  return X;
}

Eigen::Isometry3d Orthonormalized(const Eigen::Isometry3d& X) {
  Eigen::Isometry3d Y = X;
  Y.linear() = Eigen::Quaterniond(X.linear()).normalized().toRotationMatrix();
  return Y;
}

}  // namespace cfplan::sampling_internal
