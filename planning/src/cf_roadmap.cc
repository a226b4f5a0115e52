#include "cfplan/planning/cf_roadmap.h"

#include <algorithm>
#include <limits>
#include <tuple>

#include "cfplan/core/error.h"
#include "cfplan/core/logging.h"
#include "cfplan/sampling/contact_sampler.h"
#include "cfplan/sampling/seed_search.h"
#include "weighted_graph.h"

namespace cfplan {

SampleOptions RoadmapSampleRequest(const RoadmapOptions& options, const ContactFormation& cf,
                                   const Eigen::Isometry3d& seed_X_BA, int count) {
  SampleOptions request;
  request.cf = cf;
  request.seed_X_BA = seed_X_BA;
  request.count = count;
  request.max_tries_per_sample = options.max_tries_per_sample;
  request.max_hybrid_iterations = options.max_hybrid_iterations;
  request.globally_valid = options.path.check_global;
  return request;
}

CfRoadmap::CfRoadmap(const ContactPair& pair, ContactFormation cf,
                     const Eigen::Isometry3d& seed_X_BA, const RoadmapOptions& options)
    : pair_(pair), cf_(std::move(cf)), options_(options), metric_(pair) {
  CFPLAN_THROW_UNLESS(!cf_.empty(), "roadmap: the CF is empty (no contact)");
  CFPLAN_THROW_UNLESS(options_.initial_samples >= 1 && options_.growth_samples >= 1 &&
                          options_.max_samples >= 1 && options_.neighbours >= 1 &&
                          options_.max_tries_per_sample >= 1 && options_.max_hybrid_iterations >= 1,
                      "roadmap: initial_samples ", options_.initial_samples, ", growth_samples ",
                      options_.growth_samples, ", max_samples ", options_.max_samples,
                      ", neighbours ", options_.neighbours, ", max_tries_per_sample ",
                      options_.max_tries_per_sample, " and max_hybrid_iterations ",
                      options_.max_hybrid_iterations, " must all be >= 1");
  sample_seeds_.push_back(seed_X_BA);
}

RoadmapNodeId CfRoadmap::AddNode(const Eigen::Isometry3d& X_BA, const ContactFormation& node_cf,
                                 bool sample) {
  nodes_.push_back(X_BA);
  node_cfs_.push_back(node_cf);
  if (sample) {
    ++samples_;
    ++stats_.sample_nodes;
  } else {
    ++stats_.query_nodes;
  }
  const RoadmapNodeId node(num_nodes() - 1);
  JoinToNearest(node);
  return node;
}

void CfRoadmap::JoinToNearest(RoadmapNodeId node) {
  std::vector<std::pair<double, RoadmapNodeId>> by_distance;
  by_distance.reserve(nodes_.size());
  for (RoadmapNodeId other(0); other < num_nodes(); ++other) {
    if (other == node) continue;
    by_distance.emplace_back(metric_.Distance(nodes_[node], nodes_[other]), other);
  }
  const int k = std::min<int>(options_.neighbours, static_cast<int>(by_distance.size()));
  std::partial_sort(by_distance.begin(), by_distance.begin() + k, by_distance.end());
  for (int n = 0; n < k; ++n) {
    const auto key = std::minmax(node, by_distance[n].second);
    auto [it, added] = edges_.try_emplace({key.first, key.second});
    if (added) {
      it->second.length = by_distance[n].first;
      ++stats_.candidate_edges;
    }
  }
}

int CfRoadmap::AddSamples(const Eigen::Isometry3d& seed_X_BA, int count, RandomGenerator& rng) {
  count = std::min(count, options_.max_samples - samples_);
  if (count <= 0) return 0;
  SampleOptions request = RoadmapSampleRequest(options_, cf_, seed_X_BA, count);
  request.measure = options_.measure;
  const SampleResult result = SampleContacts(pair_, request, rng);
  if (result.status != SampleStatus::kOk) {
    Logger().debug("roadmap {}: sampler: {} ({})", cf_.ToString(), SampleStatusName(result.status),
                   result.message);
  }
  for (const Eigen::Isometry3d& X : result.samples) AddNode(X, cf_, true);
  return static_cast<int>(result.samples.size());
}

std::vector<Eigen::Isometry3d> CfRoadmap::SeedsNear(const RoadmapEnd& end,
                                                    RandomGenerator& rng) const {
  if (end.cf == cf_) return {end.X_BA};
  SeedSearchOptions search;
  search.parent_samples = 0;
  search.globally_valid = options_.path.check_global;
  const SeedSearchResult found = FindSeedNear(pair_, {end.X_BA}, cf_, rng, search);
  if (!found.seed) return {};
  return {*found.seed};
}

bool CfRoadmap::CheckEdge(RoadmapNodeId i, RoadmapNodeId j) {
  Edge& edge = edges_.at({i, j});
  if (edge.state != EdgeState::kUnchecked) return edge.state == EdgeState::kValid;
  CompliantPathRequest request;
  request.cf = cf_;
  request.X_start = nodes_[i];
  request.start_cf = node_cfs_[i];
  request.X_end = nodes_[j];
  request.end_cf = node_cfs_[j];
  CompliantPathResult path = PlanCompliantPath(pair_, request, options_.path);
  ++stats_.edges_checked;
  stats_.configurations_checked += path.checks;
  if (path.ok()) {
    edge.state = EdgeState::kValid;
    edge.waypoints = std::move(path.waypoints);
    return true;
  }
  edge.state = EdgeState::kInvalid;
  ++stats_.edges_invalid;
  return false;
}

std::optional<std::vector<RoadmapNodeId>> CfRoadmap::ShortestPath(RoadmapNodeId from,
                                                                  RoadmapNodeId to) const {
  using Graph = planning_internal::WeightedGraph;
  Graph graph(nodes_.size());
  for (const auto& [key, edge] : edges_) {
    if (edge.state == EdgeState::kInvalid) continue;
    // Configurations of neighbour CFs (other queries' ends) are ends, never passed through.
    const auto foreign = [&](RoadmapNodeId n) {
      return n != from && n != to && node_cfs_[n] != cf_;
    };
    if (foreign(key.first) || foreign(key.second)) continue;
    boost::add_edge(key.first, key.second, edge.length, graph);
  }
  return planning_internal::ShortestPath(graph, from, to);
}

// Adds both ends as nodes and samples from the seed (first use) and from configurations of the
// CF near both ends; returns the ends' nodes.
std::pair<RoadmapNodeId, RoadmapNodeId> CfRoadmap::JoinEnds(const RoadmapEnd& entry,
                                                            const RoadmapEnd& exit,
                                                            RandomGenerator& rng) {
  std::vector<Eigen::Isometry3d> seeds;
  if (!sampled_) seeds = sample_seeds_;
  for (const RoadmapEnd* end : {&entry, &exit}) {
    for (const Eigen::Isometry3d& X : SeedsNear(*end, rng)) {
      seeds.push_back(X);
      sample_seeds_.push_back(X);
    }
  }
  const RoadmapNodeId entry_node = AddNode(entry.X_BA, entry.cf, false);
  const RoadmapNodeId exit_node = AddNode(exit.X_BA, exit.cf, false);
  const int per_seed = std::max(1, (sampled_ ? options_.growth_samples : options_.initial_samples) /
                                       std::max<int>(1, static_cast<int>(seeds.size())));
  sampled_ = true;
  for (const Eigen::Isometry3d& seed : seeds) AddSamples(seed, per_seed, rng);
  // The ends joined the roadmap before these samples existed: join them to their nearest again.
  JoinToNearest(entry_node);
  JoinToNearest(exit_node);
  return {entry_node, exit_node};
}

// Grows from a random sampled node (or a seed): the sampler's chain explores the CF. Returns
// false when no sample was added (max_samples reached, or the sampler gave up).
bool CfRoadmap::Grow(RoadmapNodeId entry_node, RoadmapNodeId exit_node, RandomGenerator& rng) {
  const int before = samples_;
  if (samples_ < options_.max_samples) {
    std::vector<RoadmapNodeId> sampled;
    for (RoadmapNodeId n(0); n < num_nodes(); ++n) {
      if (node_cfs_[n] == cf_) sampled.push_back(n);
    }
    const Eigen::Isometry3d from = sampled.empty()
                                       ? sample_seeds_[rng.UniformIndex(sample_seeds_.size())]
                                       : nodes_[sampled[rng.UniformIndex(sampled.size())]];
    AddSamples(from, options_.growth_samples, rng);
    JoinToNearest(entry_node);
    JoinToNearest(exit_node);
  }
  return samples_ != before;
}

// The dense path along `nodes` (entry first), whose edges are all valid.
RoadmapQueryResult CfRoadmap::PathThrough(const RoadmapEnd& entry,
                                          const std::vector<RoadmapNodeId>& nodes) const {
  RoadmapQueryResult result;
  result.found = true;
  result.nodes = nodes;
  result.waypoints.push_back(entry.X_BA);
  result.node_waypoints.push_back(0);
  for (std::size_t n = 1; n < nodes.size(); ++n) {
    const RoadmapNodeId a = nodes[n - 1];
    const RoadmapNodeId b = nodes[n];
    const std::vector<Eigen::Isometry3d>& w = edges_.at(std::minmax(a, b)).waypoints;
    if (a < b) {
      result.waypoints.insert(result.waypoints.end(), w.begin() + 1, w.end());
    } else {
      result.waypoints.insert(result.waypoints.end(), w.rbegin() + 1, w.rend());
    }
    result.node_waypoints.push_back(static_cast<int>(result.waypoints.size()) - 1);
  }
  Logger().debug(
      "roadmap {}: connected through {} nodes, {} waypoints ({} nodes, {} edges "
      "checked, {} invalid)",
      cf_.ToString(), nodes.size(), result.waypoints.size(), num_nodes(), stats_.edges_checked,
      stats_.edges_invalid);
  return result;
}

RoadmapQueryResult CfRoadmap::Connect(const RoadmapEnd& entry, const RoadmapEnd& exit,
                                      RandomGenerator& rng) {
  RoadmapQueryResult result;
  CompliantPathRequest direct;
  direct.cf = cf_;
  direct.X_start = entry.X_BA;
  direct.start_cf = entry.cf;
  direct.X_end = exit.X_BA;
  direct.end_cf = exit.cf;
  CompliantPathResult path = PlanCompliantPath(pair_, direct, options_.path);
  stats_.configurations_checked += path.checks;
  if (path.ok()) {
    result.found = true;
    result.waypoints = std::move(path.waypoints);
    return result;
  }
  if (path.status == CompliantPathStatus::kEndpointInvalid) {
    result.message = "roadmap " + cf_.ToString() + ": " + path.message;
    return result;
  }

  const auto [entry_node, exit_node] = JoinEnds(entry, exit, rng);
  while (true) {
    const std::optional<std::vector<RoadmapNodeId>> nodes = ShortestPath(entry_node, exit_node);
    if (!nodes) {
      if (!Grow(entry_node, exit_node, rng)) {
        result.message =
            internal::StrCat("roadmap ", cf_.ToString(), ": entry and exit not ", "connected with ",
                             samples_, " samples (", stats_.edges_invalid, " of ",
                             stats_.edges_checked, " local paths invalid)");
        return result;
      }
      continue;
    }
    bool valid = true;
    for (std::size_t n = 1; n < nodes->size() && valid; ++n) {
      const auto key = std::minmax((*nodes)[n - 1], (*nodes)[n]);
      valid = CheckEdge(key.first, key.second);
    }
    if (valid) return PathThrough(entry, *nodes);
  }
}

}  // namespace cfplan
