// `cfplan bench plan SCENARIO [--runs N] [--time-budget T] [--start-pose P] [--goal-pose P]
//  [--log FILE] [--json]`: cfplan's planner (compliant when the scenario says so or with
// --compliant) and, in the same process on the same start, goal and time budget, OMPL's
// RRTConnect in free SE(3) — what a user would reach for otherwise — with exact collision
// checking. Per planner: success rate, median and 90th-percentile time, path length, CFs in the
// sequence; and OMPL's benchmark log format (--log) for ompl_benchmark_statistics and Planner
// Arena. Not part of the library's API: benchmark code lives here.

#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <memory>
#include <sstream>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/config.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "cfplan/core/atomic_file.h"
#include "cfplan/core/identification.h"
#include "cfplan/core/penetration.h"
#include "cfplan/core/pose.h"
#include "cfplan/core/scenario.h"
#include "cfplan/planning/contact_planner.h"
#include "cfplan/planning/scenario_plan_pose.h"
#include "cli_common.h"
#include "command_registry.h"
#include "progress_bar.h"

namespace cfplan::app {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

// CPU time of this process [s]: the machine may be shared; both planners run on one thread.
double CpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// One run of one planner.
struct Run {
  bool solved = false;
  double seconds = 0.0;
  // Sum of PoseMetric distances between consecutive poses [model units] (solved runs).
  double length = 0.0;
  // CFs passed (consecutive distinct CFs along the path at the resolution, the empty CF counted).
  int cfs = 0;
  // Poses of the path at the resolution.
  int poses = 0;
};

struct PlannerRuns {
  std::string name;
  std::string settings;  // one "name = value" line per setting
  std::vector<Run> runs;
};

double Quantile(std::vector<double> values, double q) {
  if (values.empty()) return std::nan("");
  std::sort(values.begin(), values.end());
  const double at = q * static_cast<double>(values.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(at));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (at - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

double PathLength(const PoseMetric& metric, const std::vector<Eigen::Isometry3d>& poses) {
  double length = 0.0;
  for (std::size_t i = 1; i < poses.size(); ++i) length += metric.Distance(poses[i - 1], poses[i]);
  return length;
}

// Consecutive distinct CFs identified along `poses`, each pair of consecutive poses filled in at
// the resolution.
int CfsAlong(const ContactPair& pair, const std::vector<Eigen::Isometry3d>& poses,
             const PathResolution& resolution) {
  const PoseMetric metric(pair);
  int count = 0;
  std::optional<ContactFormation> last;
  const auto visit = [&](const Eigen::Isometry3d& X) {
    const ContactFormation cf = Identify(pair, X).cf;
    if (!last || *last != cf) ++count;
    last = cf;
  };
  if (!poses.empty()) visit(poses.front());
  for (std::size_t i = 1; i < poses.size(); ++i) {
    const int steps = metric.StepsNeeded(poses[i - 1], poses[i], resolution);
    for (int k = 1; k <= steps; ++k) {
      visit(metric.Interpolate(poses[i - 1], poses[i], static_cast<double>(k) / steps));
    }
  }
  return count;
}

Eigen::Isometry3d PoseOf(const ob::State* state) {
  const auto* s = state->as<ob::SE3StateSpace::StateType>();
  const ob::SO3StateSpace::StateType& r = s->rotation();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(s->getX(), s->getY(), s->getZ());
  return X;
}

void SetState(const Eigen::Isometry3d& X, ob::State* state) {
  auto* s = state->as<ob::SE3StateSpace::StateType>();
  const Eigen::Quaterniond q(X.linear());
  s->setXYZ(X.translation().x(), X.translation().y(), X.translation().z());
  s->rotation().w = q.w();
  s->rotation().x = q.x();
  s->rotation().y = q.y();
  s->rotation().z = q.z();
}

// OMPL's RRTConnect in SE(3). A state is valid when A and B do not overlap (HasGlobalOverlap:
// the parts' triangle hierarchies propose triangle pairs, classified exactly so that touching is
// allowed; FCL's mesh collision would report the start and goal, which touch, as colliding).
class RrtConnectBaseline {
 public:
  RrtConnectBaseline(const ContactPair& pair, const Eigen::Isometry3d& X_start,
                     const Eigen::Isometry3d& X_goal, const PathResolution& resolution)
      : pair_(pair), resolution_(resolution), space_(std::make_shared<ob::SE3StateSpace>()) {
    // Where A's origin may go: B's box grown by A's diagonal, and the start and goal.
    Eigen::AlignedBox3d box = pair.fixed().bounding_box();
    box.extend(X_start.translation());
    box.extend(X_goal.translation());
    const double margin = pair.moving().diagonal();
    ob::RealVectorBounds bounds(3);
    for (int i = 0; i < 3; ++i) {
      bounds.setLow(i, box.min()(i) - margin);
      bounds.setHigh(i, box.max()(i) + margin);
    }
    space_->setBounds(bounds);
    // Rotations weighted by A's bounding radius, as cfplan's metric: the same motion costs the
    // same at any scale.
    space_->setSubspaceWeight(1, PoseMetric(pair).bounding_radius());
    setup_ = std::make_unique<og::SimpleSetup>(space_);
    setup_->setStateValidityChecker(
        [this](const ob::State* state) { return !HasGlobalOverlap(pair_, PoseOf(state)); });
    // Motions checked at cfplan's translation step.
    setup_->getSpaceInformation()->setStateValidityCheckingResolution(
        resolution.max_translation_step / space_->getMaximumExtent());
    ob::ScopedState<ob::SE3StateSpace> start(space_), goal(space_);
    SetState(X_start, start.get());
    SetState(X_goal, goal.get());
    setup_->setStartAndGoalStates(start, goal);
    setup_->setPlanner(std::make_shared<og::RRTConnect>(setup_->getSpaceInformation()));
    setup_->setup();
  }

  std::string Settings() const {
    std::ostringstream text;
    text << "range = " << setup_->getPlanner()->as<og::RRTConnect>()->getRange() << "\n"
         << "longest_valid_segment_fraction = "
         << setup_->getSpaceInformation()->getStateValidityCheckingResolution();
    return text.str();
  }

  Run Solve(double budget_seconds) {
    setup_->clear();
    Run run;
    const double t0 = CpuSeconds();
    // The budget is CPU time, as the times reported: on a shared machine a wall-clock budget
    // would stop RRTConnect after a fraction of it.
    const ob::PlannerStatus status = setup_->solve(ob::PlannerTerminationCondition(
        [t0, budget_seconds] { return CpuSeconds() - t0 >= budget_seconds; }));
    run.seconds = CpuSeconds() - t0;
    run.solved = status == ob::PlannerStatus::EXACT_SOLUTION;
    if (run.solved) {
      std::vector<Eigen::Isometry3d> poses;
      for (const ob::State* s : setup_->getSolutionPath().getStates()) poses.push_back(PoseOf(s));
      run.length = PathLength(PoseMetric(pair_), poses);
      run.cfs = CfsAlong(pair_, poses, resolution_);
      const PoseMetric metric(pair_);
      run.poses = 1;
      for (std::size_t i = 1; i < poses.size(); ++i) {
        run.poses += metric.StepsNeeded(poses[i - 1], poses[i], resolution_);
      }
    }
    return run;
  }

 private:
  const ContactPair& pair_;
  PathResolution resolution_;
  std::shared_ptr<ob::SE3StateSpace> space_;
  std::unique_ptr<og::SimpleSetup> setup_;
};

std::string Fixed(double value, int digits) {
  if (!std::isfinite(value)) return "-";
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", digits, value);
  return buffer;
}

nlohmann::json Number(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

struct Summary {
  int solved = 0;
  double median_seconds = 0.0, p90_seconds = 0.0, median_length = 0.0, median_cfs = 0.0;
};

Summary Summarise(const PlannerRuns& planner) {
  Summary s;
  std::vector<double> seconds, lengths, cfs;
  for (const Run& run : planner.runs) {
    seconds.push_back(run.seconds);  // a failed run counts with the time it took
    if (!run.solved) continue;
    ++s.solved;
    lengths.push_back(run.length);
    cfs.push_back(run.cfs);
  }
  s.median_seconds = Quantile(seconds, 0.5);
  s.p90_seconds = Quantile(seconds, 0.9);
  s.median_length = Quantile(lengths, 0.5);
  s.median_cfs = Quantile(cfs, 0.5);
  return s;
}

// OMPL's benchmark log (the format ompl::tools::Benchmark writes and ompl_benchmark_statistics
// reads into the database Planner Arena shows).
std::string OmplBenchmarkLog(const std::string& experiment, const std::string& setup,
                             std::uint64_t seed, double budget, int runs, double total_seconds,
                             const std::vector<PlannerRuns>& planners) {
  char host[256] = "unknown";
  gethostname(host, sizeof(host) - 1);
  const std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof(date), "%Y-%m-%d %H:%M:%S", std::localtime(&now));
  std::ostringstream log;
  log << "OMPL version " << OMPL_VERSION << "\n"
      << "Experiment " << experiment << "\n"
      << "0 experiment properties\n"
      << "Running on " << host << "\n"
      << "Starting at " << date << "\n"
      << "<<<|\n"
      << setup << "|>>>\n"
      << "<<<|\n"
      << "one core, CPU time\n"
      << "|>>>\n"
      << seed << " is the random seed\n"
      << budget << " seconds per run\n"
      << "0 MB per run\n"
      << runs << " runs per planner\n"
      << total_seconds << " seconds spent to collect the data\n"
      << "0 enum types\n"
      << planners.size() << " planners\n";
  for (const PlannerRuns& planner : planners) {
    std::vector<std::string> settings;
    std::istringstream lines(planner.settings);
    for (std::string line; std::getline(lines, line);) settings.push_back(line);
    log << planner.name << "\n" << settings.size() << " common properties\n";
    for (const std::string& line : settings) log << line << "\n";
    log << "5 properties for each run\n"
        << "time REAL\n"
        << "solved BOOLEAN\n"
        << "solution length REAL\n"
        << "solution cfs INTEGER\n"
        << "solution poses INTEGER\n"
        << planner.runs.size() << " runs\n";
    for (const Run& run : planner.runs) {
      log << run.seconds << "; " << (run.solved ? 1 : 0) << "; ";
      if (run.solved) {
        log << run.length << "; " << run.cfs << "; " << run.poses << "; \n";
      } else {
        log << "; ; ; \n";
      }
    }
    log << ".\n";
  }
  return log.str();
}

class BenchPlanCommand final : public Command {
 public:
  void Configure(CLI::App& app) override {
    app.add_option("SCENARIO", scenario_path_, "Scenario file (YAML)")->required();
    app.add_option("--runs", runs_, "Runs per planner (cfplan with seeds S, S+1, ...)")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    app.add_option("--time-budget", budget_, "Time budget of each run, both planners [s]")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    app.add_option("--start-pose", start_text_,
                   "Start x,y,z,qw,qx,qy,qz (default: the scenario's)");
    app.add_option("--goal-pose", goal_text_, "Goal x,y,z,qw,qx,qy,qz (default: the scenario's)");
    app.add_flag("--compliant", compliant_,
                 "cfplan plans compliant motions (default: the scenario's 'compliant' key)");
    app.add_option("--max-nodes", max_nodes_, "cfplan's largest contact-state graph (CFs)")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    app.add_option("--log", log_path_,
                   "Also write OMPL's benchmark log here (for ompl_benchmark_statistics and "
                   "Planner Arena)");
    AddOutputOptions(app, &output_);
  }

  int Run(const CommonOptions& common) override {
    const Scenario scenario = LoadScenario(scenario_path_);
    const ContactPair pair = ScenarioContactPair(scenario);
    const auto given = [](const std::string& text, const char* option) {
      return text.empty() ? std::nullopt
                          : std::optional<Eigen::Isometry3d>(ParsePose(text, option));
    };
    const Eigen::Isometry3d X_start = ScenarioPlanPose(
        scenario, pair, "start", given(start_text_, "--start-pose"), "--start-pose");
    const Eigen::Isometry3d X_goal =
        ScenarioPlanPose(scenario, pair, "goal", given(goal_text_, "--goal-pose"), "--goal-pose");
    PlannerOptions options;
    options.compliant = compliant_ || scenario.compliant;
    options.time_budget_seconds = budget_;
    options.roadmap.path.resolution = DefaultPathResolution(pair);
    const PathResolution resolution = options.roadmap.path.resolution;
    GrowingGraphOptions graph_options;
    graph_options.graph.max_nodes = max_nodes_;
    graph_options.graph.threads = 1;  // both planners on one core (the graph is the same)
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(common.seed == 0 ? 1 : common.seed);  // OMPL needs a non-zero seed

    const double cpu0 = CpuSeconds();
    ProgressBar progress("bench plan", 2 * runs_, common.quiet);
    PlannerRuns cfplan{options.compliant ? "cfplan_compliant" : "cfplan", "", {}};
    {
      std::ostringstream settings;
      settings << "compliant = " << (options.compliant ? 1 : 0) << "\n"
               << "max_nodes = " << max_nodes_ << "\n"
               << "max_translation_step = " << resolution.max_translation_step;
      cfplan.settings = settings.str();
    }
    const PoseMetric metric(pair);
    for (int r = 0; r < runs_; ++r) {
      RandomGenerator rng(common.seed + static_cast<std::uint64_t>(r));
      const double t0 = CpuSeconds();
      const GrowingGraphPlan grown =
          PlanWithGrowingGraph(pair, X_start, X_goal, rng, graph_options, options);
      cfplan::app::Run run;
      run.seconds = CpuSeconds() - t0;
      run.solved = grown.plan.ok();
      if (run.solved) {
        std::vector<Eigen::Isometry3d> poses;
        for (const PlanWaypoint& w : grown.plan.path) poses.push_back(w.X_BA);
        run.length = PathLength(metric, poses);
        run.cfs = static_cast<int>(grown.plan.cf_sequence.size());
        run.poses = static_cast<int>(poses.size());
      }
      cfplan.runs.push_back(run);
      progress.Advance();
    }
    RrtConnectBaseline rrt(pair, X_start, X_goal, resolution);
    PlannerRuns baseline{"geometric_RRTConnect", rrt.Settings(), {}};
    for (int r = 0; r < runs_; ++r) {
      baseline.runs.push_back(rrt.Solve(budget_));
      progress.Advance();
    }
    const double total = CpuSeconds() - cpu0;
    const std::vector<PlannerRuns> planners{cfplan, baseline};
    return Report(scenario, common.seed, planners, total);
  }

 private:
  int Report(const Scenario& scenario, std::uint64_t seed, const std::vector<PlannerRuns>& planners,
             double total) {
    std::ostringstream text;
    text << "bench plan " << scenario.name << ": " << runs_ << " runs per planner, budget "
         << budget_ << " s, CPU time on one core (failed runs count with their time)\n";
    char line[256];
    std::snprintf(line, sizeof(line), "%-22s %8s %10s %8s %14s %5s\n", "planner", "solved",
                  "median s", "p90 s", "median length", "CFs");
    text << line;
    nlohmann::json rows = nlohmann::json::array();
    for (const PlannerRuns& planner : planners) {
      const Summary s = Summarise(planner);
      const std::string solved =
          std::to_string(s.solved) + "/" + std::to_string(planner.runs.size());
      std::snprintf(line, sizeof(line), "%-22s %8s %10s %8s %14s %5s\n", planner.name.c_str(),
                    solved.c_str(), Fixed(s.median_seconds, 3).c_str(),
                    Fixed(s.p90_seconds, 3).c_str(), Fixed(s.median_length, 4).c_str(),
                    Fixed(s.median_cfs, 0).c_str());
      text << line;
      nlohmann::json runs = nlohmann::json::array();
      for (const cfplan::app::Run& run : planner.runs) {
        runs.push_back({{"solved", run.solved},
                        {"seconds", run.seconds},
                        {"length", run.solved ? Number(run.length) : nlohmann::json(nullptr)},
                        {"cfs", run.cfs},
                        {"poses", run.poses}});
      }
      rows.push_back({{"planner", planner.name},
                      {"solved", s.solved},
                      {"success_rate", static_cast<double>(s.solved) / planner.runs.size()},
                      {"median_seconds", Number(s.median_seconds)},
                      {"p90_seconds", Number(s.p90_seconds)},
                      {"median_length", Number(s.median_length)},
                      {"median_cfs", Number(s.median_cfs)},
                      {"runs", runs}});
    }
    if (!log_path_.empty()) {
      const std::string setup = "scenario " + scenario.path + "\n";
      WriteFileAtomically(log_path_, OmplBenchmarkLog("cfplan bench plan " + scenario.name, setup,
                                                      seed, budget_, runs_, total, planners));
      text << "wrote " << log_path_ << " (OMPL benchmark log)\n";
    }
    const nlohmann::json document = {{"scenario", scenario.path},
                                     {"runs", runs_},
                                     {"time_budget_seconds", budget_},
                                     {"seed", seed},
                                     {"planners", rows}};
    Emit(output_, document, text.str());
    return kExitSuccess;
  }

  std::string scenario_path_;
  int runs_ = 10;
  double budget_ = 10.0;
  std::string start_text_;
  std::string goal_text_;
  bool compliant_ = false;
  int max_nodes_ = 1000;
  std::string log_path_;
  OutputOptions output_;
};

}  // namespace
}  // namespace cfplan::app

CFPLAN_REGISTER_COMMAND(cfplan::app::BenchPlanCommand, "bench plan",
                        "cfplan's planner beside OMPL RRTConnect (free SE(3), FCL) on a scenario")
