#include "cfplan/graph/task_graph.h"

#include <algorithm>

#include "cfplan/core/error.h"
#include "cfplan/core/identification.h"
#include "cfplan/core/penetration.h"
#include "cfplan/core/pose.h"
#include "cfplan/core/validity.h"

namespace cfplan {
namespace {

// Walks from a pose in contact and from a pose without contact when `walks` is -1.
constexpr int kWalksFromContact = 4;
constexpr int kWalksFromFree = 16;

// The CF at a task pose, checked: a given CF must hold, a pose without contact must overlap B
// nowhere, a pose in contact must be a valid configuration of its CF.
ContactFormation PoseCf(const ContactPair& pair, const TaskPose& pose, const std::string& label) {
  CFPLAN_THROW_UNLESS(IsRigidTransform(pose.X_BA), label, ": the pose is not a rigid transform");
  const Identification found = Identify(pair, pose.X_BA);
  if (pose.cf) {
    CFPLAN_THROW_UNLESS(found.cf == *pose.cf, label, ": CF '", pose.cf->ToString(),
                        "' does not hold at ", PoseToText(pose.X_BA), " (identified '",
                        found.cf.ToString(), "')");
  }
  if (found.cf.empty()) {
    CFPLAN_THROW_UNLESS(!HasGlobalOverlap(pair, pose.X_BA), label, ": the pose ",
                        PoseToText(pose.X_BA), " has no contact but A overlaps B");
    return found.cf;
  }
  const ValidityReport report = CheckConfiguration(pair, found.cf, pose.X_BA, true);
  CFPLAN_THROW_UNLESS(report.valid, label, ": the pose ", PoseToText(pose.X_BA),
                      " is not a valid configuration of CF '", found.cf.ToString(), "'",
                      report.identified.degenerate.empty() ? "" : " (a degenerate contact)",
                      report.locally_valid ? "" : " (local penetration)",
                      report.locally_valid && !report.globally_valid ? " (overlap)" : "");
  return found.cf;
}

}  // namespace

GraphTask ScenarioGraphTask(const Scenario& scenario) {
  GraphTask task;
  if (scenario.goal.X_BA) task.goal = TaskPose{*scenario.goal.X_BA, scenario.goal.cf};
  if (scenario.start.X_BA) task.start = TaskPose{*scenario.start.X_BA, scenario.start.cf};
  for (const ScenarioState& root : scenario.roots) {
    if (root.X_BA) task.roots.push_back(TaskPose{*root.X_BA, root.cf});
  }
  return task;
}

TaskGraph BuildTaskGraph(const ContactPair& pair, const GraphTask& task, RandomGenerator& rng,
                         const TaskGraphOptions& options) {
  CFPLAN_THROW_UNLESS(options.walks >= -1, "walks: ", options.walks, " is below -1");
  struct Labelled {
    std::string label;
    const TaskPose* pose;
    unsigned role;
  };
  std::vector<Labelled> poses;
  if (task.goal) poses.push_back({"goal", &*task.goal, kGoalRoot});
  if (task.start) poses.push_back({"start", &*task.start, kStartRoot});
  for (std::size_t i = 0; i < task.roots.size(); ++i) {
    poses.push_back({"roots[" + std::to_string(i) + "]", &task.roots[i], kScenarioRoot});
  }
  TaskGraph out;
  for (const Labelled& p : poses) {
    PoseWalks walks;
    walks.label = p.label;
    walks.X_BA = p.pose->X_BA;
    walks.cf = PoseCf(pair, *p.pose, p.label);
    walks.walks = options.walks >= 0 ? options.walks
                                     : (walks.cf.empty() ? kWalksFromFree : kWalksFromContact);
    if (!walks.cf.empty()) out.roots.push_back({walks.cf, walks.X_BA, p.role, false});
    if (walks.walks > 0) {
      LmcSearchOptions lmc = options.lmc;
      lmc.walks = walks.walks;
      walks.lmc = DiscoverLmcCfs(pair, walks.cf, walks.X_BA, rng, lmc);
      for (const GoalCf& g : walks.lmc.cfs) {
        out.roots.push_back({g.cf, g.seed_X_BA, p.role | kGuardedRoot, true});
      }
    }
    const bool reached = !walks.cf.empty() || !walks.lmc.cfs.empty();
    CFPLAN_THROW_UNLESS(reached || p.role != kGoalRoot || options.allow_free_goal, "the ", p.label,
                        " pose ", PoseToText(walks.X_BA),
                        " has no contact and no guarded motion from it (", walks.walks,
                        " walks) reached one; give a goal pose in contact or a goal CF");
    out.walks.push_back(std::move(walks));
  }
  if (out.roots.empty()) {
    CFPLAN_THROW_UNLESS(options.allow_free_goal, "no contact state to grow a graph from: ",
                        poses.empty() ? "the task has no goal, start or root pose"
                                      : "no pose of the task is in contact, and no guarded "
                                        "motion from one reached a contact");
    return out;
  }
  GraphOptions graph = options.graph;
  if (graph.region.distance > 0.0 && graph.region.centres.empty()) {
    if (task.goal) graph.region.centres.push_back(task.goal->X_BA.translation());
    if (task.start) graph.region.centres.push_back(task.start->X_BA.translation());
  }
  out.result = GenerateContactStateGraph(pair, out.roots, rng, graph);
  return out;
}

}  // namespace cfplan
