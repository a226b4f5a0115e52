// `cfplan bench core`: import time per data model and identification time per pose, each with a
// ratio against a baseline measured in the same process (transforming A's vertices); import time
// and peak memory of generated curved meshes of 5k to 200k triangles.

#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>
#include <sstream>

#include "bench_support.h"
#include "cfplan/core/error.h"
#include "cfplan/core/identification.h"
#include "cfplan/core/logging.h"
#include "cfplan/core/mesh_generators.h"
#include "cfplan/core/mesh_import.h"
#include "cfplan/core/scenario.h"
#include "cli_common.h"
#include "command_registry.h"
#include "progress_bar.h"

#ifndef CFPLAN_DATA_DIR
#define CFPLAN_DATA_DIR "data"
#endif

namespace cfplan::app {
namespace {

namespace fs = std::filesystem;

// CPU time of the calling thread [s]: unaffected by other processes sharing the machine.
double ThreadSeconds() {
  timespec now;
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

// Runs `work` repeatedly for at least `min_seconds` of thread CPU time (and at least once);
// returns CPU seconds per run.
double SecondsPerRun(const std::function<void()>& work, double min_seconds) {
  // Batches double in size so that reading the clock costs nothing next to tiny work.
  const double start = ThreadSeconds();
  long runs = 0;
  long batch = 1;
  double elapsed = 0.0;
  do {
    for (long i = 0; i < batch; ++i) work();
    runs += batch;
    batch *= 2;
    elapsed = ThreadSeconds() - start;
  } while (elapsed < min_seconds);
  return elapsed / static_cast<double>(runs);
}

std::string Fixed(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", digits, value);
  return buffer;
}

// Icospheres (every triangle its own face) and tori (genus 1, planar quads) of about 5k, 20k,
// 80k and 200k triangles.
std::vector<GeneratedMesh> GeneratedMeshes() {
  std::vector<GeneratedMesh> meshes;
  for (int frequency : {16, 32, 64, 100}) {
    meshes.push_back({"icosphere f=" + std::to_string(frequency),
                      [frequency] { return GenerateIcosphere(frequency, 10.0); }});
  }
  for (const auto& [major, minor] : {std::make_pair(50, 50), std::make_pair(100, 100),
                                     std::make_pair(200, 200), std::make_pair(400, 250)}) {
    meshes.push_back(
        {"torus " + std::to_string(major) + "x" + std::to_string(minor),
         [major = major, minor = minor] { return GenerateTorus(major, minor, 30.0, 10.0); }});
  }
  return meshes;
}

// What one import of a generated mesh cost, measured in a child process.
struct ImportCost {
  double seconds = 0.0;  // CPU time of the import.
  double peak_mb = 0.0;  // Peak resident memory of the import above what the soup took.
  int faces = -1;        // Faces of the result (-1: failed).
  std::string error;     // The InputError's message when the import failed.
};

// Imports `mesh` once in a forked child, so that its peak resident set is the import's alone.
ImportCost MeasureImportInChild(const GeneratedMesh& mesh) {
  int fds[2];
  if (::pipe(fds) != 0) return {0.0, 0.0, -1, "pipe() failed"};
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    const TriangleSoup soup = mesh.generate();
    rusage before;
    ::getrusage(RUSAGE_SELF, &before);
    std::string report;
    const double start = ThreadSeconds();
    try {
      const Polyhedron P = PolyhedronFromTriangles(soup.points, soup.triangles, mesh.name);
      const double seconds = ThreadSeconds() - start;
      rusage after;
      ::getrusage(RUSAGE_SELF, &after);
      report = std::to_string(seconds) + " " +
               std::to_string((after.ru_maxrss - before.ru_maxrss) / 1024.0) + " " +
               std::to_string(P.num_faces());
    } catch (const InputError& e) {
      report = std::string("error ") + e.what();
    }
    const ssize_t written = ::write(fds[1], report.data(), report.size());
    ::_exit(written == static_cast<ssize_t>(report.size()) ? 0 : 1);
  }
  ::close(fds[1]);
  std::string report;
  char buffer[4096];
  for (ssize_t n; (n = ::read(fds[0], buffer, sizeof(buffer))) > 0;) report.append(buffer, n);
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ImportCost cost;
  if (report.rfind("error ", 0) == 0) {
    cost.error = report.substr(6);
  } else if (std::istringstream(report) >> cost.seconds >> cost.peak_mb >> cost.faces) {
  } else {
    cost.error = "the measuring process failed (status " + std::to_string(status) + ")";
  }
  return cost;
}

class BenchCoreCommand final : public Command {
 public:
  void Configure(CLI::App& app) override {
    app.add_option("--data", data_dir_, "Data folder holding models/ and scenarios/")
        ->capture_default_str();
    app.add_option("--scenario", scenarios_,
                   "Scenario files for identification (default: the bundled cube_on_l, agh_4gon, "
                   "factory_8mm)");
    AddRealOption(app, "--min-time", &min_seconds_, "Minimum measuring time per row [s]",
                  {0.0, 3600.0, true, false});
    app.add_flag("--skip-generated", skip_generated_,
                 "Skip the rows of generated meshes: import of 5k-200k triangles (a few seconds "
                 "each), identification on parts of 100-10k faces");
    AddOutputOptions(app, &output_);
  }

  int Run(const CommonOptions& common) override {
    if (scenarios_.empty()) {
      for (const char* name : {"cube_on_l.yaml", "agh_4gon.yaml", "factory_8mm.yaml"}) {
        scenarios_.push_back((fs::path(data_dir_) / "scenarios" / name).string());
      }
    }
    const std::vector<std::string> models = ModelFiles(data_dir_);
    CFPLAN_THROW_UNLESS(!models.empty(), "--data: no mesh files under '", data_dir_, "/models'");

    nlohmann::json document;
    std::ostringstream text;
    nlohmann::json import_rows = nlohmann::json::array();
    text << "import (CPU ms per file; ratio = import time / time to transform its vertices)\n";
    {
      ProgressBar progress("bench core: import", static_cast<int>(models.size()), common.quiet);
      for (const std::string& model : models) {
        const std::string name = fs::relative(model, data_dir_).string();
        nlohmann::json row = {{"model", name}};
        try {
          Polyhedron P;
          const double seconds = SecondsPerRun([&] { P = LoadPolyhedron(model); }, min_seconds_);
          volatile double sink = 0.0;
          const double baseline = SecondsPerRun(
              [&] { sink = sink + TransformVerticesBaseline(P, Eigen::Isometry3d::Identity()); },
              min_seconds_ / 10);
          row["import_ms"] = seconds * 1e3;
          row["ratio_to_vertex_transform"] = seconds / baseline;
          row["faces"] = P.num_faces();
          text << "  " << name << "  " << Fixed(seconds * 1e3, 3) << " ms  (" << P.num_faces()
               << " faces, ratio " << Fixed(seconds / baseline, 0) << ")\n";
        } catch (const InputError& e) {
          row["error"] = e.what();
          text << "  " << name << "  not importable: " << e.what() << "\n";
        }
        import_rows.push_back(row);
        progress.Advance();
      }
    }
    document["import"] = import_rows;
    if (!skip_generated_) document["import_generated"] = ImportGeneratedRows(common, &text);

    nlohmann::json identify_rows = nlohmann::json::array();
    text << "identify (CPU us per pose; ratio = identify time / time to transform A's vertices)\n";
    {
      ProgressBar progress("bench core: identify", static_cast<int>(scenarios_.size()),
                           common.quiet);
      for (const std::string& path : scenarios_) {
        std::optional<Scenario> scenario;
        std::optional<ContactPair> pair;
        try {
          scenario = LoadScenarioFile(path, common);
          pair.emplace(ScenarioContactPair(*scenario));
        } catch (const InputError& e) {
          identify_rows.push_back({{"scenario", path}, {"error", e.what()}});
          text << "  " << path << ": not usable: " << e.what() << "\n";
          progress.Advance();
          continue;
        }
        const std::vector<LabelledPose> poses = IdentifyPoseSet(*pair, *scenario);
        nlohmann::json row = {{"scenario", scenario->name}};
        nlohmann::json pose_rows = nlohmann::json::array();
        double total_seconds = 0.0;
        double total_baseline = 0.0;
        text << "  " << scenario->name << ":\n";
        for (const LabelledPose& pose : poses) {
          const ContactFormation cf = Identify(*pair, pose.X_BA).cf;
          const double seconds =
              SecondsPerRun([&] { Identify(*pair, pose.X_BA); }, min_seconds_ / poses.size());
          volatile double sink = 0.0;
          const double baseline = SecondsPerRun(
              [&] { sink = sink + TransformVerticesBaseline(pair->moving(), pose.X_BA); },
              min_seconds_ / (10 * poses.size()));
          total_seconds += seconds;
          total_baseline += baseline;
          pose_rows.push_back({{"label", pose.label},
                               {"pose", PoseJson(pose.X_BA)},
                               {"cf", cf.ToString()},
                               {"identify_us", seconds * 1e6},
                               {"ratio_to_vertex_transform", seconds / baseline}});
          text << "    " << pose.label << "  " << Fixed(seconds * 1e6, 2) << " us  (cf "
               << (cf.empty() ? "none" : cf.ToString()) << ", ratio "
               << Fixed(seconds / baseline, 0) << ")\n";
        }
        if (!poses.empty()) {
          row["identify_us_per_pose"] = total_seconds / poses.size() * 1e6;
          row["ratio_to_vertex_transform"] = total_seconds / total_baseline;
          text << "    mean " << Fixed(total_seconds / poses.size() * 1e6, 2) << " us/pose over "
               << poses.size() << " poses (ratio " << Fixed(total_seconds / total_baseline, 0)
               << ")\n";
        }
        row["poses"] = pose_rows;
        identify_rows.push_back(row);
        progress.Advance();
      }
    }
    document["identify"] = identify_rows;
    if (!skip_generated_) document["identify_generated"] = IdentifyGeneratedRows(common, &text);
    Emit(output_, document, text.str());
    return kExitSuccess;
  }

 private:
  // Identification on parts of growing size at a contact pose and a free pose; ratio = time /
  // time of the family's smallest part, measured in this run.
  nlohmann::json IdentifyGeneratedRows(const CommonOptions& common,
                                       std::ostringstream* text) const {
    nlohmann::json rows = nlohmann::json::array();
    *text << "identify on generated parts resting on a vertex on a slab (CPU us per pose; ratio = "
             "time / time of the family's smallest part)\n";
    const std::vector<GeneratedMesh> meshes = ScaleMeshes();
    ProgressBar progress("bench core: identify at scale", static_cast<int>(meshes.size()),
                         common.quiet);
    double smallest_contact = 0.0, smallest_free = 0.0;
    for (std::size_t k = 0; k < meshes.size(); ++k) {
      const PartOnSlab part = MakePartOnSlab(meshes[k]);
      const ContactFormation cf = Identify(part.pair, part.on_vertex_X_BA).cf;
      const double contact =
          SecondsPerRun([&] { Identify(part.pair, part.on_vertex_X_BA); }, min_seconds_);
      const double free = SecondsPerRun([&] { Identify(part.pair, part.free_X_BA); }, min_seconds_);
      if (k % 3 == 0) smallest_contact = contact, smallest_free = free;
      const int faces = part.pair.moving().num_faces();
      rows.push_back({{"mesh", meshes[k].name},
                      {"faces", faces},
                      {"cf", cf.ToString()},
                      {"contact_us", contact * 1e6},
                      {"contact_ratio", contact / smallest_contact},
                      {"free_us", free * 1e6},
                      {"free_ratio", free / smallest_free}});
      *text << "  " << meshes[k].name << " (" << faces << " faces, cf "
            << (cf.empty() ? "none" : cf.ToString()) << ")  contact " << Fixed(contact * 1e6, 2)
            << " us (ratio " << Fixed(contact / smallest_contact, 2) << ")  free "
            << Fixed(free * 1e6, 3) << " us (ratio " << Fixed(free / smallest_free, 2) << ")\n";
      progress.Advance();
    }
    return rows;
  }

  nlohmann::json ImportGeneratedRows(const CommonOptions& common, std::ostringstream* text) {
    nlohmann::json rows = nlohmann::json::array();
    *text << "import of generated meshes (CPU s once; peak = resident memory the import added)\n";
    const std::vector<GeneratedMesh> meshes = GeneratedMeshes();
    ProgressBar progress("bench core: generated import", static_cast<int>(meshes.size()),
                         common.quiet);
    for (const GeneratedMesh& mesh : meshes) {
      const std::size_t triangles = mesh.generate().triangles.size();
      const ImportCost cost = MeasureImportInChild(mesh);
      nlohmann::json row = {{"mesh", mesh.name}, {"triangles", triangles}};
      if (!cost.error.empty()) {
        row["error"] = cost.error;
        *text << "  " << mesh.name << " (" << triangles << " triangles)  failed: " << cost.error
              << "\n";
      } else {
        row["import_s"] = cost.seconds;
        row["peak_mb"] = cost.peak_mb;
        row["faces"] = cost.faces;
        *text << "  " << mesh.name << " (" << triangles << " triangles)  " << Fixed(cost.seconds, 3)
              << " s, peak " << Fixed(cost.peak_mb, 1) << " MB  (" << cost.faces << " faces)\n";
      }
      rows.push_back(row);
      progress.Advance();
    }
    return rows;
  }

  std::string data_dir_ = CFPLAN_DATA_DIR;
  bool skip_generated_ = false;
  std::vector<std::string> scenarios_;
  double min_seconds_ = 0.2;
  OutputOptions output_;
};

}  // namespace
}  // namespace cfplan::app

CFPLAN_REGISTER_COMMAND(cfplan::app::BenchCoreCommand, "bench core",
                        "Import time per data model and identification time per pose")
