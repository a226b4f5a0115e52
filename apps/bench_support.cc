#include "bench_support.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <optional>

#include "cfplan/core/identification.h"
#include "cfplan/core/mesh_import.h"
#include "cfplan/core/primitives.h"

namespace cfplan::app {
namespace {

namespace fs = std::filesystem;

// Tilt angles [rad] tried, largest first, for the derived contact poses: the first at which
// identification finds exactly the intended single PC is kept (tight fits need small angles).
constexpr double kTiltAngles[] = {0.2, 0.02, 2e-3, 2e-4};
// The vertex tilt is this fraction of the edge tilt, so the edge's own face stays clear.
constexpr double kVertexTiltFraction = 0.5;
// Lift of the free pose, as a fraction of the larger bounding-box diagonal.
constexpr double kFreeLiftFraction = 0.5;

// Rotation by `angle` about the line through p_B with unit direction u_B, applied after X_BA.
Eigen::Isometry3d RotatedAbout(const Eigen::Isometry3d& X_BA, const Eigen::Vector3d& p_B,
                               const Eigen::Vector3d& u_B, double angle) {
  Eigen::Isometry3d R = Eigen::Isometry3d::Identity();
  R.linear() = Eigen::AngleAxisd(angle, u_B).toRotationMatrix();
  R.translation() = p_B - R.linear() * p_B;
  return R * X_BA;
}

// True when `cf` is exactly one PC, of type `type`.
bool IsSingle(const ContactFormation& cf, ContactType type) {
  return cf.size() == 1 && cf[0].type() == type;
}

}  // namespace

std::vector<std::string> ModelFiles(const std::string& data_dir) {
  std::vector<std::string> files;
  const fs::path root = fs::path(data_dir) / "models";
  std::error_code error;
  if (!fs::is_directory(root, error)) return files;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (!entry.is_regular_file()) continue;
    std::string extension = entry.path().extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (extension == ".obj" || extension == ".stl" || extension == ".off" || extension == ".ply") {
      files.push_back(entry.path().string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<LabelledPose> IdentifyPoseSet(const ContactPair& pair, const Scenario& scenario) {
  std::vector<LabelledPose> poses;
  if (scenario.goal.X_BA) poses.push_back({"goal", *scenario.goal.X_BA});
  if (!scenario.start.X_BA) return poses;
  const Eigen::Isometry3d X0 = *scenario.start.X_BA;
  poses.push_back({"start", X0});

  // Free: the start pose lifted along the normal of B's contact face (or +z).
  const Identification start = Identify(pair, X0);
  std::optional<PrincipalContact> face_face;
  for (const PrincipalContact& pc : start.cf.pcs()) {
    if (pc.type() == ContactType::kFaceFace) {
      face_face = pc;
      break;
    }
  }
  const Polyhedron& A = pair.moving();
  const Polyhedron& B = pair.fixed();
  const Eigen::Vector3d n_B =
      face_face ? B.face(face_face->b.face()).n_P : Eigen::Vector3d::UnitZ();
  const double scale = std::max(A.diagonal(), B.diagonal());
  Eigen::Isometry3d X_free = X0;
  X_free.translation() += kFreeLiftFraction * scale * n_B;
  poses.push_back({"free", X_free});
  if (!face_face) return poses;

  // Tilt about an edge of A's contact face that lies on B: e-f.
  const Face& face_A = A.face(face_face->a.face());
  Eigen::Vector3d centroid_B = Eigen::Vector3d::Zero();
  for (VertexIndex v : face_A.loops[0]) centroid_B += X0 * A.vertex(v).p_P;
  centroid_B /= static_cast<double>(face_A.loops[0].size());
  for (EdgeIndex e : face_A.edges) {
    const Edge& edge = A.edge(e);
    const Eigen::Vector3d p0_B = X0 * A.vertex(edge.v0).p_P;
    const Eigen::Vector3d p1_B = X0 * A.vertex(edge.v1).p_P;
    const Eigen::Vector3d u_B = (p1_B - p0_B).normalized();
    // Choose the sense that lifts the face's centroid off B.
    const double sense = n_B.dot(u_B.cross(centroid_B - p0_B)) > 0.0 ? 1.0 : -1.0;
    for (double angle : kTiltAngles) {
      const Eigen::Isometry3d X_edge = RotatedAbout(X0, p0_B, u_B, sense * angle);
      if (!IsSingle(Identify(pair, X_edge).cf, ContactType::kEdgeFace)) continue;
      poses.push_back({"tilted on an edge", X_edge});
      // Tilt about the axis through one end of that edge, normal to the edge and to B's face,
      // lifting the other end: v-f.
      const Eigen::Vector3d w_B = n_B.cross(u_B).normalized();
      for (const auto& [pivot_B, other_B] : {std::pair(p0_B, p1_B), std::pair(p1_B, p0_B)}) {
        const double lift = n_B.dot(w_B.cross(other_B - pivot_B)) > 0.0 ? 1.0 : -1.0;
        const Eigen::Isometry3d X_vertex =
            RotatedAbout(X_edge, pivot_B, w_B, lift * kVertexTiltFraction * angle);
        if (IsSingle(Identify(pair, X_vertex).cf, ContactType::kVertexFace)) {
          poses.push_back({"tilted on a vertex", X_vertex});
          break;
        }
      }
      return poses;
    }
  }
  return poses;
}

double TransformVerticesBaseline(const Polyhedron& A, const Eigen::Isometry3d& X_BA) {
  double checksum = 0.0;
  for (const Vertex& v : A.vertices()) checksum += (X_BA * v.p_P).sum();
  return checksum;
}

std::vector<GeneratedMesh> ScaleMeshes() {
  std::vector<GeneratedMesh> meshes;
  for (int frequency : {2, 7, 22}) {
    meshes.push_back({"icosphere f=" + std::to_string(frequency),
                      [frequency] { return GenerateIcosphere(frequency, 10.0); }});
  }
  for (int segments : {10, 32, 100}) {
    meshes.push_back({"torus " + std::to_string(segments) + "x" + std::to_string(segments),
                      [segments] { return GenerateTorus(segments, segments, 30.0, 10.0); }});
  }
  return meshes;
}

PartOnSlab MakePartOnSlab(const GeneratedMesh& mesh) {
  const TriangleSoup soup = mesh.generate();
  Polyhedron A = PolyhedronFromTriangles(soup.points, soup.triangles, mesh.name);
  const double size = A.diagonal();
  Polyhedron B = MakeBox(Eigen::Vector3d(4 * size, 4 * size, 0.1 * size),
                         Eigen::Vector3d(0.0, 0.0, -0.05 * size), "slab");
  // Turns `down` (in A) to -z and puts the point p of A at the origin.
  auto resting = [](const Eigen::Vector3d& down, const Eigen::Vector3d& p) {
    Eigen::Isometry3d X_BA = Eigen::Isometry3d::Identity();
    X_BA.linear() = Eigen::Quaterniond::FromTwoVectors(down, -Eigen::Vector3d::UnitZ()).matrix();
    X_BA.translation() = -(X_BA.linear() * p);
    return X_BA;
  };
  // The imported vertex at the soup's first point.
  VertexIndex first(0);
  for (VertexIndex i(0); i < A.num_vertices(); ++i) {
    if ((A.vertex(i).p_P - soup.points[0]).norm() < (A.vertex(first).p_P - soup.points[0]).norm()) {
      first = i;
    }
  }
  const Eigen::Vector3d& p0 = A.vertex(first).p_P;
  const Face& face = A.face(FaceIndex(0));
  PartOnSlab part{
      ContactPair(std::move(A), std::move(B)),
      resting(p0, p0),
      Eigen::Isometry3d::Identity(),
      Eigen::Isometry3d::Identity(),
      ContactFormation({{ElementRef::Vertex(first), ElementRef::Face(FaceIndex(5))}}),
      ContactFormation({{ElementRef::Face(FaceIndex(0)), ElementRef::Face(FaceIndex(5))}})};
  part.on_face_X_BA = resting(face.n_P, part.pair.moving().vertex(face.loops[0][0]).p_P);
  part.free_X_BA = part.on_vertex_X_BA;
  part.free_X_BA.translation().z() += 3.0 * size;
  return part;
}

}  // namespace cfplan::app
