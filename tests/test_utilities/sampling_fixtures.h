#pragma once
// Test helpers of the sampling module: elements found by geometry (so tests do not depend on
// element numbering), seed poses found by projection plus contact identification, and the
// independent verdict on a batch of samples.

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_pair.h"
#include "cfplan/core/polyhedron.h"
#include "cfplan/core/random.h"

namespace cfplan::sampling_testing {

/// The face of P with outward normal n_P (unit) whose plane contains p_P. Fails the test if none.
ElementRef FaceAt(const Polyhedron& P, const Eigen::Vector3d& n_P, const Eigen::Vector3d& p_P);
/// The vertex of P at p_P.
ElementRef VertexAt(const Polyhedron& P, const Eigen::Vector3d& p_P);
/// The edge of P joining the vertices at p and q.
ElementRef EdgeAt(const Polyhedron& P, const Eigen::Vector3d& p, const Eigen::Vector3d& q);

/// A rotation from axis-angle (angle in degrees).
Eigen::Matrix3d Rot(const Eigen::Vector3d& axis, double degrees);
/// A pose from a rotation and a translation.
Eigen::Isometry3d MakePose(const Eigen::Matrix3d& R, const Eigen::Vector3d& t);

/// A valid configuration of `cf`: `guess` projected onto the CF's constraints, then random
/// perturbations of it (growing) projected, until CheckConfiguration accepts one.
/// @returns true and sets *seed on success.
bool FindSeed(const ContactPair& pair, const ContactFormation& cf, const Eigen::Isometry3d& guess,
              Eigen::Isometry3d* seed, int tries = 2000, std::uint64_t rng_seed = 1);

/// Summary of the independent check of a batch of samples.
struct BatchVerdict {
  int count = 0;
  int invalid = 0;
  std::string first_failure;  // the first invalid sample's identified CF and flags
};
/// Checks every sample with CheckConfiguration (global overlap when `global`).
BatchVerdict CheckBatch(const ContactPair& pair, const ContactFormation& cf,
                        const std::vector<Eigen::Isometry3d>& samples, bool global = false);

/// Samples per validity test: CFPLAN_SAMPLING_TEST_COUNT if set, else `fallback` (a tenth of it in
/// AddressSanitizer builds).
int SamplingTestCount(int fallback = 10000);

/// The fraction of A's face of the f-f PC cf[0] at X_BA that lies over B's face (B's face
/// horizontal, normal +z), on a grid of points over A's face triangles: an overlap measure
/// computed apart from the sampler.
double FootprintOverlapFraction(const ContactPair& pair, const ContactFormation& cf,
                                const Eigen::Isometry3d& X_BA);

}  // namespace cfplan::sampling_testing
