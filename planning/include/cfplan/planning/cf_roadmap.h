#pragma once
/// @file
/// The roadmap of one contact formation (DESIGN.md, "Planning"): nodes are configurations of the
/// CF drawn by the contact sampler (SampleContacts), plus the entry and exit configurations of
/// queries; edges are compliant local paths (PlanCompliantPath) between nearest neighbours under
/// PoseMetric::Distance (translation of A's bounding-box centre + A's bounding radius × rotation
/// angle). Queries are answered lazily: a Boost.Graph Dijkstra search over candidate edges, whose
/// local paths are checked only when they lie on the shortest path, invalid ones removed and the
/// search repeated; the roadmap grows by more samples when entry and exit stay disconnected.
/// Deterministic for a given generator state (no clocks, fixed iteration orders).

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_pair.h"
#include "cfplan/core/random.h"
#include "cfplan/core/typed_index.h"
#include "cfplan/planning/compliant_path.h"
#include "cfplan/sampling/contact_sampler.h"

namespace cfplan {

struct RoadmapNodeTag {};
/// Index of a node of a CfRoadmap: `roadmap.nodes()[id]`, in insertion order.
using RoadmapNodeId = TypedIndex<RoadmapNodeTag>;

/// Sizes and budgets of a CF roadmap.
struct RoadmapOptions {
  /// Samples drawn the first time a query needs the roadmap (split over the known seeds), >= 1.
  int initial_samples = 24;
  /// Samples added each time entry and exit stay disconnected, >= 1.
  int growth_samples = 16;
  /// Largest number of sampled nodes (entry and exit nodes not counted), >= 1.
  int max_samples = 96;
  /// Nearest neighbours each new node is joined to by a candidate edge (k of k-PRM), >= 1.
  int neighbours = 8;
  /// Sampler tries per sample (SampleOptions::max_tries_per_sample), >= 1.
  int max_tries_per_sample = 200;
  /// Resamplings (or convergent iterations) of one hybrid step of the two-PC sampler before the
  /// try is given up and the next try draws a new translation
  /// (SampleOptions::max_hybrid_iterations, whose default is 200), >= 1. Used for the roadmaps'
  /// samples and for the planner's transition samples. In the narrow two-PC CFs of a tight peg
  /// in its hole (a bottom edge on the floor and a vertex on a wall, e.g.) most tries fail: with
  /// 200, six transition samples of such a CF took 0.3-2 s (up to 120,000 resamplings), half the
  /// CPU time of issue 10's Factory tight peg tilted on the plate (seeds 0-49). Over those seeds,
  /// before the sampler's Y step drew only restorations that can be valid, CPU s per plan
  /// median / max: 200: 3.55 / 22.1 (6 over 10 s); 50: 2.44 / 10.0; 20: 2.09 / 11.8; 12: 2.05 /
  /// 8.2; 8: 1.80 / 6.7; 4: 1.96 / 7.5. With that Y step: 200: 3.67 / 18.4; 8: 1.72 / 7.66.
  int max_hybrid_iterations = 8;
  /// The sampler's measure. The configuration measure covers what an insertion starts from (a
  /// face overhanging a rim, a peg base half over the hole): on the cube flat on the L's floor,
  /// roadmap nodes with less than a quarter of the face over the floor are 2-3x as frequent as
  /// under the paper's contact-point measure (RoadmapMeasure test); they differ for f-f, e-f and
  /// f-e CFs only.
  SampleMeasure measure = SampleMeasure::kConfiguration;
  /// Local paths of the edges (resolution, global validity).
  CompliantPathOptions path;
};

/// One end of a roadmap query: a configuration and the CF it satisfies — the roadmap's CF, or a
/// more constrained neighbour of it (a transition configuration on its boundary).
struct RoadmapEnd {
  Eigen::Isometry3d X_BA = Eigen::Isometry3d::Identity();
  ContactFormation cf;
};

/// Counters of a roadmap over all its queries.
struct RoadmapStats {
  /// Sampled nodes and query (entry/exit) nodes.
  int sample_nodes = 0;
  int query_nodes = 0;
  /// Candidate edges, and local paths checked / found invalid.
  int candidate_edges = 0;
  int edges_checked = 0;
  int edges_invalid = 0;
  /// Configurations projected and judged by all local paths.
  long long configurations_checked = 0;
};

/// The sampler's request for `count` samples of `cf` from `seed_X_BA` (a valid configuration of
/// it) under the roadmap options' try budgets and global validity (the measure is the caller's:
/// SampleOptions' default unless set). Used by CfRoadmap and by the planner's transition samples.
SampleOptions RoadmapSampleRequest(const RoadmapOptions& options, const ContactFormation& cf,
                                   const Eigen::Isometry3d& seed_X_BA, int count);

/// The answer to a roadmap query.
struct RoadmapQueryResult {
  /// True when entry and exit were connected.
  bool found = false;
  /// Dense waypoints from entry to exit inclusive (consecutive ones within the resolution); the
  /// interior ones are configurations of the roadmap's CF.
  std::vector<Eigen::Isometry3d> waypoints;
  /// Roadmap nodes along the path (entry first), when found.
  std::vector<RoadmapNodeId> nodes;
  /// Index in `waypoints` of each of `nodes` (0 for the entry, the last index for the exit).
  std::vector<int> node_waypoints;
  /// Why not, when not found.
  std::string message;
};

/// A probabilistic roadmap of one CF, lazily checked (see the file comment).
class CfRoadmap {
 public:
  /// @param pair the parts; must outlive the roadmap.
  /// @param cf the CF, at least one PC.
  /// @param seed_X_BA a valid configuration of `cf` to sample from (e.g. its graph node's seed).
  /// @throws InputError when the CF is empty or an option is out of range.
  CfRoadmap(const ContactPair& pair, ContactFormation cf, const Eigen::Isometry3d& seed_X_BA,
            const RoadmapOptions& options = {});

  /// Connects `entry` to `exit` (DESIGN.md, "Planning"): first the direct local path; else both
  /// ends join the roadmap (sampled, on first use, from the seed and from valid configurations
  /// of the CF found near each end) and the lazy search runs, growing the roadmap up to
  /// max_samples. The query's ends stay in the roadmap as nodes.
  /// @returns the dense path, or found = false with a message (not an exception).
  RoadmapQueryResult Connect(const RoadmapEnd& entry, const RoadmapEnd& exit, RandomGenerator& rng);

  /// Draws `count` samples of the CF from `seed_X_BA` (a valid configuration of it) and adds
  /// them as nodes; returns how many were added (fewer when max_samples is reached or the
  /// sampler gives up).
  int AddSamples(const Eigen::Isometry3d& seed_X_BA, int count, RandomGenerator& rng);

  /// The CF.
  const ContactFormation& cf() const { return cf_; }
  /// Node configurations, in insertion order.
  const std::vector<Eigen::Isometry3d>& nodes() const { return nodes_; }
  int num_nodes() const { return static_cast<int>(nodes_.size()); }
  const RoadmapStats& stats() const { return stats_; }

 private:
  enum class EdgeState { kUnchecked, kValid, kInvalid };
  struct Edge {
    EdgeState state = EdgeState::kUnchecked;
    double length = 0.0;
    std::vector<Eigen::Isometry3d> waypoints;  // from the lower to the higher node, when valid
  };

  RoadmapNodeId AddNode(const Eigen::Isometry3d& X_BA, const ContactFormation& node_cf,
                        bool sample);
  void JoinToNearest(RoadmapNodeId node);
  bool CheckEdge(RoadmapNodeId i, RoadmapNodeId j);
  std::optional<std::vector<RoadmapNodeId>> ShortestPath(RoadmapNodeId from,
                                                         RoadmapNodeId to) const;
  std::vector<Eigen::Isometry3d> SeedsNear(const RoadmapEnd& end, RandomGenerator& rng) const;
  std::pair<RoadmapNodeId, RoadmapNodeId> JoinEnds(const RoadmapEnd& entry, const RoadmapEnd& exit,
                                                   RandomGenerator& rng);
  bool Grow(RoadmapNodeId entry_node, RoadmapNodeId exit_node, RandomGenerator& rng);
  RoadmapQueryResult PathThrough(const RoadmapEnd& entry,
                                 const std::vector<RoadmapNodeId>& nodes) const;

  const ContactPair& pair_;
  ContactFormation cf_;
  RoadmapOptions options_;
  PoseMetric metric_;
  std::vector<Eigen::Isometry3d> nodes_;
  std::vector<ContactFormation> node_cfs_;
  std::vector<Eigen::Isometry3d> sample_seeds_;  // valid configurations to sample from
  std::map<std::pair<RoadmapNodeId, RoadmapNodeId>, Edge> edges_;  // keyed (lower, higher)
  int samples_ = 0;
  bool sampled_ = false;
  RoadmapStats stats_;
};

}  // namespace cfplan
