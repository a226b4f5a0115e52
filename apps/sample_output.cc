#include "sample_output.h"

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "cfplan/core/pose.h"
#include "cli_common.h"

namespace cfplan::app {

nlohmann::json SamplesJson(const SampleRequest& request, std::uint64_t seed,
                           const SampleResult& result) {
  nlohmann::json doc;
  doc["cf"] = request.cf.ToString();
  doc["seed"] = seed;
  doc["seed_pose"] = PoseJson(request.seed_X_BA);
  doc["strategy"] = SampleStrategyName(request.strategy);
  doc["method"] = request.method == SampleMethod::kProjection ? "projection" : "auto";
  doc["k"] = request.k;
  doc["global"] = request.globally_valid;
  doc["count"] = request.count;
  doc["status"] = SampleStatusName(result.status);
  doc["message"] = result.message;
  nlohmann::json samples = nlohmann::json::array();
  for (const Eigen::Isometry3d& X : result.samples) {
    nlohmann::json pose = PoseJson(X);
    for (auto& v : pose)
      if (v.get<double>() == 0.0) v = 0.0;  // no "-0.0"
    samples.push_back(pose);
  }
  doc["samples"] = samples;
  const SampleStats& s = result.stats;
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

std::string SamplesVrml(const ContactPair& pair, const std::vector<Eigen::Isometry3d>& samples,
                        int max_instances) {
  std::ostringstream out;
  out << std::setprecision(std::numeric_limits<double>::max_digits10);
  out << "#VRML V2.0 utf8\n# cfplan sample: part B once, part A at " 
      << std::min<std::size_t>(samples.size(), static_cast<std::size_t>(max_instances))
      << " of " << samples.size() << " samples\n";
  out << "DEF PartB Transform { children [\n" << FaceSet(pair.fixed(), "0.6 0.6 0.6") << "] }\n";
  const int n = static_cast<int>(samples.size());
  const int m = std::min(n, max_instances);
  for (int j = 0; j < m; ++j) {
    const int i = m == 1 ? 0 : static_cast<int>(std::llround(static_cast<double>(j) * (n - 1) / (m - 1)));
    const Eigen::Isometry3d& X = samples[i];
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
