#include "cfplan/core/contact_constraints.h"

#include <cmath>

#include "cfplan/core/error.h"

namespace cfplan {

double TrigTerms::operator()(double t) const { return a * std::cos(t) + b * std::sin(t) + c; }

namespace {

using Kind = ContactConstraint::Kind;

ContactConstraint PointOfAOnFaceOfB(const Eigen::Vector3d& p_A, FaceIndex face) {
  ContactConstraint c;
  c.kind = Kind::kPointOfAOnFaceOfB;
  c.point = p_A;
  c.face = face;
  return c;
}

ContactConstraint PointOfBOnFaceOfA(const Eigen::Vector3d& p_B, FaceIndex face) {
  ContactConstraint c;
  c.kind = Kind::kPointOfBOnFaceOfA;
  c.point = p_B;
  c.face = face;
  return c;
}

// A's face f in B at X_BA: unit normal and offset.
std::pair<Eigen::Vector3d, double> FaceOfAInB(const Polyhedron& A, FaceIndex f,
                                              const Eigen::Isometry3d& X_BA) {
  const Face& face = A.face(f);
  const Eigen::Vector3d n = X_BA.linear() * face.n_P;
  return {n, face.offset + n.dot(X_BA.translation())};
}

// A's edge in B at X_BA: a point (its first vertex) and its unit direction; B's edge.
struct Lines {
  Eigen::Vector3d q0, u, p0, w;
};

Lines LinesOf(const ContactPair& pair, const ContactConstraint& c, const Eigen::Isometry3d& X_BA) {
  const Edge& ea = pair.moving().edge(c.edge_a);
  const Edge& eb = pair.fixed().edge(c.edge_b);
  return {X_BA * pair.moving().vertex(ea.v0).p_P, X_BA.linear() * ea.direction_P,
          pair.fixed().vertex(eb.v0).p_P, eb.direction_P};
}

}  // namespace

std::vector<ContactConstraint> ConstraintsOf(const ContactPair& pair, const PrincipalContact& pc) {
  const Polyhedron& A = pair.moving();
  const Polyhedron& B = pair.fixed();
  const ContactType type = pc.type();  // throws for degenerate pairs of kinds
  CheckElementExists(A, pc.a, "A");
  CheckElementExists(B, pc.b, "B");
  std::vector<ContactConstraint> out;
  switch (type) {
    case ContactType::kVertexFace:
      out.push_back(PointOfAOnFaceOfB(A.vertex(pc.a.vertex()).p_P, pc.b.face()));
      break;
    case ContactType::kEdgeFace: {
      const Edge& e = A.edge(pc.a.edge());
      out.push_back(PointOfAOnFaceOfB(A.vertex(e.v0).p_P, pc.b.face()));
      out.push_back(PointOfAOnFaceOfB(A.vertex(e.v1).p_P, pc.b.face()));
      break;
    }
    case ContactType::kFaceFace:
      // Three corners spanning A's face (a triangle of its triangulation).
      for (VertexIndex v : A.face(pc.a.face()).triangles.front()) {
        out.push_back(PointOfAOnFaceOfB(A.vertex(v).p_P, pc.b.face()));
      }
      break;
    case ContactType::kFaceVertex:
      out.push_back(PointOfBOnFaceOfA(B.vertex(pc.b.vertex()).p_P, pc.a.face()));
      break;
    case ContactType::kFaceEdge: {
      const Edge& e = B.edge(pc.b.edge());
      out.push_back(PointOfBOnFaceOfA(B.vertex(e.v0).p_P, pc.a.face()));
      out.push_back(PointOfBOnFaceOfA(B.vertex(e.v1).p_P, pc.a.face()));
      break;
    }
    case ContactType::kEdgeEdgeCross: {
      ContactConstraint c;
      c.kind = Kind::kLinesMeet;
      c.edge_a = pc.a.edge();
      c.edge_b = pc.b.edge();
      out.push_back(c);
      break;
    }
    default: CFPLAN_DEMAND(false, "degenerate contact type");
  }
  return out;
}

std::vector<ContactConstraint> ConstraintsOf(const ContactPair& pair, const ContactFormation& cf) {
  std::vector<ContactConstraint> out;
  for (const PrincipalContact& pc : cf.pcs()) {
    const std::vector<ContactConstraint> more = ConstraintsOf(pair, pc);
    out.insert(out.end(), more.begin(), more.end());
  }
  return out;
}

double ConstraintResidual(const ContactPair& pair, const ContactConstraint& c,
                          const Eigen::Isometry3d& X_BA) {
  switch (c.kind) {
    case Kind::kPointOfAOnFaceOfB: {
      const Face& face = pair.fixed().face(c.face);
      return face.n_P.dot(X_BA * c.point) - face.offset;
    }
    case Kind::kPointOfBOnFaceOfA: {
      const auto [n, offset] = FaceOfAInB(pair.moving(), c.face, X_BA);
      return n.dot(c.point) - offset;
    }
    case Kind::kLinesMeet: {
      const Lines l = LinesOf(pair, c, X_BA);
      const Eigen::Vector3d n = l.u.cross(l.w);
      const double norm = n.norm();
      return norm > 0.0 ? (l.q0 - l.p0).dot(n / norm) : 0.0;
    }
  }
  return 0.0;
}

Eigen::Matrix<double, 1, 6> ConstraintJacobianRow(const ContactPair& pair,
                                                  const ContactConstraint& c,
                                                  const Eigen::Isometry3d& X_BA,
                                                  const Eigen::Vector3d& o_B) {
  // A twist (v, ω) of A about o moves A's point x by v + ω × (x - o) and turns A's normals by
  // ω ×. Each row is [n, (x - o) × n] for the point x where the constraint acts.
  Eigen::Matrix<double, 1, 6> row;
  switch (c.kind) {
    case Kind::kPointOfAOnFaceOfB: {
      const Eigen::Vector3d& n = pair.fixed().face(c.face).n_P;
      const Eigen::Vector3d x = X_BA * c.point;
      row << n.transpose(), (x - o_B).cross(n).transpose();
      return row;
    }
    case Kind::kPointOfBOnFaceOfA: {
      // r = n · q - offset with n = R n_A, offset = offset_A + n · t: dr = -n · (v + ω × (q - o)).
      const auto [n, offset] = FaceOfAInB(pair.moving(), c.face, X_BA);
      row << -n.transpose(), -(c.point - o_B).cross(n).transpose();
      return row;
    }
    case Kind::kLinesMeet: {
      // At the crossing point x of the two lines the distance moves as A's point x does along
      // the common normal.
      const Lines l = LinesOf(pair, c, X_BA);
      Eigen::Vector3d n = l.u.cross(l.w);
      const double norm = n.norm();
      if (!(norm > 0.0)) return Eigen::Matrix<double, 1, 6>::Zero();
      n /= norm;
      // x = q0 + s u, the point of A's line closest to B's line.
      const Eigen::Vector3d d = l.q0 - l.p0;
      const double b = l.u.dot(l.w);
      const double s = (b * l.w.dot(d) - l.u.dot(d)) / (1.0 - b * b);
      const Eigen::Vector3d x = l.q0 + s * l.u;
      row << n.transpose(), (x - o_B).cross(n).transpose();
      return row;
    }
  }
  return Eigen::Matrix<double, 1, 6>::Zero();
}

TrigTerms ConstraintRotationTerms(const ContactPair& pair, const ContactConstraint& c,
                                  const Eigen::Isometry3d& X_BA, const Eigen::Vector3d& r_B,
                                  const Eigen::Vector3d& c_B) {
  TrigTerms f;
  switch (c.kind) {
    case Kind::kPointOfAOnFaceOfB: {
      const Face& face = pair.fixed().face(c.face);
      f.AddDotRotated(face.n_P, X_BA * c.point - c_B, r_B, face.n_P.dot(c_B) - face.offset);
      return f;
    }
    case Kind::kPointOfBOnFaceOfA: {
      // Turning A by t turns its face's normal: (R n) · (q - c) - n_A-offset about c, i.e.
      // (q - c) · R n + n · (c - g) with g a point of the face.
      const auto [n, offset] = FaceOfAInB(pair.moving(), c.face, X_BA);
      const Eigen::Vector3d g = n * offset;  // the face plane's point nearest B's origin
      f.AddDotRotated(c.point - c_B, n, r_B, -n.dot(g - c_B));
      return f;
    }
    case Kind::kLinesMeet: {
      // (q0(t) - p0) · (u(t) × w): exactly trigonometric (the triple product, unnormalised).
      const Lines l = LinesOf(pair, c, X_BA);
      f.AddDotRotated(l.w.cross(c_B - l.p0), l.u, r_B, 0.0);
      f.AddDotRotated(l.w, (l.q0 - c_B).cross(l.u), r_B, 0.0);
      return f;
    }
  }
  return f;
}

Eigen::Vector3d ContactNormal(const ContactPair& pair, const PrincipalContact& pc,
                              const Eigen::Isometry3d& X_BA) {
  const Polyhedron& A = pair.moving();
  const Polyhedron& B = pair.fixed();
  switch (pc.type()) {
    case ContactType::kVertexFace:
    case ContactType::kEdgeFace:
    case ContactType::kFaceFace: return B.face(pc.b.face()).n_P;
    case ContactType::kFaceVertex:
    case ContactType::kFaceEdge: return -(X_BA.linear() * A.face(pc.a.face()).n_P);
    case ContactType::kEdgeEdgeCross: {
      const Edge& ea = A.edge(pc.a.edge());
      const Edge& eb = B.edge(pc.b.edge());
      const Eigen::Vector3d n = (X_BA.linear() * ea.direction_P).cross(eb.direction_P);
      const double norm = n.norm();
      if (!(norm > 0.0)) return eb.n_P;
      const Eigen::Vector3d unit = n / norm;
      const double along_B = unit.dot(eb.n_P);
      if (std::abs(along_B) > std::sin(pair.tolerances().angle)) {
        return along_B < 0.0 ? Eigen::Vector3d(-unit) : unit;
      }
      return unit.dot(X_BA.linear() * ea.n_P) > 0.0 ? Eigen::Vector3d(-unit) : unit;
    }
    default: break;
  }
  CFPLAN_DEMAND(false, "degenerate contact type");
  return Eigen::Vector3d::UnitZ();
}

Eigen::VectorXd ContactConstraintResiduals(const ContactPair& pair, const ContactFormation& cf,
                                           const Eigen::Isometry3d& X_BA) {
  const std::vector<ContactConstraint> constraints = ConstraintsOf(pair, cf);
  Eigen::VectorXd r(static_cast<Eigen::Index>(constraints.size()));
  for (std::size_t i = 0; i < constraints.size(); ++i) {
    r[static_cast<Eigen::Index>(i)] = ConstraintResidual(pair, constraints[i], X_BA);
  }
  return r;
}

Eigen::Matrix<double, Eigen::Dynamic, 6> ContactConstraintJacobian(const ContactPair& pair,
                                                                   const ContactFormation& cf,
                                                                   const Eigen::Isometry3d& X_BA,
                                                                   const Eigen::Vector3d& o_B) {
  const std::vector<ContactConstraint> constraints = ConstraintsOf(pair, cf);
  Eigen::Matrix<double, Eigen::Dynamic, 6> J(static_cast<Eigen::Index>(constraints.size()), 6);
  for (std::size_t i = 0; i < constraints.size(); ++i) {
    J.row(static_cast<Eigen::Index>(i)) = ConstraintJacobianRow(pair, constraints[i], X_BA, o_B);
  }
  return J;
}

}  // namespace cfplan
