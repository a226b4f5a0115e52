#include "cfplan/core/mesh_generators.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "cfplan/core/constants.h"
#include "cfplan/core/error.h"

namespace cfplan {
namespace {

// The icosahedron's 12 vertices and 20 faces (counter-clockwise seen from outside).
void Icosahedron(std::vector<Eigen::Vector3d>* vertices, std::vector<std::array<int, 3>>* faces) {
  const double t = 0.5 * (1.0 + std::sqrt(5.0));
  *vertices = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
               {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  *faces = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
            {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
            {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
}

}  // namespace

TriangleSoup GenerateIcosphere(int frequency, double radius) {
  CFPLAN_THROW_UNLESS(frequency >= 1 && radius > 0.0, "GenerateIcosphere: frequency ", frequency,
                      " must be >= 1 and radius ", radius, " > 0");
  std::vector<Eigen::Vector3d> corners;
  std::vector<std::array<int, 3>> faces;
  Icosahedron(&corners, &faces);
  TriangleSoup soup;
  // Lattice points are shared between faces: keyed by their exact barycentric position on an
  // icosahedron edge or corner (integer weights over the icosahedron's vertex indices).
  std::map<std::vector<std::pair<int, int>>, int> index_of;
  auto point = [&](const std::array<int, 3>& face, int i, int j) {
    const int k = frequency - i - j;
    std::vector<std::pair<int, int>> key;
    for (const auto& [vertex, weight] :
         {std::make_pair(face[0], k), std::make_pair(face[1], i), std::make_pair(face[2], j)}) {
      if (weight > 0) key.emplace_back(vertex, weight);
    }
    std::sort(key.begin(), key.end());
    const auto [it, inserted] = index_of.emplace(key, static_cast<int>(soup.points.size()));
    if (inserted) {
      Eigen::Vector3d p = Eigen::Vector3d::Zero();
      for (const auto& [vertex, weight] : key) p += weight * corners[vertex];
      soup.points.push_back(radius * p.normalized());
    }
    return it->second;
  };
  for (const auto& face : faces) {
    for (int j = 0; j < frequency; ++j) {
      for (int i = 0; i + j < frequency; ++i) {
        soup.triangles.push_back({point(face, i, j), point(face, i + 1, j), point(face, i, j + 1)});
        if (i + j + 1 < frequency) {
          soup.triangles.push_back(
              {point(face, i + 1, j), point(face, i + 1, j + 1), point(face, i, j + 1)});
        }
      }
    }
  }
  return soup;
}

TriangleSoup GenerateTorus(int major, int minor, double major_radius, double minor_radius) {
  CFPLAN_THROW_UNLESS(major >= 3 && minor >= 3 && major_radius > minor_radius && minor_radius > 0.0,
                      "GenerateTorus: needs major, minor >= 3 and major_radius > minor_radius > 0");
  TriangleSoup soup;
  for (int a = 0; a < major; ++a) {
    const double theta = 2.0 * kPi * a / major;
    for (int b = 0; b < minor; ++b) {
      const double phi = 2.0 * kPi * b / minor;
      const double rho = major_radius + minor_radius * std::cos(phi);
      soup.points.emplace_back(rho * std::cos(theta), rho * std::sin(theta),
                               minor_radius * std::sin(phi));
    }
  }
  auto index = [&](int a, int b) { return (a % major) * minor + (b % minor); };
  for (int a = 0; a < major; ++a) {
    for (int b = 0; b < minor; ++b) {
      // (theta, phi) is right-handed about the outward normal: counter-clockwise from outside.
      const int p = index(a, b), q = index(a + 1, b), r = index(a + 1, b + 1), s = index(a, b + 1);
      soup.triangles.push_back({p, q, r});
      soup.triangles.push_back({p, r, s});
    }
  }
  return soup;
}

}  // namespace cfplan
