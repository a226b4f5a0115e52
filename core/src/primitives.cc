#include "cfplan/core/primitives.h"

namespace cfplan {

Polyhedron MakeBox(const Eigen::Vector3d& size, const Eigen::Vector3d& center,
                   const std::string& name) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d sign((i & 1) ? 1.0 : -1.0, (i & 2) ? 1.0 : -1.0, (i & 4) ? 1.0 : -1.0);
    points.push_back(center + 0.5 * sign.cwiseProduct(size));
  }
  const std::vector<std::vector<std::vector<int>>> faces = {
      {{0, 4, 6, 2}},  // -x
      {{1, 3, 7, 5}},  // +x
      {{0, 1, 5, 4}},  // -y
      {{2, 6, 7, 3}},  // +y
      {{0, 2, 3, 1}},  // -z
      {{4, 5, 7, 6}},  // +z
  };
  return Polyhedron::FromPolygons(points, faces, name);
}

Polyhedron MakePrism(const std::vector<Eigen::Vector2d>& profile_xz, double depth,
                     const std::string& name) {
  const int n = static_cast<int>(profile_xz.size());
  std::vector<Eigen::Vector3d> points;
  for (const Eigen::Vector2d& p : profile_xz) points.emplace_back(p.x(), 0.0, p.y());
  for (const Eigen::Vector2d& p : profile_xz) points.emplace_back(p.x(), depth, p.y());
  std::vector<std::vector<std::vector<int>>> faces;
  std::vector<int> front, back;
  for (int i = 0; i < n; ++i) front.push_back(i);
  for (int i = 2 * n - 1; i >= n; --i) back.push_back(i);
  faces.push_back({front});
  faces.push_back({back});
  for (int i = 0; i < n; ++i) {
    const int a = i;
    const int b = (i + 1) % n;
    faces.push_back({{b, a, a + n, b + n}});
  }
  return Polyhedron::FromPolygons(points, faces, name);
}

}  // namespace cfplan
