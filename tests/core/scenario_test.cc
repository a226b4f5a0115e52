#include "cfplan/core/scenario.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "cfplan/core/pose.h"
#include "test_utilities/cli_runner.h"
#include "test_utilities/expect.h"

namespace cfplan {
namespace {

namespace fs = std::filesystem;
using cfplan::testing::TemporaryDirectory;
using cfplan::testing::WriteTextFile;

// A directory with two (never imported) mesh files and a scenario written from text.
class ScenarioFiles {
 public:
  ScenarioFiles() {
    fs::create_directory(dir_.File("models"));
    WriteTextFile(dir_.File("models/a.obj"), "# A\n");
    WriteTextFile(dir_.File("models/b.stl"), "solid B\n");
  }
  // Writes `yaml` as scenario.yaml and returns its path.
  std::string Write(const std::string& yaml) const {
    WriteTextFile(dir_.File("scenario.yaml"), yaml);
    return dir_.File("scenario.yaml");
  }
  std::string Model(const std::string& name) const { return dir_.File("models/" + name); }

 private:
  TemporaryDirectory dir_;
};

constexpr const char* kParts = "moving: {mesh: models/a.obj}\nfixed: {mesh: models/b.stl}\n";

TEST(LoadScenario, LoadsEveryField) {
  ScenarioFiles files;
  const std::string path = files.Write(
      "name: test scenario\n"
      "description: a cube on a floor\n"
      "units: mm\n"
      "moving:\n"
      "  mesh: models/a.obj\n"
      "  pose: [1, 2, 3, 0, 1, 0, 0]\n"
      "  scale: 0.001\n"
      "fixed: {mesh: ./models/../models/b.stl}\n"
      "start: {pose: [0, 0, 0.5, 1, 0, 0, 0], cf: \"A.f1-B.f0\"}\n"
      "goal:\n"
      "  cf: A.f2-B.f3+A.f0-B.f1\n"
      "tolerance: {contact: 1e-8, import: 2e-5, angle: 1e-7}\n");
  const Scenario s = LoadScenario(path);
  EXPECT_EQ(s.path, fs::path(path).lexically_normal().string());
  EXPECT_EQ(s.name, "test scenario");
  EXPECT_EQ(s.description, "a cube on a floor");
  EXPECT_EQ(s.units, "mm");
  EXPECT_EQ(s.moving.mesh, files.Model("a.obj"));
  EXPECT_EQ(s.fixed.mesh, files.Model("b.stl"));
  EXPECT_TRUE(fs::path(s.moving.mesh).is_absolute());
  EXPECT_DOUBLE_EQ(s.moving.scale, 0.001);
  EXPECT_DOUBLE_EQ(s.fixed.scale, 1.0);
  EXPECT_TRUE(s.moving.X_PM.translation().isApprox(Eigen::Vector3d(1, 2, 3)));
  // Quaternion (0, 1, 0, 0): half turn about x.
  EXPECT_TRUE(
      s.moving.X_PM.linear().isApprox(Eigen::Vector3d(1, -1, -1).asDiagonal().toDenseMatrix()));
  EXPECT_TRUE(s.fixed.X_PM.isApprox(Eigen::Isometry3d::Identity()));
  ASSERT_TRUE(s.start.X_BA.has_value());
  EXPECT_DOUBLE_EQ(s.start.X_BA->translation().z(), 0.5);
  ASSERT_TRUE(s.start.cf.has_value());
  EXPECT_EQ(s.start.cf->ToString(), "A.f1-B.f0");
  EXPECT_FALSE(s.goal.X_BA.has_value());
  ASSERT_TRUE(s.goal.cf.has_value());
  EXPECT_EQ(s.goal.cf->size(), 2);
  EXPECT_DOUBLE_EQ(s.relative_contact_tolerance, 1e-8);
  EXPECT_DOUBLE_EQ(s.relative_import_tolerance, 2e-5);
  EXPECT_DOUBLE_EQ(s.angular_tolerance, 1e-7);
}

TEST(LoadScenario, MinimalFileGetsDefaults) {
  ScenarioFiles files;
  const Scenario s = LoadScenario(files.Write(kParts));
  EXPECT_EQ(s.name, "scenario");  // the file's stem
  EXPECT_EQ(s.units, "");
  EXPECT_FALSE(s.start.X_BA || s.start.cf || s.goal.X_BA || s.goal.cf);
  EXPECT_DOUBLE_EQ(s.relative_contact_tolerance, kDefaultRelativeContactTolerance);
  EXPECT_DOUBLE_EQ(s.relative_import_tolerance, kDefaultRelativeImportTolerance);
  EXPECT_DOUBLE_EQ(s.angular_tolerance, kDefaultAngularTolerance);
}

TEST(LoadScenario, UnknownKeyNamesTheKeyAndLine) {
  ScenarioFiles files;
  const std::string path = files.Write(std::string(kParts) + "colour: red\n");
  CFPLAN_EXPECT_THROWS_MESSAGE(LoadScenario(path), path + ":3:1: unknown key 'colour'");
}

TEST(LoadScenario, UnknownNestedKeyNamesTheKeyPath) {
  ScenarioFiles files;
  const std::string path =
      files.Write("moving: {mesh: models/a.obj}\nfixed:\n  mesh: models/b.stl\n  posture: [0]\n");
  CFPLAN_EXPECT_THROWS_MESSAGE(LoadScenario(path), ":4:3: unknown key 'fixed.posture'");
  const std::string tolerance =
      files.Write(std::string(kParts) + "tolerance: {contact: 1e-9, lenght: 2}\n");
  CFPLAN_EXPECT_THROWS_MESSAGE(LoadScenario(tolerance), "unknown key 'tolerance.lenght'");
}

TEST(LoadScenario, MissingMeshKeyOrSectionIsNamed) {
  ScenarioFiles files;
  CFPLAN_EXPECT_THROWS_MESSAGE(
      LoadScenario(files.Write("moving: {mesh: models/a.obj}\nfixed: {pose: [0,0,0,1,0,0,0]}\n")),
      "missing key 'fixed.mesh'");
  CFPLAN_EXPECT_THROWS_MESSAGE(LoadScenario(files.Write("fixed: {mesh: models/b.stl}\n")),
                               "missing key 'moving'");
}

TEST(LoadScenario, MissingMeshFileIsNamedWithItsResolvedPath) {
  ScenarioFiles files;
  const std::string path =
      files.Write("moving: {mesh: models/a.obj}\nfixed: {mesh: models/nope.stl}\n");
  CFPLAN_EXPECT_THROWS_MESSAGE(LoadScenario(path),
                               ":2:15: fixed.mesh: no such file '" + files.Model("nope.stl") + "'");
}

TEST(LoadScenario, BadPoseLengthIsNamed) {
  ScenarioFiles files;
  const std::string path = files.Write(std::string(kParts) + "goal: {pose: [0, 0, 0, 1, 0, 0]}\n");
  CFPLAN_EXPECT_THROWS_MESSAGE(LoadScenario(path), ":3:14: goal.pose: expected a list of 7");
  CFPLAN_EXPECT_THROWS_MESSAGE(LoadScenario(path), "got 6");
  CFPLAN_EXPECT_THROWS_MESSAGE(
      LoadScenario(files.Write(std::string(kParts) + "start: {pose: 3}\n")), "start.pose");
}

TEST(LoadScenario, NonUnitQuaternionIsNamed) {
  ScenarioFiles files;
  const std::string path =
      files.Write(std::string(kParts) + "goal:\n  pose: [0, 0, 0, 1, 0.5, 0, 0]\n");
  CFPLAN_EXPECT_THROWS_MESSAGE(LoadScenario(path), ":4:9: goal.pose: quaternion");
  CFPLAN_EXPECT_THROWS_MESSAGE(LoadScenario(path), "is not unit");
}

TEST(LoadScenario, NonNumericValueNamesTheElementAndLine) {
  ScenarioFiles files;
  const std::string path = files.Write(std::string(kParts) +
                                       "goal:\n"
                                       "  pose:\n"
                                       "    - 0\n    - 0\n    - 0\n    - abc\n"
                                       "    - 0\n    - 0\n    - 0\n");
  CFPLAN_EXPECT_THROWS_MESSAGE(LoadScenario(path), ":8:7: goal.pose[3]: 'abc' is not a number");
  CFPLAN_EXPECT_THROWS_MESSAGE(
      LoadScenario(files.Write(std::string(kParts) + "start: {pose: [0, .nan, 0, 1, 0, 0, 0]}\n")),
      "start.pose[1]: '.nan' is not a finite number");
}

TEST(LoadScenario, NonPositiveToleranceOrScaleIsNamed) {
  ScenarioFiles files;
  CFPLAN_EXPECT_THROWS_MESSAGE(
      LoadScenario(files.Write(std::string(kParts) + "tolerance: {contact: -1e-9}\n")),
      ":3:22: tolerance.contact: -1e-9 must be positive");
  CFPLAN_EXPECT_THROWS_MESSAGE(
      LoadScenario(files.Write(std::string(kParts) + "tolerance:\n  import: 0\n")),
      "tolerance.import: 0 must be positive");
  CFPLAN_EXPECT_THROWS_MESSAGE(LoadScenario(files.Write("moving: {mesh: models/a.obj, scale: -2}\n"
                                                        "fixed: {mesh: models/b.stl}\n")),
                               "moving.scale: -2 is outside [1e-06, 1e+06]");
}

TEST(LoadScenario, BadUnitsCfOrTypeIsNamed) {
  ScenarioFiles files;
  CFPLAN_EXPECT_THROWS_MESSAGE(LoadScenario(files.Write(std::string(kParts) + "units: furlong\n")),
                               "units: 'furlong' is not one of m, cm, mm, in");
  CFPLAN_EXPECT_THROWS_MESSAGE(
      LoadScenario(files.Write(std::string(kParts) + "start: {cf: \"A.x1-B.f0\"}\n")),
      ":3:13: start.cf: ");
  CFPLAN_EXPECT_THROWS_MESSAGE(LoadScenario(files.Write(std::string(kParts) + "goal: [1, 2]\n")),
                               "goal: expected a mapping");
  CFPLAN_EXPECT_THROWS_MESSAGE(LoadScenario(files.Write("moving: models/a.obj\n")),
                               "moving: expected a mapping");
  CFPLAN_EXPECT_THROWS_MESSAGE(LoadScenario(files.Write("- 1\n- 2\n")), "must be a mapping");
}

TEST(LoadScenario, YamlSyntaxErrorNamesTheLine) {
  ScenarioFiles files;
  const std::string path = files.Write(std::string(kParts) + "goal: {pose: [0, 0\n");
  CFPLAN_EXPECT_THROWS_MESSAGE(LoadScenario(path), path + ":");
  CFPLAN_EXPECT_THROWS_MESSAGE(LoadScenario(path), "YAML syntax error");
}

TEST(LoadScenario, MissingFileThrowsNamingIt) {
  TemporaryDirectory dir;
  const std::string path = dir.File("absent.yaml");
  CFPLAN_EXPECT_THROWS_MESSAGE(LoadScenario(path), "cannot read scenario file '" + path + "'");
  CFPLAN_EXPECT_THROWS_MESSAGE(LoadScenario(dir.path()), "cannot read scenario file");
}

std::string PaperModel(const std::string& name) {
  return (fs::path(CFPLAN_DATA_DIR) / "models" / "paper" / name).string();
}

TEST(ScenarioContactPair, AppliesPartPoseScaleAndTolerances) {
  TemporaryDirectory dir;
  const std::string path = dir.File("scenario.yaml");
  WriteTextFile(path, "moving: {mesh: " + PaperModel("cube.obj") +
                          ", pose: [1, 2, 3, 1, 0, 0, 0], scale: 0.5}\n"
                          "fixed: {mesh: " +
                          PaperModel("l_shape.obj") +
                          "}\n"
                          "tolerance: {contact: 1e-7}\n");
  const ContactPair pair = ScenarioContactPair(LoadScenario(path));
  // Scaled cube: [-5, 5]^3, then moved by (1, 2, 3).
  EXPECT_TRUE(pair.moving().bounding_box().min().isApprox(Eigen::Vector3d(-4, -3, -2)));
  EXPECT_TRUE(pair.moving().bounding_box().max().isApprox(Eigen::Vector3d(6, 7, 8)));
  EXPECT_EQ(pair.moving().num_faces(), 6);
  EXPECT_EQ(pair.fixed().num_faces(), 8);
  // Length tolerance: relative 1e-7 of the larger diagonal (the L-shape's).
  EXPECT_NEAR(pair.tolerances().length, 1e-7 * pair.fixed().diagonal(), 1e-18);
}

TEST(ScenarioContactPair, PartPoseKeepsElementIndices) {
  TemporaryDirectory dir;
  const std::string plain = dir.File("plain.yaml");
  const std::string turned = dir.File("turned.yaml");
  const std::string fixed = "fixed: {mesh: " + PaperModel("l_shape.obj") + "}\n";
  WriteTextFile(plain, "moving: {mesh: " + PaperModel("cube.obj") + "}\n" + fixed);
  // A quarter turn about z, then a shift.
  WriteTextFile(turned, "moving: {mesh: " + PaperModel("cube.obj") +
                            ", pose: [5, 0, 0, 0.7071067811865476, 0, 0, 0.7071067811865476]}\n" +
                            fixed);
  const ContactPair a = ScenarioContactPair(LoadScenario(plain));
  const ContactPair b = ScenarioContactPair(LoadScenario(turned));
  const Eigen::Isometry3d X = LoadScenario(turned).moving.X_PM;
  ASSERT_EQ(a.moving().num_faces(), b.moving().num_faces());
  for (int f = 0; f < a.moving().num_faces(); ++f) {
    const FaceIndex i(f);
    EXPECT_TRUE((X.linear() * a.moving().face(i).n_P).isApprox(b.moving().face(i).n_P)) << f;
  }
  for (int v = 0; v < a.moving().num_vertices(); ++v) {
    const VertexIndex i(v);
    EXPECT_TRUE((X * a.moving().vertex(i).p_P).isApprox(b.moving().vertex(i).p_P)) << v;
  }
}

TEST(ScenarioContactPair, CfIndexOutOfRangeIsNamed) {
  TemporaryDirectory dir;
  const std::string path = dir.File("scenario.yaml");
  WriteTextFile(path, "moving: {mesh: " + PaperModel("cube.obj") + "}\nfixed: {mesh: " +
                          PaperModel("l_shape.obj") + "}\ngoal: {cf: \"A.f0-B.f42\"}\n");
  const Scenario scenario = LoadScenario(path);
  CFPLAN_EXPECT_THROWS_MESSAGE(ScenarioContactPair(scenario), path + ":3:12: goal.cf: ");
  CFPLAN_EXPECT_THROWS_MESSAGE(ScenarioContactPair(scenario), "f42");
}

TEST(LoadScenario, DuplicateKeysAtEveryLevelNameTheKeyAndBothLines) {
  ScenarioFiles files;
  const std::string start = "start: {pose: [0, 0, 1, 1, 0, 0, 0]}\n";
  CFPLAN_EXPECT_THROWS_MESSAGE(
      LoadScenario(files.Write(std::string(kParts) + "moving: {mesh: models/b.stl}\n")),
      ":3:1: duplicate key 'moving' (first at 1:1)");
  CFPLAN_EXPECT_THROWS_MESSAGE(LoadScenario(files.Write(std::string(kParts) + start + start)),
                               ":4:1: duplicate key 'start' (first at 3:1)");
  CFPLAN_EXPECT_THROWS_MESSAGE(
      LoadScenario(
          files.Write(std::string(kParts) + "tolerance: {contact: 1e-9, contact: 1e-8}\n")),
      ":3:28: duplicate key 'tolerance.contact' (first at 3:13)");
  CFPLAN_EXPECT_THROWS_MESSAGE(
      LoadScenario(files.Write(std::string(kParts) + "tolerance:\n  angle: 1e-9\n  angle: 2e-9\n")),
      ":5:3: duplicate key 'tolerance.angle' (first at 4:3)");
  CFPLAN_EXPECT_THROWS_MESSAGE(
      LoadScenario(files.Write("moving: {mesh: models/a.obj, mesh: models/b.stl}\n"
                               "fixed: {mesh: models/b.stl}\n")),
      "duplicate key 'moving.mesh'");
  // Unknown sections are checked as deep as they go (the key is reported before it is unknown).
  CFPLAN_EXPECT_THROWS_MESSAGE(
      LoadScenario(files.Write(std::string(kParts) + "extra: [{a: {b: 1, b: 2}}]\n")),
      "duplicate key 'extra[0].a.b'");
  // Equal after quoting or through an anchor: still the same key.
  CFPLAN_EXPECT_THROWS_MESSAGE(
      LoadScenario(files.Write(std::string(kParts) + "units: mm\n\"units\": cm\n")),
      "duplicate key 'units'");
  CFPLAN_EXPECT_THROWS_MESSAGE(
      LoadScenario(files.Write(std::string(kParts) + "&k units: mm\n*k : cm\n")),
      "duplicate key 'units'");
}

TEST(LoadScenario, AliasesAreAcceptedAndAreNotExpandedExponentially) {
  ScenarioFiles files;
  const Scenario s =
      LoadScenario(files.Write(std::string(kParts) + "name: &n twin\ndescription: *n\n"));
  EXPECT_EQ(s.description, "twin");
  // "Billion laughs": checking is linear in the text, and the unknown key is reported.
  std::string laughs = std::string(kParts) + "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < 20; ++i) {
    laughs += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int j = 0; j < 10; ++j) laughs += (j ? ", *a" : "*a") + std::to_string(i - 1);
    laughs += "]\n";
  }
  CFPLAN_EXPECT_THROWS_MESSAGE(LoadScenario(files.Write(laughs)), "unknown key 'a0'");
}

TEST(LoadScenario, ASecondDocumentIsAnError) {
  ScenarioFiles files;
  CFPLAN_EXPECT_THROWS_MESSAGE(
      LoadScenario(files.Write(std::string(kParts) + "---\nmoving: {mesh: models/b.stl}\n")),
      ":3:1: a second YAML document; a scenario file holds one document");
}

TEST(LoadScenario, NumbersFollowTheGrammarOfTheCommandLine) {
  ScenarioFiles files;
  const std::string path =
      files.Write(std::string(kParts) + "start: {pose: [1e-320, \"2\", +3, 1, 0, 0, 0]}\n");
  const Scenario s = LoadScenario(path);
  EXPECT_EQ(s.start.X_BA->translation(), Eigen::Vector3d(1e-320, 2, 3));
  EXPECT_EQ(s.start.pose_where, path + ":3:15: start.pose");
  CFPLAN_EXPECT_THROWS_MESSAGE(
      LoadScenario(files.Write(std::string(kParts) + "start: {pose: [0x10, 0, 0, 1, 0, 0, 0]}\n")),
      ":3:16: start.pose[0]: '0x10' is not a number");
  CFPLAN_EXPECT_THROWS_MESSAGE(
      LoadScenario(files.Write(std::string(kParts) + "start: {pose: [1e400, 0, 0, 1, 0, 0, 0]}\n")),
      "start.pose[0]: '1e400' is out of range (the largest number is 1.79769e+308)");
}

TEST(LoadScenario, TolerancesAndScalesOutOfRangeAreNamed) {
  ScenarioFiles files;
  CFPLAN_EXPECT_THROWS_MESSAGE(
      LoadScenario(files.Write(std::string(kParts) + "tolerance: {contact: 1e10}\n")),
      ":3:22: tolerance.contact: 1e10 is too large: the range is (0, 0.01)");
  CFPLAN_EXPECT_THROWS_MESSAGE(
      LoadScenario(files.Write(std::string(kParts) + "tolerance: {import: 1e10}\n")),
      ":3:21: tolerance.import: 1e10 is too large: the range is (0, 0.01)");
  CFPLAN_EXPECT_THROWS_MESSAGE(
      LoadScenario(files.Write(std::string(kParts) + "tolerance: {angle: 0.5}\n")),
      "tolerance.angle: 0.5 is too large: the range is (0, 0.01) rad");
  CFPLAN_EXPECT_THROWS_MESSAGE(
      LoadScenario(files.Write("moving: {mesh: models/a.obj, scale: 1e300}\n"
                               "fixed: {mesh: models/b.stl}\n")),
      ":1:37: moving.scale: 1e300 is outside [1e-06, 1e+06]");
}

TEST(LoadScenario, OnlyRegularFilesWithinTheSizeLimitAreRead) {
  ScenarioFiles files;
  CFPLAN_EXPECT_THROWS_MESSAGE(LoadScenario("/dev/zero"),
                               "cannot read scenario file '/dev/zero': it is a character device");
  const std::string path = files.Write(std::string(kParts) + "# " + std::string(300, 'x') + "\n");
  ScenarioLoadOptions options;
  options.max_file_bytes = 200;
  CFPLAN_EXPECT_THROWS_MESSAGE(LoadScenario(path, options), "is more than the limit of 200 bytes");
  options.max_file_bytes = 1000;
  options.max_mesh_file_bytes = 1234;
  EXPECT_EQ(LoadScenario(path, options).max_mesh_file_bytes, 1234u);
}

TEST(ScenarioContactPair, MeshesOverTheSizeLimitAreRefused) {
  TemporaryDirectory dir;
  const std::string path = dir.File("scenario.yaml");
  WriteTextFile(path, "moving: {mesh: " + PaperModel("cube.obj") +
                          "}\nfixed: {mesh: " + PaperModel("l_shape.obj") + "}\n");
  ScenarioLoadOptions options;
  options.max_mesh_file_bytes = 10;
  CFPLAN_EXPECT_THROWS_MESSAGE(ScenarioContactPair(LoadScenario(path, options)),
                               "cannot read moving.mesh '" + PaperModel("cube.obj") + "'");
}

TEST(ScenarioContactPair, PosesFarOutsideTheModelsAreNamedNotBlamedOnTheMesh) {
  TemporaryDirectory dir;
  const std::string path = dir.File("scenario.yaml");
  const std::string fixed = "fixed: {mesh: " + PaperModel("l_shape.obj") + "}\n";
  WriteTextFile(path, "moving: {mesh: " + PaperModel("cube.obj") +
                          ", pose: [1e300, 0, 0, 1, 0, 0, 0]}\n" + fixed);
  CFPLAN_EXPECT_THROWS_MESSAGE(ScenarioContactPair(LoadScenario(path)), path + ":1:");
  CFPLAN_EXPECT_THROWS_MESSAGE(ScenarioContactPair(LoadScenario(path)),
                               "moving.pose: moves the mesh by 1e+300, more than 10000 x");
  WriteTextFile(path, "moving: {mesh: " + PaperModel("cube.obj") + "}\n" + fixed +
                          "goal: {pose: [0, 0, 1e300, 1, 0, 0, 0]}\n");
  CFPLAN_EXPECT_THROWS_MESSAGE(ScenarioContactPair(LoadScenario(path)),
                               path + ":3:14: goal.pose: puts A 1e+300 from B");
  // Within range: accepted, and CheckPoseRange agrees at the limit.
  WriteTextFile(path, "moving: {mesh: " + PaperModel("cube.obj") + "}\n" + fixed);
  const ContactPair pair = ScenarioContactPair(LoadScenario(path));
  const double diagonal = std::max(pair.moving().diagonal(), pair.fixed().diagonal());
  const Eigen::Vector3d c_B = pair.fixed().bounding_box().center();
  const Eigen::Vector3d c_A = pair.moving().bounding_box().center();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() =
      c_B - c_A + Eigen::Vector3d(0.99 * kMaxPoseDistanceInDiagonals * diagonal, 0, 0);
  CheckPoseRange(pair, X, "--pose");
  X.translation().x() *= 1.02;
  CFPLAN_EXPECT_THROWS_MESSAGE(CheckPoseRange(pair, X, "--pose"), "--pose: puts A ");
}

TEST(LoadScenario, BundledScenariosLoadAndPointIntoDataModels) {
  const fs::path scenarios = fs::path(CFPLAN_DATA_DIR) / "scenarios";
  const std::string models = (fs::path(CFPLAN_DATA_DIR) / "models").lexically_normal().string();
  int count = 0;
  // Also those of scenarios/large/, kept out of the suites that graph every bundled scenario.
  for (const auto& entry : fs::recursive_directory_iterator(scenarios)) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    const Scenario s = LoadScenario(entry.path().string());
    EXPECT_EQ(s.moving.mesh.rfind(models, 0), 0u) << s.moving.mesh;
    EXPECT_EQ(s.fixed.mesh.rfind(models, 0), 0u) << s.fixed.mesh;
    EXPECT_TRUE(s.start.X_BA.has_value());
    EXPECT_TRUE(s.goal.X_BA.has_value() || s.goal.cf.has_value());
    ++count;
  }
  EXPECT_GE(count, 3);
}

}  // namespace
}  // namespace cfplan
