#pragma once
/// @file
/// The one contact model of cfplan (DESIGN.md, "One contact model"): per PC type, in one place,
/// the contact normal, the scalar contact constraints, their residuals at a pose, their Jacobian
/// rows on se(3) and their terms under a rotation about a fixed axis (the a·cos t + b·sin t + c
/// form of the paper's find_angle_range, §3.1). Identification's dofs, the sampler's events,
/// projection onto a CF and the seed search all use it: changing a contact rule is an edit here.
///
/// Every PC is a set of point-on-plane conditions:
///   v-f: A's vertex on B's face plane (1);  e-f: both ends of A's edge on B's face plane (2);
///   f-f: three spanning corners of A's face on B's face plane (3);
///   f-v: B's vertex on A's face plane (1);  f-e: both ends of B's edge on A's face plane (2);
///   e-e-c: the two edges' lines meet (1: their distance along the common normal).

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_pair.h"

namespace cfplan {

/// f(t) = a cos t + b sin t + c: a constraint's value under a rotation of A by t about a fixed
/// axis (paper §3.1).
struct TrigTerms {
  double a = 0.0;
  double b = 0.0;
  double c = 0.0;
  /// Adds n · R(t) x + k, R(t) the rotation by t about the unit axis r (Rodrigues' formula).
  /// @param n, x, r in one frame; x relative to a point of the axis.
  void AddDotRotated(const Eigen::Vector3d& n, const Eigen::Vector3d& x, const Eigen::Vector3d& r,
                     double k) {
    AddDotRotated(n, Rotating(x, r), r.dot(n), k);
  }
  /// The factor x of n · R(t) x with its invariants about the axis r, for many n.
  struct Rotating {
    Rotating(const Eigen::Vector3d& x_in, const Eigen::Vector3d& r)
        : x(x_in), rx(r.dot(x_in)), r_cross_x(r.cross(x_in)) {}
    Eigen::Vector3d x;
    double rx;                  // r · x
    Eigen::Vector3d r_cross_x;  // r × x
  };
  /// The same as AddDotRotated(n, x.x, r, k), given rn = r · n.
  void AddDotRotated(const Eigen::Vector3d& n, const Rotating& x, double rn, double k) {
    // n · R(t) x = n · (x cos t + (r × x) sin t + r (r · x)(1 - cos t)).
    a += n.dot(x.x) - x.rx * rn;
    b += n.dot(x.r_cross_x);
    c += x.rx * rn + k;
  }
  /// f(t).
  double operator()(double t) const;
};

/// One scalar contact constraint of a PC: zero when it holds; a signed distance in model units.
struct ContactConstraint {
  enum class Kind : std::uint8_t {
    kPointOfAOnFaceOfB,  ///< p_A (A's frame) on B's face `face`
    kPointOfBOnFaceOfA,  ///< p_B (B's frame) on A's face `face`
    kLinesMeet,          ///< A's edge `edge_a` and B's edge `edge_b` on crossing lines
  };
  Kind kind = Kind::kPointOfAOnFaceOfB;
  /// kPointOfAOnFaceOfB: the point in A; kPointOfBOnFaceOfA: the point in B.
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  /// The face whose plane the point lies on (of B, then of A).
  FaceIndex face;
  /// kLinesMeet: the two edges.
  EdgeIndex edge_a, edge_b;
};

/// The constraints of `pc` (pose-independent): see the file comment for each type.
/// @throws InputError for a degenerate pair of kinds or an element out of range.
std::vector<ContactConstraint> ConstraintsOf(const ContactPair& pair, const PrincipalContact& pc);

/// The constraints of every PC of `cf`, in PC order.
std::vector<ContactConstraint> ConstraintsOf(const ContactPair& pair, const ContactFormation& cf);

/// The constraint's value at X_BA [model units]: the point's signed distance to the plane
/// (positive on the face's outer side), or the lines' signed distance along u_A × u_B (0 for
/// parallel edges).
double ConstraintResidual(const ContactPair& pair, const ContactConstraint& c,
                          const Eigen::Isometry3d& X_BA);

/// The constraint's gradient with respect to a twist (v, ω) of A, in B, about the point o_B:
/// d residual = row · (v, ω). @param o_B reference point of the twist, in B.
Eigen::Matrix<double, 1, 6> ConstraintJacobianRow(const ContactPair& pair,
                                                  const ContactConstraint& c,
                                                  const Eigen::Isometry3d& X_BA,
                                                  const Eigen::Vector3d& o_B);

/// The constraint's value under a rotation of A by t about the unit axis r_B through c_B:
/// residual(R_t X_BA) = a cos t + b sin t + c exactly for point constraints (for kLinesMeet, up
/// to the normalisation of u_A × u_B, which does not move its roots).
TrigTerms ConstraintRotationTerms(const ContactPair& pair, const ContactConstraint& c,
                                  const Eigen::Isometry3d& X_BA, const Eigen::Vector3d& r_B,
                                  const Eigen::Vector3d& c_B);

/// Unit normal of `pc`'s contact plane at X_BA, pointing out of B (into A's side), in B: B's face
/// normal (v-f, e-f, f-f), minus A's face normal (f-v, f-e), and for e-e-c the normalised
/// u_A × u_B oriented along B's edge normal (or, when that is perpendicular to it within the
/// angular tolerance, against A's edge normal). For parallel edges (no contact plane) B's edge
/// normal.
Eigen::Vector3d ContactNormal(const ContactPair& pair, const PrincipalContact& pc,
                              const Eigen::Isometry3d& X_BA);

/// Stacked residuals of every constraint of `cf` at X_BA, in model units (ConstraintsOf order).
Eigen::VectorXd ContactConstraintResiduals(const ContactPair& pair, const ContactFormation& cf,
                                           const Eigen::Isometry3d& X_BA);

/// Stacked Jacobian rows of every constraint of `cf` at X_BA about o_B (ConstraintsOf order).
Eigen::Matrix<double, Eigen::Dynamic, 6> ContactConstraintJacobian(const ContactPair& pair,
                                                                   const ContactFormation& cf,
                                                                   const Eigen::Isometry3d& X_BA,
                                                                   const Eigen::Vector3d& o_B);

}  // namespace cfplan
