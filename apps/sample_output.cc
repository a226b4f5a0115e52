#include "sample_output.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iomanip>
#include <limits>
#include <sstream>
#include <utility>

#include "cfplan/core/error.h"
#include "cfplan/core/pose.h"
#include "cli_common.h"

namespace cfplan::app {
namespace {

// The document without its samples: "samples" is an empty array, the text of which marks where
// the samples go in dump(2)'s output.
constexpr const char* kSamplesMarker = "\n  \"samples\": []";

// One sample as an element of the top-level "samples" array in dump(2)'s layout.
std::string SampleText(const Eigen::Isometry3d& X) {
  nlohmann::json pose = PoseJson(X);
  for (auto& v : pose)
    if (v.get<double>() == 0.0) v = 0.0;  // no "-0.0"
  std::string text = "    ";
  for (char c : pose.dump(2)) {
    text += c;
    if (c == '\n') text += "    ";
  }
  return text;
}

}  // namespace

SamplesJsonWriter::SamplesJsonWriter(StagedFile& file, const SampleOptions& request,
                                     std::uint64_t seed, nlohmann::json extra)
    : file_(file), request_(request), seed_(seed), extra_(std::move(extra)) {
  const std::string text = JsonText(Document(SampleStats{}));
  const std::size_t marker = text.find(kSamplesMarker);
  CFPLAN_DEMAND(marker != std::string::npos, "no samples key in the sample document");
  file_.Write(std::string_view(text).substr(0, marker + std::strlen(kSamplesMarker) - 1));
}

void SamplesJsonWriter::Add(const std::vector<Eigen::Isometry3d>& samples) {
  std::string text;
  for (const Eigen::Isometry3d& X : samples) {
    text += written_++ == 0 ? "\n" : ",\n";
    text += SampleText(X);
  }
  file_.Write(text);
}

void SamplesJsonWriter::Finish(const SampleStats& stats) {
  const std::string text = JsonText(Document(stats));
  const std::size_t marker = text.find(kSamplesMarker);
  CFPLAN_DEMAND(marker != std::string::npos, "no samples key in the sample document");
  file_.Write(written_ == 0 ? "]" : "\n  ]");
  file_.Write(std::string_view(text).substr(marker + std::strlen(kSamplesMarker)));
}

nlohmann::json SamplesJsonWriter::Document(const SampleStats& s) const {
  nlohmann::json doc;
  doc["cf"] = request_.cf.ToString();
  doc["seed"] = seed_;
  doc["seed_pose"] = PoseJson(request_.seed_X_BA);
  doc["strategy"] = SampleStrategyName(request_.strategy);
  doc["measure"] = SampleMeasureName(request_.measure);
  doc["chain_length"] = request_.chain_length;
  doc["method"] = request_.method == SampleMethod::kProjection ? "projection" : "auto";
  doc["k"] = request_.k;
  doc["global"] = request_.globally_valid;
  doc["count"] = request_.count;
  doc["status"] = SampleStatusName(SampleStatus::kOk);
  doc["message"] = "";
  doc["samples"] = nlohmann::json::array();
  if (extra_.is_object()) {
    for (const auto& [key, value] : extra_.items()) doc[key] = value;
  }
  doc["stats"] = {{"tries", s.tries},
                  {"rejections", s.rejections},
                  {"convergent_iterations_total", s.convergent_iterations_total},
                  {"convergent_iterations_max", s.convergent_iterations_max},
                  {"resamplings_total", s.resamplings_total},
                  {"resamplings_max", s.resamplings_max},
                  {"paper_samples", s.paper_samples},
                  {"projection_samples", s.projection_samples}};
  return doc;
}

namespace {

// An IndexedFaceSet of P's face triangulations, in P's frame.
std::string FaceSet(const Polyhedron& P, const char* color) {
  std::ostringstream out;
  out << std::setprecision(std::numeric_limits<double>::max_digits10);
  out << "Shape {\n  appearance Appearance { material Material { diffuseColor " << color
      << " } }\n  geometry IndexedFaceSet {\n    solid TRUE\n    coord Coordinate { point [\n";
  for (const Vertex& v : P.vertices())
    out << "      " << v.p_P.x() << " " << v.p_P.y() << " " << v.p_P.z() << ",\n";
  out << "    ] }\n    coordIndex [\n";
  for (const Face& f : P.faces())
    for (const auto& t : f.triangles)
      out << "      " << t[0].value() << ", " << t[1].value() << ", " << t[2].value() << ", -1,\n";
  out << "    ]\n  }\n}\n";
  return out.str();
}

}  // namespace

std::vector<std::size_t> VrmlInstanceIndices(std::size_t count, int max_instances) {
  const std::size_t m = std::min(count, static_cast<std::size_t>(std::max(max_instances, 0)));
  std::vector<std::size_t> indices;
  indices.reserve(m);
  for (std::size_t j = 0; j < m; ++j) {
    indices.push_back(m == 1 ? 0
                             : static_cast<std::size_t>(std::llround(
                                   static_cast<double>(j) * static_cast<double>(count - 1) /
                                   static_cast<double>(m - 1))));
  }
  return indices;
}

std::string SamplesVrml(const ContactPair& pair, const std::vector<Eigen::Isometry3d>& instances,
                        std::size_t total) {
  std::ostringstream out;
  out << std::setprecision(std::numeric_limits<double>::max_digits10);
  out << "#VRML V2.0 utf8\n# cfplan sample: part B once, part A at " << instances.size() << " of "
      << total << " samples\n";
  out << "DEF PartB Transform { children [\n" << FaceSet(pair.fixed(), "0.6 0.6 0.6") << "] }\n";
  for (std::size_t j = 0; j < instances.size(); ++j) {
    const Eigen::Isometry3d& X = instances[j];
    const Eigen::AngleAxisd aa(X.linear());
    const Eigen::Vector3d t = X.translation();
    out << "Transform { translation " << t.x() << " " << t.y() << " " << t.z() << " rotation "
        << aa.axis().x() << " " << aa.axis().y() << " " << aa.axis().z() << " " << aa.angle()
        << "\n  children [\n";
    if (j == 0) {
      out << "DEF PartA " << FaceSet(pair.moving(), "0.8 0.3 0.2");
    } else {
      out << "USE PartA\n";
    }
    out << "] }\n";
  }
  return out.str();
}

}  // namespace cfplan::app
