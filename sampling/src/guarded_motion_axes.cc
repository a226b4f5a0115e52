// GuardedMotions::FreeMotions and ExactAxisPoint: the translations and rotation axes that keep
// every PC of a CF exactly (DESIGN.md, "Contact-state graph", step 3).

#include <algorithm>
#include <cmath>

#include "cfplan/core/contact_geometry.h"
#include "cfplan/core/error.h"
#include "cfplan/sampling/sampling_tolerances.h"
#include "guarded_motion_tables.h"

namespace cfplan {
namespace {

// The contact regions of every PC of cf at X_BA, or none when one does not touch.
std::optional<std::vector<ContactRegion>> Regions(const ContactPair& pair,
                                                  const ContactFormation& cf,
                                                  const Eigen::Isometry3d& X_BA) {
  std::vector<ContactRegion> regions;
  for (const PrincipalContact& pc : cf.pcs()) {
    std::optional<ContactRegion> region = TouchingRegion(pair, pc, X_BA);
    if (!region) return std::nullopt;
    regions.push_back(std::move(*region));
  }
  return regions;
}

// Unit directions, each kept once up to sign (when `signed_equal` is false) or once exactly.
class DirectionSet {
 public:
  DirectionSet(double sin_tol, bool up_to_sign) : sin_tol_(sin_tol), up_to_sign_(up_to_sign) {}
  // Adds v (any length) unless it is (nearly) zero or already present.
  void Add(const Eigen::Vector3d& v) {
    const double norm = v.norm();
    if (!(norm > 1e-12)) return;
    const Eigen::Vector3d u = v / norm;
    for (const Eigen::Vector3d& w : directions_) {
      if (u.cross(w).norm() <= sin_tol_ && (up_to_sign_ || u.dot(w) > 0.0)) return;
    }
    directions_.push_back(u);
  }
  const std::vector<Eigen::Vector3d>& directions() const { return directions_; }

 private:
  double sin_tol_;
  bool up_to_sign_;
  std::vector<Eigen::Vector3d> directions_;
};

// The directions of the edges incident to the vertex of P (in P's frame, mapped by R_BP).
void AddVertexEdges(const Polyhedron& P, VertexIndex vertex, const Eigen::Matrix3d& R_BP,
                    const Eigen::Vector3d& n_B, DirectionSet* axes) {
  for (EdgeIndex e : P.vertex(vertex).edges) {
    const Eigen::Vector3d d = R_BP * P.edge(e).direction_P;
    axes->Add(d);
    axes->Add(n_B.cross(d));          // in the contact plane, across the edge
    axes->Add(d - d.dot(n_B) * n_B);  // the edge's shadow in the contact plane
  }
}

// Candidate rotation directions for one PC (DESIGN.md step 3: the paper's rotation axes).
void AddPcAxes(const ContactPair& pair, const PrincipalContact& pc, const ContactRegion& region,
               const Eigen::Isometry3d& X_BA, DirectionSet* axes) {
  const Eigen::Vector3d& n = region.n_B;
  axes->Add(n);
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  switch (pc.contact_class()) {
    case ContactClass::kLine: {
      const Eigen::Vector3d d = region.points_B.back() - region.points_B.front();
      axes->Add(d);
      axes->Add(n.cross(d));
      break;
    }
    case ContactClass::kPoint:
      if (pc.a.kind == ElementKind::kVertex) {
        AddVertexEdges(pair.moving(), pc.a.vertex(), X_BA.linear(), n, axes);
      } else if (pc.b.kind == ElementKind::kVertex) {
        AddVertexEdges(pair.fixed(), pc.b.vertex(), I, n, axes);
      } else {  // e-e-c: both edges and the directions across them in the contact plane
        const Eigen::Vector3d da = X_BA.linear() * pair.moving().edge(pc.a.edge()).direction_P;
        const Eigen::Vector3d db = pair.fixed().edge(pc.b.edge()).direction_P;
        for (const Eigen::Vector3d& d : {da, db}) {
          axes->Add(d);
          axes->Add(n.cross(d));
        }
      }
      break;
    case ContactClass::kPlane: break;
  }
}

// The point of an axis with unit direction r that keeps every PC exactly (ExactAxisPoint).
std::optional<Eigen::Vector3d> AxisPoint(const ContactPair& pair, const ContactFormation& cf,
                                         const std::vector<ContactRegion>& regions,
                                         const Eigen::Vector3d& r) {
  const double sin_tol = kParallelContactPlaneSine;
  const double on_axis_tol = kEventOnElementFactor * pair.tolerances().length;
  std::vector<Eigen::Vector3d> through;  // points the axis must pass through
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  int points = 0;
  for (int i = 0; i < cf.size(); ++i) {
    const ContactRegion& region = regions[i];
    for (const Eigen::Vector3d& p : region.points_B) centroid += p;
    points += static_cast<int>(region.points_B.size());
    // A rotation about an axis parallel to the contact normal keeps the contact plane (and
    // the lines and points in it) in place.
    if (r.cross(region.n_B).norm() <= sin_tol) continue;
    if (cf[i].contact_class() == ContactClass::kPlane) return std::nullopt;
    through.insert(through.end(), region.points_B.begin(), region.points_B.end());
  }
  if (through.empty()) return centroid / std::max(points, 1);
  const Eigen::Vector3d c = through.front();
  for (const Eigen::Vector3d& p : through) {
    if ((p - c).cross(r).norm() > on_axis_tol) return std::nullopt;
  }
  return c;
}

}  // namespace

std::optional<Eigen::Vector3d> GuardedMotions::ExactAxisPoint(const ContactFormation& cf,
                                                              const Eigen::Isometry3d& X_BA,
                                                              const Eigen::Vector3d& r_B) const {
  if (cf.empty()) return std::nullopt;
  const std::optional<std::vector<ContactRegion>> regions = Regions(*pair_, cf, X_BA);
  if (!regions) return std::nullopt;
  return AxisPoint(*pair_, cf, *regions, r_B.normalized());
}

std::vector<RigidMotion> GuardedMotions::FreeMotions(const ContactFormation& cf,
                                                     const Eigen::Isometry3d& X_BA,
                                                     const FreeMotionOptions& options) const {
  CFPLAN_THROW_UNLESS(options.min_free_fraction > 0.0 && options.min_free_fraction <= 1.0,
                      "free motions: min_free_fraction ", options.min_free_fraction,
                      " is not in (0, 1]");
  std::vector<RigidMotion> out;
  const std::optional<std::vector<ContactRegion>> regions = Regions(*pair_, cf, X_BA);
  if (!regions) return out;
  const double sin_tol = kParallelContactPlaneSine;
  // Translations: the basis, then the free parts of the faces' normals (toward B's faces, and
  // A's faces moving ahead), in both senses.
  std::vector<Eigen::Vector3d> basis;
  try {
    basis = FreeTranslationDirections(*pair_, cf, X_BA);
  } catch (const InputError&) {
    return out;
  }
  DirectionSet translations(sin_tol, /*up_to_sign=*/false);
  auto add_free = [&](const Eigen::Vector3d& u) {
    Eigen::Vector3d free = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& b : basis) free += u.dot(b) * b;
    if (free.norm() >= options.min_free_fraction) translations.Add(free);
  };
  for (const Eigen::Vector3d& b : basis) {
    translations.Add(b);
    translations.Add(-b);
  }
  if (!basis.empty()) {
    for (const Face& f : pair_->fixed().faces()) add_free(-f.n_P);
    for (const Face& f : pair_->moving().faces()) add_free(X_BA.linear() * f.n_P);
  }
  for (const Eigen::Vector3d& v : translations.directions()) {
    out.push_back(RigidMotion::Translation(v));
  }
  if (!options.rotations || cf.empty()) return out;
  // Rotations about the PCs' axes, and about lines through two point contacts.
  DirectionSet axes(sin_tol, /*up_to_sign=*/true);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < cf.size(); ++i) {
    AddPcAxes(*pair_, cf[i], (*regions)[i], X_BA, &axes);
    if (cf[i].contact_class() == ContactClass::kPoint) points.push_back((*regions)[i].points_B[0]);
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (std::size_t j = i + 1; j < points.size(); ++j) axes.Add(points[j] - points[i]);
  }
  for (const Eigen::Vector3d& r : axes.directions()) {
    const std::optional<Eigen::Vector3d> c = AxisPoint(*pair_, cf, *regions, r);
    if (!c) continue;
    out.push_back(RigidMotion::Rotation(r, *c));
    out.push_back(RigidMotion::Rotation(-r, *c));
  }
  return out;
}

}  // namespace cfplan
