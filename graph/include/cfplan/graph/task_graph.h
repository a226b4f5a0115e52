#pragma once
/// @file
/// The contact-state graph of a task (DESIGN.md, "Contact-state graph", step 1): its roots are
/// the goal CF, the start CF, the scenario's extra roots, and the CFs that guarded motions from
/// those poses reach (also from a pose without contact). The one policy by which `cfplan graph`,
/// `cfplan plan` (through GeneratePlanningGraph) and the Python bindings build their graphs.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_pair.h"
#include "cfplan/core/random.h"
#include "cfplan/core/scenario.h"
#include "cfplan/graph/contact_state_graph.h"
#include "cfplan/graph/lmc_discovery.h"

namespace cfplan {

/// A pose of the task, in contact or free, with the CF that holds there when it is given.
struct TaskPose {
  /// ^B T_A.
  Eigen::Isometry3d X_BA = Eigen::Isometry3d::Identity();
  /// The CF at X_BA when given (it must hold there); else the CF identified at X_BA.
  std::optional<ContactFormation> cf;
};

/// The poses a task graph grows from.
struct GraphTask {
  /// The goal: its CF is a goal root, and the CFs guarded motions from it reach are goal roots.
  std::optional<TaskPose> goal;
  /// The start, likewise start roots.
  std::optional<TaskPose> start;
  /// Further poses (a scenario's `roots`), likewise scenario roots.
  std::vector<TaskPose> roots;
};

/// The task of a scenario: its goal and start (when they have a pose) and its roots.
GraphTask ScenarioGraphTask(const Scenario& scenario);

/// Options of BuildTaskGraph.
struct TaskGraphOptions {
  /// Guarded-motion walks (DiscoverLmcCfs) from each pose of the task, >= -1; -1: 16 from a pose
  /// without contact, 4 from a pose in contact.
  int walks = -1;
  /// Budget of each walk (its `walks` is replaced by the count above).
  LmcSearchOptions lmc;
  /// A goal pose without contact from which no walk reaches a contact: false (cfplan graph)
  /// throws InputError; true (the planner, which reaches such a goal by a free motion) goes on
  /// without goal roots, and returns an empty graph when there is no root at all.
  bool allow_free_goal = false;
  /// The generator's options. When `graph.region.distance` > 0 and it has no centres, A's origin
  /// at the goal and at the start are used.
  GraphOptions graph;
};

/// The guarded-motion walks from one pose of the task.
struct PoseWalks {
  /// "goal", "start" or "roots[i]".
  std::string label;
  /// The pose and the CF there (empty without contact).
  Eigen::Isometry3d X_BA = Eigen::Isometry3d::Identity();
  ContactFormation cf;
  /// Walks run, and what they found.
  int walks = 0;
  LmcSearchResult lmc;
};

/// A task's graph, its roots and how they were found.
struct TaskGraph {
  /// The roots in the order given to the generator (goal, start, roots; each pose's own CF
  /// before the CFs its walks reached).
  std::vector<GraphRoot> roots;
  /// The walks from each pose, in that order.
  std::vector<PoseWalks> walks;
  GraphResult result;
};

/// Roots from the task's poses, then GenerateContactStateGraph from them. Roots reached by
/// walks have their seeds pushed inside their CFs; the given poses are kept as seeds.
/// Deterministic for a given generator state (the walks draw from `rng`, then the generator
/// draws one value).
/// @throws InputError naming the pose ("goal", "start", "roots[i]") when a given CF does not
///         hold at its pose, a pose without contact overlaps B, a pose in contact is not a valid
///         configuration of its CF, the goal has no contact and no walk reaches one (unless
///         allowed), there is no root at all (unless allowed), or an option is out of range.
TaskGraph BuildTaskGraph(const ContactPair& pair, const GraphTask& task, RandomGenerator& rng,
                         const TaskGraphOptions& options = {});

}  // namespace cfplan
