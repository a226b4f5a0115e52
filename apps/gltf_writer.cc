#include "gltf_writer.h"

#include <cstdint>
#include <cstring>
#include <limits>

#include <nlohmann/json.hpp>

#include "cfplan/core/error.h"

namespace cfplan::app {
namespace {

using nlohmann::json;

constexpr std::uint32_t kGlbMagic = 0x46546C67;     // "glTF"
constexpr std::uint32_t kChunkJson = 0x4E4F534A;    // "JSON"
constexpr std::uint32_t kChunkBinary = 0x004E4942;  // "BIN\0"
constexpr int kComponentFloat = 5126;
constexpr int kTargetArrayBuffer = 34962;

// The binary buffer and the JSON arrays that describe its parts.
class GltfBuffer {
 public:
  // Appends float data as one buffer view and accessor; returns the accessor index.
  int AddFloats(const std::vector<float>& values, int components, const char* type,
                bool vertex_attribute, bool with_bounds) {
    const std::size_t offset = bytes_.size();
    bytes_.resize(offset + values.size() * sizeof(float));
    std::memcpy(bytes_.data() + offset, values.data(), values.size() * sizeof(float));
    json view = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", values.size() * 4}};
    if (vertex_attribute) view["target"] = kTargetArrayBuffer;
    buffer_views_.push_back(view);
    json accessor = {{"bufferView", static_cast<int>(buffer_views_.size()) - 1},
                     {"componentType", kComponentFloat},
                     {"count", values.size() / components},
                     {"type", type}};
    if (with_bounds) {
      std::vector<float> low(components, std::numeric_limits<float>::max());
      std::vector<float> high(components, std::numeric_limits<float>::lowest());
      for (std::size_t i = 0; i < values.size(); ++i) {
        low[i % components] = std::min(low[i % components], values[i]);
        high[i % components] = std::max(high[i % components], values[i]);
      }
      accessor["min"] = low;
      accessor["max"] = high;
    }
    accessors_.push_back(accessor);
    return static_cast<int>(accessors_.size()) - 1;
  }

  const std::string& bytes() const { return bytes_; }
  const json& buffer_views() const { return buffer_views_; }
  const json& accessors() const { return accessors_; }

 private:
  std::string bytes_;
  json buffer_views_ = json::array();
  json accessors_ = json::array();
};

// A flat-shaded triangle mesh of P's faces (each face's exact triangulation, its own normal).
json AddPartMesh(const Polyhedron& P, const char* name, int material, GltfBuffer* buffer) {
  std::vector<float> positions;
  std::vector<float> normals;
  for (const Face& face : P.faces()) {
    for (const auto& triangle : face.triangles) {
      for (const VertexIndex v : triangle) {
        const Eigen::Vector3d& p = P.vertex(v).p_P;
        positions.insert(positions.end(), {float(p.x()), float(p.y()), float(p.z())});
        normals.insert(normals.end(),
                       {float(face.n_P.x()), float(face.n_P.y()), float(face.n_P.z())});
      }
    }
  }
  const int position = buffer->AddFloats(positions, 3, "VEC3", true, true);
  const int normal = buffer->AddFloats(normals, 3, "VEC3", true, false);
  return {
      {"name", name},
      {"primitives",
       {{{"attributes", {{"POSITION", position}, {"NORMAL", normal}}}, {"material", material}}}}};
}

json Material(const char* name, double r, double g, double b) {
  return {
      {"name", name},
      {"pbrMetallicRoughness",
       {{"baseColorFactor", {r, g, b, 1.0}}, {"metallicFactor", 0.0}, {"roughnessFactor", 0.8}}}};
}

double MetresPerUnit(const std::string& units) {
  if (units == "mm") return 0.001;
  if (units == "cm") return 0.01;
  if (units == "in") return 0.0254;
  return 1.0;  // "m" or unknown
}

// The animation of node `node` through the frames.
json AddAnimation(const std::vector<ViewFrame>& frames, int node, double seconds_per_frame,
                  GltfBuffer* buffer) {
  std::vector<float> times, translations, rotations;
  Eigen::Quaterniond previous = Eigen::Quaterniond::Identity();
  json cfs = json::array();
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const Eigen::Isometry3d& X = frames[i].X_BA;
    Eigen::Quaterniond q(X.rotation());
    if (i > 0 && q.dot(previous) < 0.0) q.coeffs() = -q.coeffs();  // no long-way-round slerp
    previous = q;
    times.push_back(static_cast<float>(i * seconds_per_frame));
    const Eigen::Vector3d p = X.translation();
    translations.insert(translations.end(), {float(p.x()), float(p.y()), float(p.z())});
    rotations.insert(rotations.end(), {float(q.x()), float(q.y()), float(q.z()), float(q.w())});
    cfs.push_back(frames[i].cf);
  }
  const int input = buffer->AddFloats(times, 1, "SCALAR", false, true);
  const int translation = buffer->AddFloats(translations, 3, "VEC3", false, false);
  const int rotation = buffer->AddFloats(rotations, 4, "VEC4", false, false);
  return {{"name", "plan"},
          {"samplers",
           {{{"input", input}, {"output", translation}, {"interpolation", "LINEAR"}},
            {{"input", input}, {"output", rotation}, {"interpolation", "LINEAR"}}}},
          {"channels",
           {{{"sampler", 0}, {"target", {{"node", node}, {"path", "translation"}}}},
            {{"sampler", 1}, {"target", {{"node", node}, {"path", "rotation"}}}}}},
          {"extras", {{"cfs", cfs}}}};
}

void AppendUint32(std::string* out, std::uint32_t value) {
  for (int i = 0; i < 4; ++i) out->push_back(static_cast<char>((value >> (8 * i)) & 0xFF));
}

}  // namespace

std::string SceneGlb(const ContactPair& pair, const std::vector<ViewFrame>& frames,
                     const GltfOptions& options) {
  CFPLAN_THROW_UNLESS(!frames.empty(), "glTF export: no configuration of A to draw");
  CFPLAN_THROW_UNLESS(options.seconds_per_frame > 0.0, "glTF export: seconds per frame ",
                      options.seconds_per_frame, " is not positive");
  GltfBuffer buffer;
  const json mesh_b = AddPartMesh(pair.fixed(), "B", 0, &buffer);
  const json mesh_a = AddPartMesh(pair.moving(), "A", 1, &buffer);
  const Eigen::Isometry3d& X0 = frames.front().X_BA;
  const Eigen::Quaterniond q0(X0.rotation());
  const double scale = MetresPerUnit(options.units);
  json document = {
      {"asset", {{"version", "2.0"}, {"generator", "cfplan view"}}},
      {"scene", 0},
      {"scenes", {{{"name", options.name}, {"nodes", {0}}}}},
      {"nodes",
       {{{"name", options.name}, {"children", {1, 2}}, {"scale", {scale, scale, scale}}},
        {{"name", "B"}, {"mesh", 0}},
        {{"name", "A"},
         {"mesh", 1},
         {"translation", {X0.translation().x(), X0.translation().y(), X0.translation().z()}},
         {"rotation", {q0.x(), q0.y(), q0.z(), q0.w()}}}}},
      {"meshes", {mesh_b, mesh_a}},
      {"materials", {Material("B", 0.62, 0.64, 0.68), Material("A", 0.25, 0.52, 0.92)}}};
  if (frames.size() >= 2) {
    // array(): braces around one json value copy it under clang, wrap it under GCC.
    document["animations"] =
        nlohmann::json::array({AddAnimation(frames, 2, options.seconds_per_frame, &buffer)});
  }
  std::string binary = buffer.bytes();
  while (binary.size() % 4 != 0) binary.push_back('\0');
  document["buffers"] = {{{"byteLength", binary.size()}}};
  document["bufferViews"] = buffer.buffer_views();
  document["accessors"] = buffer.accessors();
  std::string text = document.dump();
  while (text.size() % 4 != 0) text.push_back(' ');

  std::string glb;
  AppendUint32(&glb, kGlbMagic);
  AppendUint32(&glb, 2);
  AppendUint32(&glb, static_cast<std::uint32_t>(12 + 8 + text.size() + 8 + binary.size()));
  AppendUint32(&glb, static_cast<std::uint32_t>(text.size()));
  AppendUint32(&glb, kChunkJson);
  glb += text;
  AppendUint32(&glb, static_cast<std::uint32_t>(binary.size()));
  AppendUint32(&glb, kChunkBinary);
  glb += binary;
  return glb;
}

}  // namespace cfplan::app
