// End-to-end tests of the `cfplan` binary: real files in, exit codes, stdout/JSON and written
// files checked.

#include <filesystem>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cfplan/core/version.h"
#include "test_utilities/cli_runner.h"
#include "test_utilities/sanitizer.h"

namespace cfplan {
namespace {

namespace fs = std::filesystem;
using cfplan::testing::CommandResult;
using cfplan::testing::ReadTextFile;
using cfplan::testing::RunCfplan;
using cfplan::testing::TemporaryDirectory;
using cfplan::testing::WriteTextFile;
using nlohmann::json;
using ::testing::HasSubstr;

std::string Data(const std::string& relative) {
  return (fs::path(CFPLAN_DATA_DIR) / relative).string();
}

const std::string kCubeOnL = Data("scenarios/cube_on_l.yaml");
// Cube poses on the L-shape (floor top z = 20, wall face x = 20; cube side 20).
const std::string kCornerPose = "30,40,30,1,0,0,0";
const std::string kFreePose = "50,40,45,1,0,0,0";
const std::string kSunkPose = "50,40,25,1,0,0,0";

// Runs cfplan and parses stdout as JSON; fails the test when the exit code is not 0.
json RunJson(const std::vector<std::string>& arguments) {
  const CommandResult result = RunCfplan(arguments);
  EXPECT_EQ(result.exit_code, 0) << result.err;
  try {
    return json::parse(result.out);
  } catch (const json::exception& e) {
    ADD_FAILURE() << "stdout is not JSON: " << e.what() << "\n" << result.out;
    return json();
  }
}

json DofOf(int total, int t, int r) { return {{"total", total}, {"t", t}, {"r", r}}; }

// Index of an element written "f3" in a JSON contact.
int FaceIndexOf(const json& element) {
  const std::string text = element.get<std::string>();
  EXPECT_EQ(text.front(), 'f') << text;
  return std::stoi(text.substr(1));
}

TEST(CfplanCli, HelpListsCommandsAndExitCodes) {
  const CommandResult result = RunCfplan({"--help"});
  EXPECT_EQ(result.exit_code, 0);
  for (const char* text : {"inspect", "identify", "dof", "bench", "Exit codes", "no solution"}) {
    EXPECT_THAT(result.out, HasSubstr(text));
  }
  const CommandResult identify = RunCfplan({"identify", "--help"});
  EXPECT_EQ(identify.exit_code, 0);
  for (const char* text : {"--pose", "--seed", "--verbose", "--quiet", "--json", "--out"}) {
    EXPECT_THAT(identify.out, HasSubstr(text));
  }
  EXPECT_EQ(RunCfplan({"bench", "core", "--help"}).exit_code, 0);
}

// The version is project(cfplan VERSION ...)'s, through the generated cfplan/core/version.h.
TEST(CfplanCli, VersionIsTheProjectVersion) {
  const CommandResult result = RunCfplan({"--version"});
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.out, "cfplan " CFPLAN_VERSION "\n");
}

TEST(CfplanCli, ParseErrorsExitWithBadInput) {
  for (const std::vector<std::string>& arguments : {std::vector<std::string>{},
                                                    {"frobnicate"},
                                                    {"identify"},
                                                    {"inspect", "--bogus", "x"},
                                                    {"identify", kCubeOnL, "--seed", "minus-one"},
                                                    {"bench"},
                                                    {"inspect", "-v", "--quiet", "x"}}) {
    const CommandResult result = RunCfplan(arguments);
    EXPECT_EQ(result.exit_code, 2) << ::testing::PrintToString(arguments);
    EXPECT_THAT(result.err, HasSubstr("cfplan: error: ")) << ::testing::PrintToString(arguments);
  }
}

TEST(CfplanInspect, CountsElementsOfThePaperModels) {
  const json cube = RunJson({"inspect", Data("models/paper/cube.obj"), "--json"});
  EXPECT_EQ(cube["counts"]["vertices"], 8);
  EXPECT_EQ(cube["counts"]["edges"], 12);
  EXPECT_EQ(cube["counts"]["faces"], 6);
  EXPECT_EQ(cube["counts"]["convex_edges"], 12);
  EXPECT_EQ(cube["genus"], 0);
  EXPECT_EQ(cube["faces"].size(), 6u);
  EXPECT_EQ(cube["edges"].size(), 12u);
  EXPECT_EQ(cube["bounding_box"]["min"], json({-10.0, -10.0, -10.0}));
  EXPECT_EQ(cube["bounding_box"]["max"], json({10.0, 10.0, 10.0}));
  for (const json& face : cube["faces"]) {
    EXPECT_EQ(face["edges"].size(), 4u);
    EXPECT_DOUBLE_EQ(face["area"].get<double>(), 400.0);
  }
  const json l_shape = RunJson({"inspect", Data("models/paper/l_shape.obj"), "--json"});
  EXPECT_EQ(l_shape["counts"]["vertices"], 12);
  EXPECT_EQ(l_shape["counts"]["edges"], 18);
  EXPECT_EQ(l_shape["counts"]["faces"], 8);
  EXPECT_EQ(l_shape["counts"]["concave_edges"], 1);

  const CommandResult text = RunCfplan({"inspect", Data("models/paper/cube.obj")});
  EXPECT_EQ(text.exit_code, 0);
  EXPECT_THAT(text.out, HasSubstr("vertices 8, edges 12 (convex 12, concave 0), faces 6"));
  EXPECT_THAT(text.out, HasSubstr("f5:"));
  EXPECT_THAT(text.out, HasSubstr("e11:"));
}

TEST(CfplanInspect, InvalidMeshesExitWithBadInputNamingTheFile) {
  const fs::path invalid = Data("invalid");
  ASSERT_TRUE(fs::is_directory(invalid)) << invalid;
  int count = 0;
  for (const auto& entry : fs::directory_iterator(invalid)) {
    if (!entry.is_regular_file() || entry.path().extension() == ".md") continue;
    const CommandResult result = RunCfplan({"inspect", entry.path().string()});
    EXPECT_EQ(result.exit_code, 2) << entry.path() << "\n" << result.out;
    EXPECT_THAT(result.err, HasSubstr("cfplan: error: ")) << entry.path();
    EXPECT_THAT(result.err, HasSubstr(entry.path().filename().string())) << entry.path();
    ++count;
  }
  EXPECT_GT(count, 0);
  const CommandResult missing = RunCfplan({"inspect", Data("models/paper/absent.obj")});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.err, HasSubstr("absent.obj"));
}

TEST(CfplanInspect, BrokenMeshesExitWithBadInputNamingTheFile) {
  TemporaryDirectory dir;
  const std::string cube_vertices =
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n";
  const std::vector<std::pair<std::string, std::string>> meshes = {
      // A cube with its top face missing: not closed.
      {"open_cube.obj", cube_vertices + "f 1 4 3 2\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n"},
      {"garbage.obj", "this is not a mesh\n"},
      {"empty.stl", ""},
  };
  for (const auto& [name, contents] : meshes) {
    WriteTextFile(dir.File(name), contents);
    const CommandResult result = RunCfplan({"inspect", dir.File(name)});
    EXPECT_EQ(result.exit_code, 2) << name << "\n" << result.out << result.err;
    EXPECT_THAT(result.err, HasSubstr("cfplan: error: ")) << name;
    EXPECT_THAT(result.err, HasSubstr(name));
  }
}

TEST(CfplanIdentify, CubeRestingOnTheFloorIsOneFaceFaceContact) {
  const json result = RunJson({"identify", kCubeOnL, "--json"});  // the scenario's start pose
  EXPECT_EQ(result["pose"], json({50.0, 40.0, 30.0, 1.0, 0.0, 0.0, 0.0}));
  ASSERT_EQ(result["pcs"].size(), 1u) << result.dump(2);
  const json& pc = result["pcs"][0];
  EXPECT_EQ(pc["type"], "f-f");
  EXPECT_EQ(result["cf"], "A." + pc["a"].get<std::string>() + "-B." + pc["b"].get<std::string>());
  EXPECT_EQ(result["dof"], DofOf(3, 2, 1));
  EXPECT_TRUE(result["degenerate"].empty());
  EXPECT_TRUE(result["locally_valid"]);
  EXPECT_TRUE(result["globally_valid"]);

  // The PC's faces are the cube's bottom face (normal -z) and the floor's top face (normal +z).
  const json cube = RunJson({"inspect", Data("models/paper/cube.obj"), "--json"});
  const json l_shape = RunJson({"inspect", Data("models/paper/l_shape.obj"), "--json"});
  EXPECT_EQ(cube["faces"][FaceIndexOf(pc["a"])]["n"], json({0.0, 0.0, -1.0}));
  EXPECT_EQ(l_shape["faces"][FaceIndexOf(pc["b"])]["n"], json({0.0, 0.0, 1.0}));

  const CommandResult text = RunCfplan({"identify", kCubeOnL});
  EXPECT_EQ(text.exit_code, 0);
  EXPECT_THAT(text.out, HasSubstr("pose: 50,40,30,1,0,0,0"));
  EXPECT_THAT(text.out, HasSubstr("cf: " + result["cf"].get<std::string>()));
  EXPECT_THAT(text.out, HasSubstr("dof: 3 (translational 2, rotational 1)"));
}

TEST(CfplanIdentify, CubeInTheCornerIsTwoFaceFaceContacts) {
  const json result = RunJson({"identify", kCubeOnL, "--pose", kCornerPose, "--json"});
  ASSERT_EQ(result["pcs"].size(), 2u) << result.dump(2);
  EXPECT_EQ(result["pcs"][0]["type"], "f-f");
  EXPECT_EQ(result["pcs"][1]["type"], "f-f");
  EXPECT_THAT(result["cf"].get<std::string>(), HasSubstr("+"));
  EXPECT_EQ(result["dof"], DofOf(1, 1, 0));
  EXPECT_TRUE(result["locally_valid"]);
  EXPECT_TRUE(result["globally_valid"]);
  // The same as the scenario's goal pose.
  EXPECT_EQ(result["pose"], json({30.0, 40.0, 30.0, 1.0, 0.0, 0.0, 0.0}));
}

TEST(CfplanIdentify, FreeAndPenetratingPoses) {
  const json free = RunJson({"identify", kCubeOnL, "--pose", kFreePose, "--json"});
  EXPECT_EQ(free["cf"], "");
  EXPECT_TRUE(free["pcs"].empty());
  EXPECT_EQ(free["dof"], DofOf(6, 3, 3));
  EXPECT_TRUE(free["globally_valid"]);
  const json sunk = RunJson({"identify", kCubeOnL, "--pose", kSunkPose, "--json"});
  EXPECT_FALSE(sunk["globally_valid"]);
}

TEST(CfplanDof, DegreesOfFreedomOfGivenContactFormations) {
  const json corner = RunJson({"identify", kCubeOnL, "--pose", kCornerPose, "--json"});
  const std::string both = corner["cf"];
  const json dof_both = RunJson({"dof", kCubeOnL, "--cf", both, "--pose", kCornerPose, "--json"});
  EXPECT_EQ(dof_both["cf"], both);
  EXPECT_EQ(dof_both["dof"], DofOf(1, 1, 0));
  EXPECT_TRUE(dof_both["cf_matches"]);
  // One of the two PCs alone: a plane contact, 3 dofs, and not the CF that holds there.
  const std::string one = both.substr(0, both.find('+'));
  const json dof_one = RunJson({"dof", kCubeOnL, "--cf", one, "--pose", kCornerPose, "--json"});
  EXPECT_EQ(dof_one["dof"], DofOf(3, 2, 1));
  EXPECT_FALSE(dof_one["cf_matches"]);
  EXPECT_EQ(dof_one["identified_cf"], both);
  // Without --cf: the CF identified at the (start) pose.
  const json start = RunJson({"dof", kCubeOnL, "--json"});
  EXPECT_EQ(start["cf_source"], "identified");
  EXPECT_EQ(start["dof"], DofOf(3, 2, 1));
  const CommandResult text = RunCfplan({"dof", kCubeOnL, "--cf", both, "--pose", kCornerPose});
  EXPECT_EQ(text.exit_code, 0);
  EXPECT_THAT(text.out, HasSubstr("dof: 1 (translational 1, rotational 0)"));
}

TEST(CfplanDof, BadContactFormationsExitWithBadInput) {
  const CommandResult syntax = RunCfplan({"dof", kCubeOnL, "--cf", "A.q1-B.f0"});
  EXPECT_EQ(syntax.exit_code, 2);
  EXPECT_THAT(syntax.err, HasSubstr("--cf"));
  const CommandResult range = RunCfplan({"dof", kCubeOnL, "--cf", "A.f99-B.f0"});
  EXPECT_EQ(range.exit_code, 2);
  EXPECT_THAT(range.err, HasSubstr("f99"));
  // A PC that does not touch at the pose (the cube is free there).
  const json corner = RunJson({"identify", kCubeOnL, "--pose", kCornerPose, "--json"});
  const CommandResult apart =
      RunCfplan({"dof", kCubeOnL, "--cf", corner["cf"], "--pose", kFreePose});
  EXPECT_EQ(apart.exit_code, 2) << apart.out;
  EXPECT_THAT(apart.err, HasSubstr("cfplan: error: "));
}

TEST(CfplanIdentify, BadScenariosAndPosesExitWithBadInputNamingTheProblem) {
  TemporaryDirectory dir;
  const std::string cube = Data("models/paper/cube.obj");
  const std::string l_shape = Data("models/paper/l_shape.obj");
  const std::string parts = "moving: {mesh: " + cube + "}\nfixed: {mesh: " + l_shape + "}\n";
  struct Case {
    std::string yaml;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {parts + "start: {pose: [50, 40, 30, 1, 0, 0, 0]}\nshape: round\n",
       ":4:1: unknown key 'shape'"},
      {parts + "start: {pose: [50, 40, 30, 1, 0, 0]}\n", "start.pose: expected a list of 7"},
      {parts + "start: {pose: [50, 40, 30, 2, 0, 0, 0]}\n", "start.pose: quaternion"},
      {parts + "start: {pose: [50, 40, x, 1, 0, 0, 0]}\n", "start.pose[2]: 'x' is not a number"},
      {parts + "start: {pose: [50, 40, 30, 1, 0, 0, 0]}\ntolerance: {contact: -1}\n",
       "tolerance.contact: -1 must be positive"},
      {parts, "no --pose given and the scenario has no start.pose"},
      {"moving: {mesh: " + cube + "}\nfixed: {mesh: nowhere.obj}\n", "fixed.mesh: no such file"},
  };
  for (const Case& c : cases) {
    const std::string path = dir.File("bad.yaml");
    WriteTextFile(path, c.yaml);
    const CommandResult result = RunCfplan({"identify", path});
    EXPECT_EQ(result.exit_code, 2) << c.yaml;
    EXPECT_THAT(result.err, HasSubstr("cfplan: error: ")) << c.yaml;
    EXPECT_THAT(result.err, HasSubstr(c.expected)) << c.yaml;
    if (c.expected.rfind("no --pose", 0) != 0) {
      EXPECT_THAT(result.err, HasSubstr(path));
    }
  }
  const CommandResult missing = RunCfplan({"identify", dir.File("absent.yaml")});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.err, HasSubstr("absent.yaml"));
  for (const char* pose : {"1,2,3", "1,2,3,1,0,0,zero", "0,0,0,0,0,0,0"}) {
    const CommandResult result = RunCfplan({"identify", kCubeOnL, "--pose", pose});
    EXPECT_EQ(result.exit_code, 2) << pose;
    EXPECT_THAT(result.err, HasSubstr("--pose")) << pose;
  }
}

TEST(CfplanIdentify, ScenarioWithAnInvalidMeshExitsWithBadInput) {
  TemporaryDirectory dir;
  // A cube with its top face missing: not closed.
  WriteTextFile(dir.File("open_cube.obj"),
                "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                "f 1 4 3 2\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n");
  const std::string path = dir.File("scenario.yaml");
  WriteTextFile(path,
                "moving: {mesh: open_cube.obj}\nfixed: {mesh: " + Data("models/paper/l_shape.obj") +
                    "}\nstart: {pose: [0, 0, 100, 1, 0, 0, 0]}\n");
  const CommandResult result = RunCfplan({"identify", path});
  EXPECT_EQ(result.exit_code, 2) << result.out;
  EXPECT_THAT(result.err, HasSubstr("open_cube.obj"));
}

TEST(CfplanIdentify, BundledScenariosStartInOneFaceFaceContactAndEndValid) {
  for (const char* name : {"cube_on_l", "agh_4gon", "factory_8mm"}) {
    SCOPED_TRACE(name);
    const std::string scenario = Data(std::string("scenarios/") + name + ".yaml");
    const json start = RunJson({"identify", scenario, "--json"});
    ASSERT_EQ(start["pcs"].size(), 1u) << start.dump(2);
    EXPECT_EQ(start["pcs"][0]["type"], "f-f");
    EXPECT_EQ(start["dof"], DofOf(3, 2, 1));
    EXPECT_TRUE(start["degenerate"].empty());
    EXPECT_TRUE(start["locally_valid"]);
    EXPECT_TRUE(start["globally_valid"]);
  }
  // The peg-in-hole goals are the assembled poses: no contact, clear of the hole's walls.
  for (const char* name : {"agh_4gon", "factory_8mm"}) {
    SCOPED_TRACE(name);
    const json goal = RunJson({"identify", Data(std::string("scenarios/") + name + ".yaml"),
                               "--pose", "0,0,0,1,0,0,0", "--json"});
    EXPECT_EQ(goal["cf"], "");
    EXPECT_TRUE(goal["globally_valid"]);
  }
}

TEST(CfplanOut, WritesTheJsonDocumentAtomically) {
  TemporaryDirectory dir;
  const std::string out = dir.File("identify.json");
  const CommandResult result = RunCfplan({"identify", kCubeOnL, "--json", "--out", out});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(json::parse(ReadTextFile(out)), json::parse(result.out));
  EXPECT_EQ(dir.Entries(), std::vector<std::string>{"identify.json"});  // no temporary left
  // Text on stdout, JSON in the file.
  const std::string inspect_out = dir.File("cube.json");
  const CommandResult inspect =
      RunCfplan({"inspect", Data("models/paper/cube.obj"), "--out", inspect_out});
  ASSERT_EQ(inspect.exit_code, 0) << inspect.err;
  EXPECT_THAT(inspect.out, HasSubstr("vertices 8"));
  EXPECT_EQ(json::parse(ReadTextFile(inspect_out))["counts"]["faces"], 6);
}

TEST(CfplanOut, NothingIsWrittenOnFailure) {
  TemporaryDirectory dir;
  const std::string out = dir.File("identify.json");
  const CommandResult bad_pose = RunCfplan({"identify", kCubeOnL, "--pose", "1,2", "--out", out});
  EXPECT_EQ(bad_pose.exit_code, 2);
  EXPECT_FALSE(fs::exists(out));
  const std::string nested = dir.File("no/such/dir/identify.json");
  const CommandResult bad_dir = RunCfplan({"identify", kCubeOnL, "--out", nested});
  EXPECT_EQ(bad_dir.exit_code, 2);
  EXPECT_THAT(bad_dir.err, HasSubstr(nested));
  EXPECT_TRUE(bad_dir.out.empty());
  EXPECT_TRUE(dir.Entries().empty());
  // A failed run leaves an existing file as it was.
  WriteTextFile(out, "previous");
  EXPECT_EQ(RunCfplan({"identify", kCubeOnL, "--pose", "nan", "--out", out}).exit_code, 2);
  EXPECT_EQ(ReadTextFile(out), "previous");
  EXPECT_EQ(dir.Entries(), std::vector<std::string>{"identify.json"});
}

TEST(CfplanBench, CoreReportsImportAndIdentifyRows) {
  // The generated parts (up to 200,000 triangles) take minutes to import under the sanitizers:
  // there, their rows are left out (--skip-generated) and checked in the optimised build.
  std::vector<std::string> args = {"bench",  "core",    "--min-time", "0.001",
                                   "--json", "--quiet", "--scenario", kCubeOnL};
  if (testing::SanitizerBuild()) args.push_back("--skip-generated");
  const json result = RunJson(args);
  ASSERT_TRUE(result["import"].is_array());
  bool saw_cube = false;
  for (const json& row : result["import"]) {
    if (row["model"] == "models/paper/cube.obj") {
      saw_cube = true;
      EXPECT_GT(row["import_ms"].get<double>(), 0.0);
      EXPECT_GT(row["ratio_to_vertex_transform"].get<double>(), 0.0);
    }
  }
  EXPECT_TRUE(saw_cube);
  ASSERT_EQ(result["identify"].size(), 1u);
  const json& cube = result["identify"][0];
  EXPECT_EQ(cube["scenario"], "cube_on_l");
  EXPECT_GT(cube["identify_us_per_pose"].get<double>(), 0.0);
  // The pose set covers free, f-f, two-f-f, e-f and v-f poses, each verified by identification.
  std::vector<std::string> labels;
  for (const json& pose : cube["poses"]) labels.push_back(pose["label"]);
  EXPECT_THAT(labels, ::testing::UnorderedElementsAre("goal", "start", "free", "tilted on an edge",
                                                      "tilted on a vertex"));
  if (testing::SanitizerBuild()) {
    EXPECT_FALSE(result.contains("identify_generated"));
    EXPECT_FALSE(result.contains("import_generated"));
    return;
  }
  // The scale rows: each generated part rests on one vertex on the slab's top face (B.f5), and
  // nothing touches at the free pose.
  ASSERT_EQ(result["identify_generated"].size(), 6u);
  for (const json& row : result["identify_generated"]) {
    const std::string cf = row["cf"];
    EXPECT_EQ(cf.rfind("A.v", 0), 0u) << row["mesh"] << ": " << cf;
    EXPECT_NE(cf.find("-B.f5"), std::string::npos) << row["mesh"] << ": " << cf;
    EXPECT_EQ(cf.find('+'), std::string::npos) << row["mesh"] << ": " << cf;
    EXPECT_GT(row["contact_us"].get<double>(), 0.0);
    EXPECT_GT(row["free_us"].get<double>(), 0.0);
  }
}

}  // namespace
}  // namespace cfplan
