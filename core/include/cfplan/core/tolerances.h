#pragma once
/// @file
/// Every named tolerance of cfplan, with its unit and meaning (CONTRIBUTING.md, Conventions,
/// "Named tolerances"). Length tolerances are relative to a model size (the larger bounding-box
/// diagonal of the two parts) and turned into absolute lengths by `Tolerances::ForScale`.

namespace cfplan {

/// Default contact tolerance, relative to the larger bounding-box diagonal of A and B: two
/// elements closer than this touch; an element deeper than this penetrates.
inline constexpr double kDefaultRelativeContactTolerance = 1e-9;

/// Default import tolerance, relative to the mesh's bounding-box diagonal: vertices closer than
/// this are welded, and a triangle joins a face when its vertices lie within this of the face's
/// plane. Absorbs coordinates printed with few digits: the Factory pegs print metres with 6
/// decimals (1 um on a 51 mm diagonal), which puts bevel vertices up to 0.71 um = 1.4e-5 of the
/// diagonal off their plane, so 1e-5 is too tight; 5e-5 leaves a margin of about 3.
inline constexpr double kDefaultRelativeImportTolerance = 5e-5;

/// Geometric tolerance of `Polyhedron::FromPolygons`, relative to the model's bounding-box
/// diagonal: every vertex of a face must lie within this of the face's fitted plane; a loop point
/// within this of the segment joining its neighbours (in both faces that use it) is a collinear
/// mid-edge point and is dropped; a face whose area is below this times the squared diagonal has
/// zero area.
inline constexpr double kRelativePolyhedronTolerance = 1e-10;

/// Import: triangles whose corners lie within this (relative to the mesh's bounding-box
/// diagonal) of each other's plane are coplanar to rounding ("atoms", like the two halves of a
/// planar quad): they are grouped first and always end up in one face.
inline constexpr double kRelativeImportAtomTolerance = 1e-12;

/// Import: a merged face whose vertices stay farther than this (relative to the diagonal) from its
/// fitted plane after snapping cannot be made planar (a curved surface tessellated finer than the
/// import tolerance); its plane group falls back to its atoms. Well below
/// kRelativePolyhedronTolerance, which the polyhedron then checks.
inline constexpr double kRelativeImportSnapFailure = 1e-12;

/// Default angular tolerance [rad]: two directions closer than this are parallel.
inline constexpr double kDefaultAngularTolerance = 1e-9;

/// Relative singular-value threshold for the rank of a contact-constraint Jacobian
/// (singular values below this times the largest one count as zero).
inline constexpr double kDefaultRankTolerance = 1e-9;

/// Absolute tolerances used by contact predicates for one pair of parts.
struct Tolerances {
  /// Length tolerance [model units]: distances within ±length count as zero.
  double length = 0.0;
  /// Angular tolerance [rad]: directions within this angle are parallel.
  double angle = kDefaultAngularTolerance;
  /// Relative rank threshold for constraint Jacobians (dimensionless).
  double rank = kDefaultRankTolerance;
  /// Model scale [model units] the length tolerance was derived from (larger bbox diagonal).
  double scale = 1.0;

  /// Tolerances for parts of size `scale`.
  /// @param scale larger bounding-box diagonal of the two parts [model units], > 0.
  /// @param relative_length length tolerance relative to `scale`.
  /// @param angle angular tolerance [rad].
  static Tolerances ForScale(double scale,
                             double relative_length = kDefaultRelativeContactTolerance,
                             double angle = kDefaultAngularTolerance) {
    Tolerances t;
    t.scale = scale;
    t.length = relative_length * scale;
    t.angle = angle;
    return t;
  }
};

}  // namespace cfplan
