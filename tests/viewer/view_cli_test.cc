// End-to-end tests of `cfplan view`: the real binary on plans, graphs and samples the CLI made.
// The page's embedded scene is read back and compared with the library's parts and the input
// files; the .glb is decoded independently of the writer; bad input names the file and key,
// exits 2 and writes nothing. (The page in a real browser: browser_test.py.)

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cfplan/core/pose.h"
#include "cfplan/core/scenario.h"
#include "test_utilities/cli_runner.h"

namespace cfplan {
namespace {

using nlohmann::json;
using testing::ReadTextFile;
using testing::RunCfplan;
using testing::TemporaryDirectory;
using testing::WriteTextFile;

const std::string kCubeOnL = std::string(CFPLAN_DATA_DIR) + "/scenarios/cube_on_l.yaml";
const std::string kAgh = std::string(CFPLAN_DATA_DIR) + "/scenarios/agh_4gon.yaml";

// Plan, graph and samples of cube-on-L written by the CLI into `dir`.
void MakeInputs(const TemporaryDirectory& dir) {
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"plan", kCubeOnL, "--max-nodes", "12", "--seed", "4", "--out", dir.File("p.json")},
           {"graph", kCubeOnL, "--max-nodes", "12", "--seed", "4", "--out", dir.File("g.json")},
           {"sample", kCubeOnL, "-n", "10", "--seed", "4", "--out", dir.File("s.json")}}) {
    const auto run = RunCfplan(args);
    ASSERT_EQ(run.exit_code, 0) << args[0] << ": " << run.err;
  }
}

// The scene document inlined in a page written by `cfplan view`.
json SceneOfPage(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"cfplan-scene\">";
  const std::size_t begin = html.find(open);
  EXPECT_NE(begin, std::string::npos);
  const std::size_t end = html.find("</script>", begin);
  return json::parse(html.substr(begin + open.size(), end - begin - open.size()));
}

TEST(CfplanView, PageHoldsTheLibrarysPartsAndTheInputFiles) {
  TemporaryDirectory dir;
  MakeInputs(dir);
  const auto run =
      RunCfplan({"view", kCubeOnL, "--plan", dir.File("p.json"), "--graph", dir.File("g.json"),
                 "--samples", dir.File("s.json"), "--out", dir.File("view.html")});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string html = ReadTextFile(dir.File("view.html"));
  // Self-contained: nothing is loaded from elsewhere.
  for (const char* external : {"<script src", "<link", "@import", "<iframe"}) {
    EXPECT_EQ(html.find(external), std::string::npos) << external;
  }
  EXPECT_NE(html.find("CfplanVendor"), std::string::npos);
  EXPECT_NE(html.find("The MIT License"), std::string::npos);  // three.js's licence
  const json scene = SceneOfPage(html);

  const ContactPair pair = ScenarioContactPair(LoadScenario(kCubeOnL));
  for (const auto& [key, P] :
       {std::pair<const char*, const Polyhedron*>{"A", &pair.moving()}, {"B", &pair.fixed()}}) {
    const json& part = scene["parts"][key];
    ASSERT_EQ(part["faces"].size(), static_cast<std::size_t>(P->num_faces())) << key;
    EXPECT_EQ(part["vertices"].size(), 3u * P->num_vertices()) << key;
    EXPECT_EQ(part["edges"].size(), 2u * P->num_edges()) << key;
    for (int f = 0; f < P->num_faces(); ++f) {
      const auto& triangles = P->face(FaceIndex(f)).triangles;
      ASSERT_EQ(part["faces"][f].size(), 3 * triangles.size()) << key << ".f" << f;
      EXPECT_EQ(part["faces"][f][0], triangles[0][0].value());
    }
  }
  const json plan = json::parse(ReadTextFile(dir.File("p.json")));
  const json& frames = scene["plan"]["frames"];
  // The animation is the dense path, pose by pose.
  ASSERT_EQ(frames.size(), plan["path"].size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    EXPECT_EQ(frames[i]["cf"], plan["path"][i]["cf"]) << i;
    EXPECT_EQ(frames[i]["pose"], plan["path"][i]["pose"]) << i;
  }
  const json graph = json::parse(ReadTextFile(dir.File("g.json")));
  ASSERT_EQ(scene["graph"]["nodes"].size(), graph["nodes"].size());
  EXPECT_EQ(scene["graph"]["edges"].size(), graph["edges"].size());
  EXPECT_EQ(scene["graph"]["nodes"][0]["cf"], graph["nodes"][0]["cf"]);
  const json samples = json::parse(ReadTextFile(dir.File("s.json")));
  EXPECT_EQ(scene["samples"]["poses"].size(), samples["samples"].size());
  EXPECT_EQ(scene["samples"]["cf"], samples["cf"]);
}

TEST(CfplanView, EqualInputsGiveByteIdenticalFiles) {
  TemporaryDirectory dir;
  MakeInputs(dir);
  for (const char* name : {"1", "2"}) {
    const auto run = RunCfplan({"view", kCubeOnL, "--plan", dir.File("p.json"), "--graph",
                                dir.File("g.json"), "--out", dir.File(std::string(name) + ".html"),
                                "--gltf", dir.File(std::string(name) + ".glb"), "--quiet"});
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_TRUE(run.out.empty()) << run.out;  // --quiet
  }
  EXPECT_EQ(ReadTextFile(dir.File("1.html")), ReadTextFile(dir.File("2.html")));
  EXPECT_EQ(ReadTextFile(dir.File("1.glb")), ReadTextFile(dir.File("2.glb")));
  EXPECT_FALSE(ReadTextFile(dir.File("1.glb")).empty());
}

std::uint32_t Uint32At(const std::string& bytes, std::size_t at) {
  std::uint32_t value = 0;
  for (int i = 3; i >= 0; --i) value = (value << 8) | static_cast<unsigned char>(bytes[at + i]);
  return value;
}

float FloatAt(const std::string& bytes, std::size_t at) {
  const std::uint32_t bits = Uint32At(bytes, at);
  float value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

TEST(CfplanView, GltfHoldsBAndAAnimatedThroughEveryWaypoint) {
  TemporaryDirectory dir;
  MakeInputs(dir);
  const auto run = RunCfplan({"view", kCubeOnL, "--plan", dir.File("p.json"), "--gltf",
                              dir.File("scene.glb"), "--fps", "10"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(dir.Entries(), (std::vector<std::string>{"g.json", "p.json", "s.json", "scene.glb"}));
  const std::string glb = ReadTextFile(dir.File("scene.glb"));
  ASSERT_GE(glb.size(), 28u);
  EXPECT_EQ(Uint32At(glb, 0), 0x46546C67u);  // "glTF"
  EXPECT_EQ(Uint32At(glb, 4), 2u);
  EXPECT_EQ(Uint32At(glb, 8), glb.size());
  const std::uint32_t json_length = Uint32At(glb, 12);
  EXPECT_EQ(json_length % 4, 0u);
  const json gltf = json::parse(glb.substr(20, json_length));
  const std::size_t binary = 20 + json_length + 8;
  ASSERT_EQ(Uint32At(glb, 20 + json_length), gltf["buffers"][0]["byteLength"]);
  EXPECT_EQ(Uint32At(glb, 20 + json_length + 4), 0x004E4942u);  // "BIN\0"

  ASSERT_EQ(gltf["nodes"].size(), 3u);
  EXPECT_EQ(gltf["nodes"][1]["name"], "B");
  EXPECT_EQ(gltf["nodes"][2]["name"], "A");
  EXPECT_EQ(gltf["nodes"][0]["scale"][0], 0.001);  // mm
  const ContactPair pair = ScenarioContactPair(LoadScenario(kCubeOnL));
  int triangles_a = 0;
  for (const Face& f : pair.moving().faces()) triangles_a += static_cast<int>(f.triangles.size());
  const int position_a = gltf["meshes"][1]["primitives"][0]["attributes"]["POSITION"];
  EXPECT_EQ(gltf["accessors"][position_a]["count"], 3 * triangles_a);

  const json plan = json::parse(ReadTextFile(dir.File("p.json")));
  const json& waypoints = plan["path"];  // the animation's keys: every pose of the dense path
  ASSERT_EQ(gltf["animations"].size(), 1u);
  const json& animation = gltf["animations"][0];
  EXPECT_EQ(animation["extras"]["cfs"].size(), waypoints.size());
  const json& times = gltf["accessors"][animation["samplers"][0]["input"].get<int>()];
  EXPECT_EQ(times["count"], waypoints.size());
  EXPECT_NEAR(times["max"][0].get<double>(), (waypoints.size() - 1) / 10.0, 1e-5);
  // The translations decoded from the binary chunk are the waypoints' (float precision).
  const json& output = gltf["accessors"][animation["samplers"][0]["output"].get<int>()];
  const json& view = gltf["bufferViews"][output["bufferView"].get<int>()];
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      const float value =
          FloatAt(glb, binary + view["byteOffset"].get<std::size_t>() + 4 * (3 * i + k));
      EXPECT_NEAR(value, waypoints[i]["pose"][k].get<double>(), 1e-4) << i << "," << k;
    }
  }
}

// A bad input file: exit 2, a message naming the file and `key`, nothing written.
void ExpectRefused(const std::vector<std::string>& view_args, const std::string& file,
                   const std::string& key, const TemporaryDirectory& dir) {
  const std::vector<std::string> before = dir.Entries();
  std::vector<std::string> args = view_args;
  args.insert(args.end(), {"--out", dir.File("view.html"), "--gltf", dir.File("scene.glb")});
  const auto run = RunCfplan(args);
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_NE(run.err.find("cfplan: error: " + file), std::string::npos) << run.err;
  EXPECT_NE(run.err.find(key), std::string::npos) << run.err;
  EXPECT_EQ(dir.Entries(), before) << run.err;
}

TEST(CfplanView, BadPlanFilesNameTheFileAndKey) {
  TemporaryDirectory dir;
  MakeInputs(dir);
  json plan = json::parse(ReadTextFile(dir.File("p.json")));
  const std::string bad = dir.File("bad.json");
  const std::vector<std::string> view = {"view", kCubeOnL, "--plan", bad};
  ExpectRefused({"view", kCubeOnL, "--plan", dir.File("none.json")}, dir.File("none.json"),
                "cannot open", dir);
  WriteTextFile(bad, "{\"waypoints\": [");
  ExpectRefused(view, bad, "not valid JSON", dir);
  json copy = plan;
  copy.erase("path");  // an older plan file without the dense path: its waypoints are shown
  copy.erase("waypoints");
  WriteTextFile(bad, copy.dump());
  ExpectRefused(view, bad, "waypoints: missing key", dir);
  copy = plan;
  copy["path"][1]["pose"].erase(copy["path"][1]["pose"].begin());
  WriteTextFile(bad, copy.dump());
  ExpectRefused(view, bad, "path[1].pose: expected a pose", dir);
  copy = plan;
  copy["path"][0]["pose"][3] = 2.0;
  WriteTextFile(bad, copy.dump());
  ExpectRefused(view, bad, "path[0].pose", dir);
  copy = plan;
  copy["path"][0]["cf"] = 7;
  WriteTextFile(bad, copy.dump());
  ExpectRefused(view, bad, "path[0].cf: expected string", dir);
  copy = plan;
  copy["path"][0]["cf"] = "A.f0-B.f99";
  WriteTextFile(bad, copy.dump());
  ExpectRefused(view, bad, "path[0].cf", dir);
}

TEST(CfplanView, APlanForAnotherScenariosMeshesIsRefused) {
  TemporaryDirectory dir;
  MakeInputs(dir);
  ExpectRefused({"view", kAgh, "--plan", dir.File("p.json")}, dir.File("p.json"),
                "another scenario's meshes", dir);
  ExpectRefused({"view", kAgh, "--graph", dir.File("g.json")}, dir.File("g.json"),
                "another scenario's meshes", dir);
  ExpectRefused({"view", kAgh, "--samples", dir.File("s.json")}, dir.File("s.json"),
                "another scenario's meshes", dir);
}

TEST(CfplanView, BadGraphAndSamplesFilesNameTheFileAndKey) {
  TemporaryDirectory dir;
  MakeInputs(dir);
  const std::string bad = dir.File("bad.json");
  json graph = json::parse(ReadTextFile(dir.File("g.json")));
  graph["edges"][0]["child"] = 999;
  WriteTextFile(bad, graph.dump());
  ExpectRefused({"view", kCubeOnL, "--graph", bad}, bad, "edges[0]: node index out of range", dir);
  graph = json::parse(ReadTextFile(dir.File("g.json")));
  graph["nodes"][2]["dof"].erase("t");
  WriteTextFile(bad, graph.dump());
  ExpectRefused({"view", kCubeOnL, "--graph", bad}, bad, "nodes[2].dof.t: missing key", dir);
  json samples = json::parse(ReadTextFile(dir.File("s.json")));
  samples["samples"][3][2] = 55.0;  // lifted off the floor: the CF no longer holds
  WriteTextFile(bad, samples.dump());
  ExpectRefused({"view", kCubeOnL, "--samples", bad}, bad, "does not hold at samples[3]", dir);
}

TEST(CfplanView, NeedsAnOutputAndLeavesNothingWhenAWriteFails) {
  TemporaryDirectory dir;
  const auto none = RunCfplan({"view", kCubeOnL});
  EXPECT_EQ(none.exit_code, 2) << none.err;
  EXPECT_NE(none.err.find("--out"), std::string::npos) << none.err;
  const auto run = RunCfplan(
      {"view", kCubeOnL, "--out", dir.File("view.html"), "--gltf", dir.File("missing/scene.glb")});
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_NE(run.err.find("missing/scene.glb"), std::string::npos) << run.err;
  EXPECT_TRUE(dir.Entries().empty()) << run.err;  // the page written first is removed again
}

}  // namespace
}  // namespace cfplan
