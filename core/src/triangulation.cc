#include "cfplan/core/triangulation.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cfplan/core/error.h"
#include "cfplan/core/predicates.h"

namespace cfplan {
namespace {

using Point2 = Eigen::Vector2d;

// Orientation and area predicates come from predicates.h (one implementation of each).
double Orient(const Point2& a, const Point2& b, const Point2& c) { return Orient2d(a, b, c); }

// True when point p lies on the closed segment [a, b] (exact predicates on doubles).
bool OnSegment(const Point2& a, const Point2& b, const Point2& p) {
  if (Orient(a, b, p) != 0.0) return false;
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}

// True when the closed segments [a, b] and [c, d] share at least one point.
bool SegmentsTouch(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const double d1 = Orient(c, d, a);
  const double d2 = Orient(c, d, b);
  const double d3 = Orient(a, b, c);
  const double d4 = Orient(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
    return true;
  }
  return OnSegment(c, d, a) || OnSegment(c, d, b) || OnSegment(a, b, c) || OnSegment(a, b, d);
}

// True when the direction from `apex` toward `target` lies strictly inside the interior wedge at
// `apex`, whose boundary neighbours are `prev` and `next` (interior to the left of
// prev->apex->next).
bool InCone(const Point2& prev, const Point2& apex, const Point2& next, const Point2& target) {
  if (Orient(prev, apex, next) >= 0.0) {  // Convex (or straight) corner.
    return Orient(apex, next, target) > 0.0 && Orient(prev, apex, target) > 0.0;
  }
  // Reflex corner: inside unless within the (closed) exterior wedge.
  return !(Orient(apex, next, target) <= 0.0 && Orient(prev, apex, target) <= 0.0);
}

class EarClipper {
 public:
  explicit EarClipper(const std::vector<Point2>& points) : points_(points) {}

  // Splices every hole into `polygon` (indices into points_) through a bridge edge.
  void BridgeHoles(std::vector<int>* polygon, std::vector<std::vector<int>> holes) {
    // Rightmost holes first (classic order); ties by first index for determinism.
    auto max_x = [&](const std::vector<int>& hole) {
      double best = -std::numeric_limits<double>::infinity();
      for (int i : hole) best = std::max(best, points_[i].x());
      return best;
    };
    std::stable_sort(holes.begin(), holes.end(),
                     [&](const auto& a, const auto& b) { return max_x(a) > max_x(b); });
    for (std::size_t h = 0; h < holes.size(); ++h) {
      const std::vector<int>& hole = holes[h];
      const int n_hole = static_cast<int>(hole.size());
      const int n_poly = static_cast<int>(polygon->size());
      double best_distance = std::numeric_limits<double>::infinity();
      int best_hole_pos = -1;
      int best_poly_pos = -1;
      for (int hp = 0; hp < n_hole; ++hp) {
        const Point2& ph = points_[hole[hp]];
        const Point2& h_prev = points_[hole[(hp + n_hole - 1) % n_hole]];
        const Point2& h_next = points_[hole[(hp + 1) % n_hole]];
        for (int pp = 0; pp < n_poly; ++pp) {
          const Point2& q = points_[(*polygon)[pp]];
          const double distance = (q - ph).squaredNorm();
          if (distance >= best_distance || distance == 0.0) continue;
          const Point2& q_prev = points_[(*polygon)[(pp + n_poly - 1) % n_poly]];
          const Point2& q_next = points_[(*polygon)[(pp + 1) % n_poly]];
          if (!InCone(q_prev, q, q_next, ph) || !InCone(h_prev, ph, h_next, q)) continue;
          if (!BridgeIsClear(*polygon, holes, h, (*polygon)[pp], hole[hp])) continue;
          best_distance = distance;
          best_hole_pos = hp;
          best_poly_pos = pp;
        }
      }
      CFPLAN_THROW_UNLESS(best_hole_pos >= 0, "TriangulatePolygon: hole ", h,
                          " cannot be connected to the outer boundary (holes overlap or lie "
                          "outside the outer loop)");
      std::vector<int> spliced;
      spliced.reserve(polygon->size() + hole.size() + 2);
      spliced.insert(spliced.end(), polygon->begin(), polygon->begin() + best_poly_pos + 1);
      for (int k = 0; k <= n_hole; ++k) spliced.push_back(hole[(best_hole_pos + k) % n_hole]);
      spliced.insert(spliced.end(), polygon->begin() + best_poly_pos, polygon->end());
      *polygon = std::move(spliced);
    }
  }

  // Ear clipping of a weakly simple polygon (possibly with bridge edges); best-shaped ear first.
  std::vector<std::array<int, 3>> Clip(const std::vector<int>& polygon) {
    std::vector<std::array<int, 3>> triangles;
    const int n = static_cast<int>(polygon.size());
    ring_ = polygon;
    prev_.resize(n);
    next_.resize(n);
    for (int i = 0; i < n; ++i) {
      prev_[i] = (i + n - 1) % n;
      next_[i] = (i + 1) % n;
    }
    alive_.assign(n, true);
    quality_.assign(n, -1.0);
    for (int i = 0; i < n; ++i) quality_[i] = EarQuality(i);
    int remaining = n;
    while (remaining > 3) {
      int best = -1;
      for (int i = 0; i < n; ++i) {
        if (alive_[i] && quality_[i] >= 0.0 && (best < 0 || quality_[i] > quality_[best])) best = i;
      }
      if (best < 0) {
        // No ear: drop a degenerate (collinear or spike) corner, which adds no area.
        for (int i = 0; i < n; ++i) {
          if (alive_[i] && Orient(P(prev_[i]), P(i), P(next_[i])) == 0.0) {
            best = i;
            break;
          }
        }
        CFPLAN_THROW_UNLESS(best >= 0, "TriangulatePolygon: no ear found with ", remaining,
                            " corners left; the polygon is self-intersecting");
      } else {
        triangles.push_back({ring_[prev_[best]], ring_[best], ring_[next_[best]]});
      }
      const int a = prev_[best];
      const int c = next_[best];
      next_[a] = c;
      prev_[c] = a;
      alive_[best] = false;
      --remaining;
      quality_[a] = EarQuality(a);
      quality_[c] = EarQuality(c);
    }
    for (int i = 0; i < n; ++i) {
      if (!alive_[i]) continue;
      if (Orient(P(prev_[i]), P(i), P(next_[i])) > 0.0) {
        triangles.push_back({ring_[prev_[i]], ring_[i], ring_[next_[i]]});
      }
      break;
    }
    return triangles;
  }

 private:
  const Point2& P(int ring_position) const { return points_[ring_[ring_position]]; }

  // The segment from polygon point `from` to hole point `to` touches no boundary edge except at
  // its own endpoints.
  bool BridgeIsClear(const std::vector<int>& polygon, const std::vector<std::vector<int>>& holes,
                     std::size_t first_hole, int from, int to) const {
    const Point2& a = points_[from];
    const Point2& b = points_[to];
    auto clear_of_loop = [&](const std::vector<int>& loop) {
      const std::size_t m = loop.size();
      for (std::size_t i = 0; i < m; ++i) {
        const int u = loop[i];
        const int v = loop[(i + 1) % m];
        const bool shares_from = (u == from || v == from);
        const bool shares_to = (u == to || v == to);
        if (shares_from && shares_to) return false;  // The bridge would run along an edge.
        if (shares_from || shares_to) {
          // Touching at the shared endpoint is fine; the far end must not lie on the bridge.
          const int far = (u == from || u == to) ? v : u;
          if (far != from && far != to && OnSegment(a, b, points_[far])) return false;
          continue;
        }
        if (SegmentsTouch(a, b, points_[u], points_[v])) return false;
      }
      return true;
    };
    if (!clear_of_loop(polygon)) return false;
    for (std::size_t h = first_hole; h < holes.size(); ++h) {
      if (!clear_of_loop(holes[h])) return false;
    }
    return true;
  }

  // Minimum angle proxy of the ear at ring position i, or -1 when it is not an ear.
  double EarQuality(int i) const {
    const int ia = prev_[i];
    const int ic = next_[i];
    const Point2& a = P(ia);
    const Point2& b = P(i);
    const Point2& c = P(ic);
    const double area2 = Orient(a, b, c);
    if (area2 <= 0.0) return -1.0;
    const int va = ring_[ia], vb = ring_[i], vc = ring_[ic];
    // No other corner inside or on the triangle.
    for (int j = next_[ic]; j != ia; j = next_[j]) {
      const int vj = ring_[j];
      if (vj == va || vj == vb || vj == vc) continue;
      const Point2& p = P(j);
      if (Orient(a, b, p) >= 0.0 && Orient(b, c, p) >= 0.0 && Orient(c, a, p) >= 0.0) return -1.0;
    }
    // The new diagonal a-c must not cross any boundary edge (bridges make the polygon weakly
    // simple).
    for (int j = ic; next_[j] != ia; j = next_[j]) {
      const int k = next_[j];
      const int vj = ring_[j], vk = ring_[k];
      if (vj == va || vj == vc || vk == va || vk == vc) continue;
      if (SegmentsTouch(a, c, P(j), P(k))) return -1.0;
    }
    // The diagonal must leave a and c into the polygon interior.
    if (!InCone(P(prev_[ia]), a, b, c) || !InCone(b, c, P(next_[ic]), a)) {
      // With only the triangle itself left, the cones are degenerate: accept.
      if (next_[ic] != ia) return -1.0;
    }
    const double la = (b - c).squaredNorm();
    const double lb = (c - a).squaredNorm();
    const double lc = (a - b).squaredNorm();
    const double longest = std::max({la, lb, lc});
    return area2 / longest;  // Proportional to the smallest altitude over the longest edge.
  }

  const std::vector<Point2>& points_;
  std::vector<int> ring_;
  std::vector<int> prev_;
  std::vector<int> next_;
  std::vector<bool> alive_;
  std::vector<double> quality_;
};

}  // namespace

std::vector<std::array<int, 3>> TriangulatePolygon(
    const std::vector<std::vector<Eigen::Vector2d>>& loops) {
  CFPLAN_THROW_UNLESS(!loops.empty(), "TriangulatePolygon: no loops given");
  std::vector<Point2> points;
  std::vector<int> outer;
  std::vector<std::vector<int>> holes;
  for (std::size_t l = 0; l < loops.size(); ++l) {
    const std::vector<Point2>& loop = loops[l];
    CFPLAN_THROW_UNLESS(loop.size() >= 3, "TriangulatePolygon: loop ", l, " has ", loop.size(),
                        " points, fewer than 3");
    for (const Point2& p : loop) {
      CFPLAN_THROW_UNLESS(p.allFinite(), "TriangulatePolygon: loop ", l,
                          " has a non-finite point (", p.x(), ", ", p.y(), ")");
    }
    const double area = SignedArea(loop);
    if (l == 0) {
      CFPLAN_THROW_UNLESS(area > 0.0,
                          "TriangulatePolygon: outer loop is not counter-clockwise "
                          "(signed area ",
                          area, ")");
    } else {
      CFPLAN_THROW_UNLESS(area < 0.0, "TriangulatePolygon: hole loop ", l,
                          " is not clockwise (signed area ", area, ")");
    }
    std::vector<int> indices;
    for (const Point2& p : loop) {
      indices.push_back(static_cast<int>(points.size()));
      points.push_back(p);
    }
    if (l == 0) {
      outer = std::move(indices);
    } else {
      holes.push_back(std::move(indices));
    }
  }
  EarClipper clipper(points);
  if (!holes.empty()) clipper.BridgeHoles(&outer, std::move(holes));
  return clipper.Clip(outer);
}

}  // namespace cfplan
