#pragma once
// The functions of Ji & Xiao (2000) §3 under the paper's names (STYLE: UpperCamel), and the
// projection sampler used beyond the paper. Internal to cfplan_sampling; the public entry point is
// SampleContacts (contact_sampler.h).

#include <array>
#include <map>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_pair.h"
#include "cfplan/core/random.h"
#include "cfplan/sampling/contact_sampler.h"
#include "contact_events.h"
#include "guarded_restoration.h"
#include "sampling_geometry.h"

namespace cfplan::sampling_internal {

// State shared by the paper's functions during one request: the tables and event contexts,
// kept for the whole request, and the state of the chain of samples being drawn (its generator,
// counters and adaptive sizes), reset by StartChain.
struct SamplerState {
  SamplerState(const ContactPair& pair, const SampleOptions& request);
  // Starts a chain of samples drawn with `chain_rng`: the counters, the adaptive sizes and
  // last_rejected back to their initial values.
  void StartChain(const RandomGenerator& chain_rng);

  const ContactPair& pair;
  const SampleOptions& request;
  RandomGenerator rng;  // the chain's
  SampleStats stats;    // the chain's
  PolyhedronTables tables_A, tables_B;
  EventContext events;  // no exclusions
  double limit = 0.0;   // longest translation worth considering [model units]
  // Projection sampler's adaptive perturbation sizes.
  double projection_translation = 0.0;
  double projection_rotation = 0.0;
  // True when the previous candidate was rejected: the next single-PC draw then translates
  // within the computed event-free range along a random direction of the contact plane instead
  // of the paper's global trans_1PC (keeps tight fits, e.g. a peg in a hole, sampleable).
  bool last_rejected = false;

  // Independent validity verdict (contact identification and penetration tests).
  bool IsValid(const Eigen::Isometry3d& X_BA) const;
  // The event context anchored on `anchor1` and `anchor2` (each optional), ignoring every pair
  // touching the closure of `exclude` (both of its elements) and of `exclude_b`'s element of B.
  // Built once per request and kept (closures are computed once, not per sample).
  const EventContext& Events(const PrincipalContact* anchor1,
                             const PrincipalContact* anchor2 = nullptr,
                             const PrincipalContact* exclude = nullptr,
                             const PrincipalContact* exclude_b = nullptr);
  PcGeometry Geometry(const PrincipalContact& pc, const Eigen::Isometry3d& X_BA);

 private:
  std::map<std::array<ElementRef, 8>, EventContext> contexts_;  // Events(), by its arguments
};

// A candidate and whether it was already checked valid (by a hybrid step).
struct Candidate {
  Eigen::Isometry3d X_BA;
  bool validated = false;
  // Reached from a valid configuration by motions bounded by computed event-free ranges only.
  bool by_construction = false;
};

// §3.1: a random configuration of the single-PC CF {pc} from a valid configuration.
std::optional<Candidate> RandomSample1PC(SamplerState& s, const Eigen::Isometry3d& X_seed,
                                         const PrincipalContact& pc);
// §3.1: translates A so that a random point of uA meets a random point of uB; returns the pose
// and the meeting point (in B).
Eigen::Isometry3d Trans1PC(SamplerState& s, const Eigen::Isometry3d& X_BA,
                           const PrincipalContact& pc, Eigen::Vector3d* p_meet_B);
// True for the PC types whose trans_1PC depends on the measure (f-f, e-f, f-e).
bool MeasureMatters(const PrincipalContact& pc);
// trans_1PC under SampleMeasure::kConfiguration: a translation in the contact plane, uniform over
// a box holding every translation at which the PC's elements meet (the caller rejects the ones
// at which they do not).
Eigen::Isometry3d UniformTrans1PC(SamplerState& s, const Eigen::Isometry3d& X_BA,
                                  const PrincipalContact& pc);
// §3.1: rotation about the contact point through each rotational dof of the PC.
Eigen::Isometry3d Rotate1PC(SamplerState& s, const Eigen::Isometry3d& X_BA,
                            const PrincipalContact& pc, const Eigen::Vector3d& p_contact_B);
// §3.1: the l-th rotation axis (l = 1, 2, 3) of a single PC at X_BA, through the contact point.
Eigen::Vector3d GetAxis(SamplerState& s, const Eigen::Isometry3d& X_BA, int l,
                        const PrincipalContact& pc, const Eigen::Vector3d& previous_axis_B);
// §3.1: the rotation interval about the axis that creates no new contact and no penetration.
Interval FindAngleRange(const EventContext& events, const Eigen::Isometry3d& X_BA,
                        const Eigen::Vector3d& r_B, const Eigen::Vector3d& c_B);

// Kinds of two-PC CFs (paper §2.2 and Table 1).
enum class TwoPcKind {
  kParallelTwoPoints,    // CP1 || CP2, two point PCs: rotations X, Z
  kParallelCollinear,    // CP1 || CP2, collinear contact points/lines: X, Z
  kParallelOther,        // CP1 || CP2, otherwise: X
  kTwoPlanes,            // non-parallel CPs: no rotation
  kLinePlane,            // no rotation
  kTwoNonParallelLines,  // no rotation
  kPointPlane,           // X
  kTwoParallelLines,     // Y
  kPointLine,            // X, Y
  kTwoPoints,            // X, Y, Z
};

// Classifies {pc1, pc2} at X_BA (pc1 the PC with fewer dofs).
TwoPcKind ClassifyTwoPc(SamplerState& s, const Eigen::Isometry3d& X_BA, const PrincipalContact& pc1,
                        const PrincipalContact& pc2);

// §3.2: a random configuration of {pc1, pc2} from a valid configuration.
std::optional<Candidate> RandomSample2PC(SamplerState& s, const Eigen::Isometry3d& X_seed,
                                         const PrincipalContact& pc1, const PrincipalContact& pc2);
// §3.2: random translation along unit v_B within FindTransRange; beyond the paper, also over
// the PCs' regions sliding across convex rims (those values checked, redrawn when invalid).
Candidate Trans2PC(SamplerState& s, const Eigen::Isometry3d& X_BA, const Eigen::Vector3d& v_B,
                   const PrincipalContact& pc1, const PrincipalContact& pc2);
// §3.2: translations along v_B keeping both PCs and creating no new contact.
Interval FindTransRange(const EventContext& events, const Eigen::Isometry3d& X_BA,
                        const Eigen::Vector3d& v_B, double limit);
// §3.2, the Y step at X: its motion (translation along v on CP1, then the rotation that restores
// PC2) and the translations after which that rotation can restore PC2.
struct YStep {
  GuardedRestoration motion;
  std::vector<Segment> restorable;
};
YStep PrepareYStep(SamplerState& s, const Eigen::Isometry3d& X, const PrincipalContact& pc1,
                   const PrincipalContact& pc2);
// §3.2: one rotational variable about X (l = 1), Y (l = 2, combined with a translation) or
// Z (l = 3). Returns nullopt when the hybrid step found no valid value within its budget.
std::optional<Candidate> Rotate1Dof(SamplerState& s, int l, const Candidate& C,
                                    const PrincipalContact& pc1, const PrincipalContact& pc2);

// Beyond the paper: random perturbation of X_prev projected onto the CF's constraint manifold.
std::optional<Candidate> ProjectionSample(SamplerState& s, const Eigen::Isometry3d& X_prev,
                                          const ContactFormation& cf);

}  // namespace cfplan::sampling_internal
