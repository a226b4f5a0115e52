#pragma once
/// @file
/// Exact classification of a pair of closed, oriented triangles in 3-D as separate, touching or
/// crossing, with one length tolerance (CONTRIBUTING.md, Conventions: predicates). These are the
/// predicates behind the local and global penetration tests (penetration.h).
///
/// Tolerance policy: a signed distance within ±tol counts as zero; "strictly on a side" means
/// farther than tol. Triangles are closed; each has an outward normal given by its vertex order
/// (counter-clockwise seen from outside, as in Face::triangles).

#include <array>
#include <cstdint>

#include <Eigen/Core>

namespace cfplan {

/// How two closed triangles meet.
enum class TriangleContact : std::uint8_t {
  /// Farther apart than the tolerance.
  kSeparate,
  /// Within the tolerance of each other, but the surfaces do not pass through each other: a vertex
  /// or edge on the other triangle, coplanar with opposite normals, edges crossing, or the
  /// "crossing" overlap is no longer than the tolerance.
  kTouching,
  /// The surfaces pass into each other's solid (interiors of the parts overlap near the pair).
  /// Any of:
  /// 1. transversal: each triangle has points strictly on both sides of the other's plane and the
  ///    two intersection segments (on the line where the planes meet) overlap by more than tol;
  /// 2. coplanar (one triangle within tol of the other's plane) with the same normal orientation,
  ///    and the two triangles, each shrunk by tol, overlap with positive area;
  /// 3. dipping: one triangle lies on the inner side (against the outward normal) of the other's
  ///    plane with points strictly inside, and touches the other triangle at a point farther than
  ///    tol inside the other's face boundary edges (see OrientedTriangle::on_face_boundary;
  ///    diagonals count with margin 0) and farther than tol from its vertices (face corners).
  ///    This is the paper's Fig. 5b: an edge of A on a face of B with an adjacent face of A
  ///    dipping below it. It is a crossing of the two solids' surfaces although the two
  ///    triangles only touch.
  kCrossing,
};

/// "separate", "touching" or "crossing".
const char* TriangleContactName(TriangleContact contact);

/// A triangle of a polyhedron face, in a frame F shared by both triangles of a query.
struct OrientedTriangle {
  /// Vertices in F, counter-clockwise about the face's outward normal.
  std::array<Eigen::Vector3d, 3> p_F;
  /// on_face_boundary[i]: the edge from p_F[i] to p_F[(i + 1) % 3] lies on the boundary of its
  /// face (an edge of the polyhedron), rather than being a diagonal of the face's triangulation.
  /// A triangle touching only along or near a diagonal still touches the face's interior.
  std::array<bool, 3> on_face_boundary{{true, true, true}};
};

/// Classifies two closed triangles (see TriangleContact for the exact rules).
///
/// Rule 1 asks for an overlap longer than tol so that edges meeting end to end (an e-e-c
/// contact, with rounding noise) stay touching. A consequence: the tip of a sharp cone of faces
/// (half-angle phi) pushed a depth d into a face crosses only once its sections, of length about
/// 2 d tan(phi), exceed tol; for a cube's corner pointing down that is d > ~0.4 tol.
/// @param a, b triangles in the same frame; a zero-area triangle never crosses.
/// @param tolerance length tolerance [model units], >= 0.
TriangleContact ClassifyTrianglePair(const OrientedTriangle& a, const OrientedTriangle& b,
                                     double tolerance);

/// True when ClassifyTrianglePair(a, b, tolerance) is kCrossing; the same rules, without the
/// distance computation that only tells touching from separate (penetration tests need only
/// this verdict).
bool TrianglesCross(const OrientedTriangle& a, const OrientedTriangle& b, double tolerance);

/// TrianglesCross with the triangles' unit normals given (for callers that hold them: a mesh's
/// triangle normals, rotated with the part). n_a and n_b must be the normals of a and b from their
/// vertex order (up to rounding), or zero for a zero-area triangle.
bool TrianglesCross(const OrientedTriangle& a, const Eigen::Vector3d& n_a,
                    const OrientedTriangle& b, const Eigen::Vector3d& n_b, double tolerance);

/// The unit normal of triangle t from its vertex order (counter-clockwise), or zero for a
/// zero-area triangle: the normal TrianglesCross uses.
Eigen::Vector3d TriangleUnitNormal(const std::array<Eigen::Vector3d, 3>& t);

/// Euclidean distance between two closed triangles in the same frame (0 when they intersect).
double TriangleDistance(const std::array<Eigen::Vector3d, 3>& a,
                        const std::array<Eigen::Vector3d, 3>& b);

/// The point of the closed triangle t closest to p, and the feature it lies on.
struct TriangleClosestPoint {
  Eigen::Vector3d point;
  /// 0: the interior; 1 + k: side k (from t[k] to t[(k + 1) % 3]); 4 + k: vertex k.
  int feature = 0;
};

/// The point of t closest to p (Voronoi regions, after Ericson, Real-Time Collision Detection,
/// §5.1.5); a zero-area triangle is treated as its three sides.
TriangleClosestPoint ClosestPointOnTriangle(const Eigen::Vector3d& p,
                                            const std::array<Eigen::Vector3d, 3>& t);

/// Euclidean distance from point p to the closed triangle t (both in the same frame).
double PointTriangleDistance(const Eigen::Vector3d& p, const std::array<Eigen::Vector3d, 3>& t);

/// Euclidean distance between the closed segments [p0, p1] and [q0, q1].
double SegmentSegmentDistance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                              const Eigen::Vector3d& q0, const Eigen::Vector3d& q1);

}  // namespace cfplan
