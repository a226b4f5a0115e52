// CGAL's polygon-soup readers (CGAL 5.5, header-only), kept to this one file. They read text
// numbers with the C++ stream extraction of double (correctly rounded, as printed), unlike
// assimp's float32; binary STL and binary PLY store float32 by format, and come out exact.

#include <sstream>

#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/STL.h>
#include <CGAL/Simple_cartesian.h>

#include "mesh_reader.h"

namespace cfplan {
namespace internal {

bool ReadSoupWithCgal(MeshFormat format, const std::string& bytes, PolygonSoup* soup) {
  using Point = CGAL::Simple_cartesian<double>::Point_3;
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  std::istringstream in(bytes, std::ios::binary);
  bool ok = false;
  try {
    switch (format) {
      case MeshFormat::kObj: ok = CGAL::IO::read_OBJ(in, points, polygons); break;
      case MeshFormat::kOff: ok = CGAL::IO::read_OFF(in, points, polygons); break;
      case MeshFormat::kStl: ok = CGAL::IO::read_STL(in, points, polygons); break;
      case MeshFormat::kPly: ok = CGAL::IO::read_PLY(in, points, polygons); break;
    }
  } catch (const std::exception&) {
    // CGAL reports failed preconditions (and std::bad_alloc) as exceptions: a failed read.
    return false;
  }
  if (!ok) return false;
  soup->points.reserve(points.size());
  for (const Point& p : points) soup->points.emplace_back(p.x(), p.y(), p.z());
  soup->polygons.reserve(polygons.size());
  for (const auto& polygon : polygons) {
    std::vector<int> loop;
    loop.reserve(polygon.size());
    for (std::size_t i : polygon) {
      // Out-of-range indices are reported by the caller (ValidateSoup), never wrapped here.
      loop.push_back(i <= static_cast<std::size_t>(std::numeric_limits<int>::max())
                         ? static_cast<int>(i)
                         : -1);
    }
    soup->polygons.push_back(std::move(loop));
  }
  return true;
}

}  // namespace internal
}  // namespace cfplan
