#include "test_utilities/convex_shape.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include <Eigen/Geometry>

namespace cfplan::testing {

ConvexShape ConvexShape::FromPoints(std::string name, std::vector<Eigen::Vector3d> points) {
  ConvexShape shape;
  shape.name = std::move(name);
  shape.points = std::move(points);
  const int n = static_cast<int>(shape.points.size());
  double size = 0.0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) size = std::max(size, (shape.points[i] - shape.points[j]).norm());
  }
  const double eps = 1e-12 * size;
  std::map<std::vector<int>, Facet> found;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      for (int k = j + 1; k < n; ++k) {
        const Eigen::Vector3d& p = shape.points[i];
        Eigen::Vector3d normal = (shape.points[j] - p).cross(shape.points[k] - p);
        if (normal.norm() <= eps * size) continue;
        normal.normalize();
        int above = 0, below = 0;
        std::vector<int> on;
        for (int q = 0; q < n; ++q) {
          const double d = normal.dot(shape.points[q] - p);
          if (d > eps)
            ++above;
          else if (d < -eps)
            ++below;
          else
            on.push_back(q);
        }
        if (above > 0 && below > 0) continue;
        if (above > 0) normal = -normal;
        if (found.count(on)) continue;
        Facet facet{normal, normal.dot(p), {}};
        // Order the face's vertices counter-clockwise about the normal.
        Eigen::Vector3d centre = Eigen::Vector3d::Zero();
        for (int q : on) centre += shape.points[q];
        centre /= static_cast<double>(on.size());
        const Eigen::Vector3d u = (shape.points[on[0]] - centre).normalized();
        const Eigen::Vector3d v = normal.cross(u);
        std::vector<std::pair<double, int>> by_angle;
        for (int q : on) {
          const Eigen::Vector3d r = shape.points[q] - centre;
          by_angle.emplace_back(std::atan2(v.dot(r), u.dot(r)), q);
        }
        std::sort(by_angle.begin(), by_angle.end());
        for (const auto& [angle, q] : by_angle) facet.loop.push_back(q);
        found.emplace(on, facet);
      }
    }
  }
  for (auto& [key, facet] : found) shape.faces.push_back(facet);
  std::map<std::array<int, 2>, std::vector<int>> edge_to_faces;
  for (int f = 0; f < static_cast<int>(shape.faces.size()); ++f) {
    const std::vector<int>& loop = shape.faces[f].loop;
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const int a = loop[i], b = loop[(i + 1) % loop.size()];
      edge_to_faces[{std::min(a, b), std::max(a, b)}].push_back(f);
    }
  }
  for (const auto& [edge, faces] : edge_to_faces) {
    if (faces.size() != 2) throw std::logic_error("ConvexShape: edge not shared by two faces");
    shape.edges.push_back(edge);
    shape.edge_faces.push_back({faces[0], faces[1]});
  }
  for (int q = 0; q < n; ++q) {
    if (shape.FacesOfVertex(q).size() < 3) {
      throw std::logic_error("ConvexShape: a point is not a corner of the hull");
    }
  }
  return shape;
}

std::vector<int> ConvexShape::FacesOfVertex(int v) const {
  std::vector<int> out;
  for (int f = 0; f < static_cast<int>(faces.size()); ++f) {
    const std::vector<int>& loop = faces[f].loop;
    if (std::find(loop.begin(), loop.end(), v) != loop.end()) out.push_back(f);
  }
  return out;
}

int ConvexShape::EdgeBetween(int a, int b) const {
  for (int e = 0; e < static_cast<int>(edges.size()); ++e) {
    if (edges[e] == std::array<int, 2>{std::min(a, b), std::max(a, b)}) return e;
  }
  return -1;
}

int ConvexShape::FaceWith(std::vector<int> vertices) const {
  std::sort(vertices.begin(), vertices.end());
  for (int f = 0; f < static_cast<int>(faces.size()); ++f) {
    std::vector<int> loop = faces[f].loop;
    std::sort(loop.begin(), loop.end());
    if (loop == vertices) return f;
  }
  return -1;
}

double ConvexShape::Size() const {
  double size = 0.0;
  for (const Eigen::Vector3d& p : points) {
    for (const Eigen::Vector3d& q : points) size = std::max(size, (p - q).norm());
  }
  return size;
}

Polyhedron ConvexShape::ToPolyhedron() const {
  std::vector<std::vector<std::vector<int>>> polygons;
  for (const Facet& f : faces) polygons.push_back({f.loop});
  return Polyhedron::FromPolygons(points, polygons, name);
}

}  // namespace cfplan::testing
