#pragma once
// The JSON document of `cfplan graph` (written by --out, read back by --load) and the text and
// JSON forms of its --stats.

#include <string>

#include <nlohmann/json.hpp>

#include "cfplan/graph/contact_state_graph.h"
#include "cfplan/graph/graph_stats.h"
#include "cfplan/graph/task_graph.h"

namespace cfplan::app {

/// "goal", "start", "scenario", "guarded" for each flag set, in that order.
nlohmann::json RolesJson(unsigned roles);

/// The graph part of the document: nodes (id, cf, types, dof, seed, goal, roles, depth,
/// margin), edges (parent, child, kind, step, from, to), candidates, unseeded (count),
/// unseeded_candidates, truncated, cut_by, counters.
nlohmann::json GraphResultJson(const GraphResult& result);

/// The roots and the walks of a task graph: `roots` [{cf, pose, roles}] and `walks`
/// [{label, cf, pose, walks, motions, kept, cfs: [{cf, pose}]}].
nlohmann::json TaskRootsJson(const TaskGraph& task);

/// A graph document read back: nodes, edges and unseeded candidates as GraphResultJson wrote
/// them (CFs are parsed without the parts: indices are not checked), and the contact tolerance
/// the document records (0 when absent).
struct LoadedGraph {
  GraphResult result;
  double contact_tolerance = 0.0;
  std::string scenario;
};

/// Reads a graph document.
/// @throws InputError naming the file and the key for unreadable JSON, a missing key or a value
///         of the wrong type or out of range.
LoadedGraph LoadGraphDocument(const std::string& path);

/// The stats as text (one line per count) and as JSON.
std::string GraphStatsText(const GraphStats& stats, const GraphResult& result,
                           double contact_tolerance);
nlohmann::json GraphStatsJson(const GraphStats& stats, const GraphResult& result);

}  // namespace cfplan::app
