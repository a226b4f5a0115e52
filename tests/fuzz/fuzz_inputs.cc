#include "fuzz_inputs.h"

#include <stdlib.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>

#include "cfplan/core/contact.h"
#include "cfplan/core/error.h"
#include "cfplan/core/logging.h"
#include "cfplan/core/mesh_import.h"
#include "cfplan/core/number_text.h"
#include "cfplan/core/pose.h"
#include "cfplan/core/scenario.h"

namespace cfplan::fuzz {
namespace {

namespace fs = std::filesystem;

// A broken promise of a parser: stop here, so that the fuzzer reports the input.
void Demand(bool condition) {
  if (!condition) __builtin_trap();
}

// Runs `parse`; InputError is the documented answer to bad input.
template <typename Function>
void Refusable(Function&& parse) {
  try {
    parse();
  } catch (const InputError&) {
  }
}

void Quiet() {
  static const bool quiet = [] {
    SetLogLevel(spdlog::level::off);
    return true;
  }();
  (void)quiet;
}

// A directory for the mesh inputs, removed at exit; on a RAM file system when there is one.
// Never destroyed: the exit handler needs it after static destructors ran.
const std::string& WorkDirectory() {
  static const std::string* const directory = [] {
    std::string pattern = (fs::is_directory("/dev/shm") ? std::string("/dev/shm")
                                                        : fs::temp_directory_path().string()) +
                          "/cfplan_fuzz_XXXXXX";
    const char* made = ::mkdtemp(pattern.data());
    Demand(made != nullptr);
    std::atexit([] {
      std::error_code error;
      fs::remove_all(WorkDirectory(), error);
    });
    return new std::string(made);
  }();
  return *directory;
}

void MeshInput(std::string_view header, std::string_view bytes, const char* extension) {
  Quiet();
  const std::string path = WorkDirectory() + "/input" + extension;
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(header.data(), static_cast<std::streamsize>(header.size()));
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    Demand(static_cast<bool>(out));
  }
  Refusable([&] {
    const Polyhedron P = LoadPolyhedron(path);
    Demand(P.num_vertices() >= 4 && P.num_faces() >= 4);
  });
}

const Polyhedron& PaperModel(const char* name) {
  static const Polyhedron cube =
      LoadPolyhedron(std::string(CFPLAN_DATA_DIR) + "/models/paper/cube.obj");
  static const Polyhedron l_shape =
      LoadPolyhedron(std::string(CFPLAN_DATA_DIR) + "/models/paper/l_shape.obj");
  return std::string_view(name) == "cube" ? cube : l_shape;
}

}  // namespace

void ScenarioInput(std::string_view text) {
  Quiet();
  static const std::string path = std::string(CFPLAN_DATA_DIR) + "/scenarios/fuzz_input.yaml";
  Refusable([&] {
    const Scenario scenario = ParseScenario(std::string(text), path);
    Demand(!scenario.moving.mesh.empty() && !scenario.fixed.mesh.empty());
    Demand(scenario.relative_contact_tolerance > 0.0 && scenario.moving.scale > 0.0);
    const ContactPair pair = ScenarioContactPair(scenario);
    Demand(pair.moving().num_faces() > 0 && pair.fixed().num_faces() > 0);
  });
}

void ObjInput(std::string_view bytes) { MeshInput("", bytes, ".obj"); }

void StlAsciiInput(std::string_view bytes) { MeshInput("", bytes, ".stl"); }

void StlBinaryInput(std::string_view bytes) {
  static const std::string header = [] {
    std::string h = "cfplan fuzz: binary STL";
    h.resize(80, ' ');
    return h;
  }();
  MeshInput(header, bytes, ".stl");
}

void OffInput(std::string_view bytes) { MeshInput("", bytes, ".off"); }

void PlyInput(std::string_view bytes) { MeshInput("", bytes, ".ply"); }

void CfInput(std::string_view text) {
  Quiet();
  const Polyhedron& A = PaperModel("cube");
  const Polyhedron& B = PaperModel("l_shape");
  for (const bool with_parts : {false, true}) {
    Refusable([&] {
      const ContactFormation cf =
          with_parts ? ContactFormation::Parse(text, &A, &B) : ContactFormation::Parse(text);
      const std::string canonical = cf.ToString();
      const ContactFormation again = ContactFormation::Parse(canonical);
      Demand(again == cf && again.ToString() == canonical);
    });
  }
}

void PoseInput(std::string_view text) {
  Quiet();
  Refusable([&] {
    const Eigen::Isometry3d X = ParsePose(std::string(text), "--pose");
    Demand(IsRigidTransform(X));
    const Eigen::Isometry3d Y = ParsePose(PoseToText(X), "--pose");
    Demand(Y.translation() == X.translation());
    Demand((Y.linear() - X.linear()).cwiseAbs().maxCoeff() <= 1e-12);
  });
  Refusable([&] { Demand(std::isfinite(ParseReal(text, "x"))); });
  Refusable([&] {
    const std::int64_t value = ParseInteger(text, "n", -1000, 1000);
    Demand(value >= -1000 && value <= 1000);
  });
  Refusable([&] {
    const std::uint64_t value = ParseUnsigned(text, "--seed");
    Demand(ParseUnsigned(std::to_string(value), "--seed") == value);
  });
}

const std::vector<Target>& Targets() {
  static const std::vector<Target> targets = {
      {"scenario", ScenarioInput},
      {"mesh_obj", ObjInput},
      {"mesh_stl_ascii", StlAsciiInput},
      {"mesh_stl_binary", StlBinaryInput},
      {"mesh_off", OffInput},
      {"mesh_ply", PlyInput},
      {"cf", CfInput},
      {"pose", PoseInput},
  };
  return targets;
}

const Target* FindTarget(std::string_view name) {
  for (const Target& target : Targets()) {
    if (name == target.name) return &target;
  }
  return nullptr;
}

}  // namespace cfplan::fuzz
