// `cfplan bench graph [--json] [--scenario NAME ...] [--max-nodes N] [-j N]`: the contact-state
// graph of each bundled scenario's task (BuildTaskGraph, as `cfplan graph` builds it), grown
// once on one thread and once on every core in the same run: wall time, CPU time, CFs, edges,
// the bound that cut it, the speed-up, and whether the two graphs are the same.

#include <chrono>
#include <cstdio>
#include <ctime>
#include <map>
#include <sstream>
#include <thread>

#include "cfplan/core/error.h"
#include "cfplan/core/scenario.h"
#include "cfplan/graph/task_graph.h"
#include "cli_common.h"
#include "command_registry.h"
#include "progress_bar.h"

#ifndef CFPLAN_DATA_DIR
#define CFPLAN_DATA_DIR "data"
#endif

namespace cfplan::app {
namespace {

// CPU time of the whole process [s] (every thread).
double ProcessCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The bundled scenarios and the region of interest each is benchmarked in (A's origin, in B):
// the task's neighbourhood, so that the graph is complete there (bench rows are not cut by
// --max-nodes unless it is lowered).
struct BenchScenario {
  const char* name;
  Eigen::AlignedBox3d box;
};

std::vector<BenchScenario> BundledScenarios() {
  using V = Eigen::Vector3d;
  return {
      {"cube_on_slab", {V(50.25, 50.25, 10.25), V(150.25, 150.25, 40)}},
      {"cube_on_l", {V(10, 30, 10), V(60, 50, 60)}},
      // The block's top beside the hole (+x side) and the hole.
      {"agh_4gon", {V(-1, -1, -5), V(16, 1, 76)}},
      {"agh_4gon_on_block", {V(-1, -1, -5), V(23, 1, 76)}},
      {"blind_hole_peg", {V(29, 24.5, 7.85), V(52, 26.2, 31)}},
      {"factory_8mm", {V(-0.0005, -0.0005, 0), V(0.005, 0.0005, 0.0095)}},
      {"factory_8mm_tight_blind", {V(-0.0005, -0.0005, 0), V(0.009, 0.0005, 0.0095)}},
  };
}

struct Run {
  double wall = 0.0;  // [s]
  double cpu = 0.0;   // [s], every thread
  TaskGraph graph;
};

Run Measure(const ContactPair& pair, const GraphTask& task, TaskGraphOptions options, int threads,
            std::uint64_t seed) {
  options.graph.threads = threads;
  RandomGenerator rng(seed);
  const double cpu0 = ProcessCpuSeconds();
  const auto wall0 = std::chrono::steady_clock::now();
  Run run;
  run.graph = BuildTaskGraph(pair, task, rng, options);
  run.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  run.cpu = ProcessCpuSeconds() - cpu0;
  return run;
}

bool SameGraph(const GraphResult& a, const GraphResult& b) {
  if (a.graph.num_nodes() != b.graph.num_nodes()) return false;
  for (int i = 0; i < a.graph.num_nodes(); ++i) {
    if (a.graph.nodes()[i].cf != b.graph.nodes()[i].cf ||
        !(a.graph.nodes()[i].seed_X_BA.matrix() == b.graph.nodes()[i].seed_X_BA.matrix())) {
      return false;
    }
  }
  return ContactStateGraphToDot(a.graph) == ContactStateGraphToDot(b.graph);
}

std::string Fixed(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", digits, value);
  return buffer;
}

class BenchGraphCommand final : public Command {
 public:
  void Configure(CLI::App& app) override {
    app.add_option("--data", data_dir_, "Data folder holding scenarios/")->capture_default_str();
    app.add_option("--scenario", names_,
                   "Only these bundled scenarios (names, e.g. cube_on_slab); default: all");
    AddIntegerOption(app, "--max-nodes", &max_nodes_, "Node budget of each graph", 1);
    AddIntegerOption(app, "-j,--threads", &threads_,
                     "Threads of the parallel run (default 0: every core)", 0, 4096);
    AddOutputOptions(app, &output_);
  }

  int Run(const CommonOptions& common) override {
    std::vector<BenchScenario> rows;
    for (const BenchScenario& s : BundledScenarios()) {
      bool wanted = names_.empty();
      for (const std::string& n : names_) wanted = wanted || n == s.name;
      if (wanted) rows.push_back(s);
    }
    for (const std::string& n : names_) {
      bool known = false;
      for (const BenchScenario& s : BundledScenarios()) known = known || n == s.name;
      CFPLAN_THROW_UNLESS(known, "--scenario: '", n, "' is not a bundled scenario of bench graph");
    }
    const int cores = threads_ > 0
                          ? threads_
                          : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    std::ostringstream text;
    text << "cfplan bench graph: seed " << common.seed << ", 1 thread and " << cores
         << " threads; wall time (steady clock) and CPU time (all threads of the process) [s]\n";
    text << "scenario                 CFs   edges  cut        1t wall  1t CPU   " << cores
         << "t wall  " << cores << "t CPU   speed-up  same\n";
    nlohmann::json table = nlohmann::json::array();
    ProgressBar progress("bench graph", static_cast<int>(rows.size()), common.quiet);
    for (const BenchScenario& s : rows) {
      const Scenario scenario =
          LoadScenario(data_dir_ + "/scenarios/" + std::string(s.name) + ".yaml");
      const ContactPair pair = ScenarioContactPair(scenario);
      const GraphTask task = ScenarioGraphTask(scenario);
      TaskGraphOptions options;
      options.graph.max_nodes = max_nodes_;
      options.graph.region.box = s.box;
      const struct Run one = Measure(pair, task, options, 1, common.seed);
      const struct Run many = Measure(pair, task, options, cores, common.seed);
      const GraphResult& r = one.graph.result;
      const double speedup = many.wall > 0.0 ? one.wall / many.wall : 0.0;
      const bool same = SameGraph(r, many.graph.result);
      const std::string cut = r.truncated ? GraphBoundName(r.cut_by) : "none";
      char line[256];
      std::snprintf(line, sizeof(line), "%-24s %-5d %-6d %-10s %-8s %-8s %-8s %-8s %-9s %s\n",
                    s.name, r.graph.num_nodes(), r.graph.num_edges(), cut.c_str(),
                    Fixed(one.wall, 3).c_str(), Fixed(one.cpu, 3).c_str(),
                    Fixed(many.wall, 3).c_str(), Fixed(many.cpu, 3).c_str(),
                    Fixed(speedup, 2).c_str(), same ? "yes" : "NO");
      text << line;
      table.push_back({{"scenario", s.name},
                       {"nodes", r.graph.num_nodes()},
                       {"edges", r.graph.num_edges()},
                       {"cut_by", cut},
                       {"threads", cores},
                       {"wall_seconds_1_thread", one.wall},
                       {"cpu_seconds_1_thread", one.cpu},
                       {"wall_seconds_threads", many.wall},
                       {"cpu_seconds_threads", many.cpu},
                       {"speedup", speedup},
                       {"same_graph", same}});
      progress.Advance();
    }
    Emit(output_, table, text.str());
    return kExitSuccess;
  }

 private:
  std::string data_dir_ = CFPLAN_DATA_DIR;
  std::vector<std::string> names_;
  int max_nodes_ = 5000;
  int threads_ = 0;
  OutputOptions output_;
};

}  // namespace
}  // namespace cfplan::app

CFPLAN_REGISTER_COMMAND(cfplan::app::BenchGraphCommand, "bench graph",
                        "Contact-state graph of each bundled scenario: time, CFs, edges on one "
                        "thread and on every core")
