// Plain polygon helpers (see polygon.hpp).
#include "geometry/input/polygon.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <tbb/parallel_sort.h>

namespace vaultgraph::geometry {

double signed_area(const std::vector<Point2>& poly) {
  // A = 1/2 sum_i (x_i y_{i+1} - x_{i+1} y_i)
  double a = 0.0;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& p = poly[i];
    const Point2& q = poly[(i + 1) % n];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

bool point_in_polygon(const Point2& q, const std::vector<Point2>& poly) {
  bool inside = false;
  const std::size_t n = poly.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Point2& a = poly[i];
    const Point2& b = poly[j];
    if ((a.y() > q.y()) != (b.y() > q.y())) {
      const double x = a.x() + (q.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (q.x() < x) inside = !inside;
    }
  }
  return inside;
}

static bool on_segment(const Point2& a, const Point2& b, const Point2& q) {
  return std::min(a.x(), b.x()) <= q.x() && q.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= q.y() && q.y() <= std::max(a.y(), b.y());
}

bool segments_intersect(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const double d1 = cross(c, d, a), d2 = cross(c, d, b);
  const double d3 = cross(a, b, c), d4 = cross(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  if (d1 == 0 && on_segment(c, d, a)) return true;
  if (d2 == 0 && on_segment(c, d, b)) return true;
  if (d3 == 0 && on_segment(a, b, c)) return true;
  if (d4 == 0 && on_segment(a, b, d)) return true;
  return false;
}

double distance_to_segment(const Point2& q, const Point2& a, const Point2& b) {
  const Point2 ab = b - a;
  const double l2 = ab.squaredNorm();
  double t = l2 > 0 ? (q - a).dot(ab) / l2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return (q - (a + t * ab)).norm();
}

SortedPoints sort_lexicographically(const std::vector<Point2>& p) {
  // sort (x, y, index) records, not indices through p: no indirection in the comparisons
  struct Key {
    double x, y;
    int i;
  };
  const int n = static_cast<int>(p.size());
  std::vector<Key> keys(n);
  for (int i = 0; i < n; ++i)
    keys[i] = {p[i].x(), p[i].y(), i};
  tbb::parallel_sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) {
    return a.x < b.x || (a.x == b.x && (a.y < b.y || (a.y == b.y && a.i < b.i)));
  });
  SortedPoints s;
  s.points.resize(n);
  s.index.resize(n);
  for (int k = 0; k < n; ++k)
    s.points[k] = {keys[k].x, keys[k].y}, s.index[k] = keys[k].i;
  return s;
}

std::vector<int> convex_hull_loop(const std::vector<Point2>& p) {
  return convex_hull_loop(sort_lexicographically(p));
}

std::vector<int> convex_hull_loop(const SortedPoints& sorted) {
  // Everything below works on positions k in the sorted order (sequential memory access);
  // the loop is mapped back to the caller's indices at the end.
  const std::vector<Point2>& q = sorted.points;
  const int n = static_cast<int>(q.size());
  // Andrew's monotone chain, strict corners only.
  std::vector<int> h(2 * n);
  int k = 0;
  for (int i = 0; i < n; ++i) {
    while (k >= 2 && cross(q[h[k - 2]], q[h[k - 1]], q[i]) <= 0)
      --k;
    h[k++] = i;
  }
  for (int i = n - 2, t = k + 1; i >= 0; --i) {
    while (k >= t && cross(q[h[k - 2]], q[h[k - 1]], q[i]) <= 0)
      --k;
    h[k++] = i;
  }
  h.resize(k - 1);
  // Add the points lying on each hull edge (within eps of it), ordered along the edge. Such a
  // point has 0 < t < 1 along the edge, so its x lies within eps of the edge's x-range: only
  // that window of the sorted order is examined.
  double scale = 0.0;
  for (const auto& r : q)
    scale = std::max({scale, std::abs(r.x()), std::abs(r.y())});
  const double eps = 1e-12 * std::max(scale, 1.0);
  std::vector<char> is_corner(n, 0);
  for (int c : h)
    is_corner[c] = 1;
  const auto by_x = [](const Point2& r, double x) { return r.x() < x; };
  std::vector<int> loop;
  for (std::size_t e = 0; e < h.size(); ++e) {
    const Point2& a = q[h[e]];
    const Point2& b = q[h[(e + 1) % h.size()]];
    const Point2 ab = b - a;
    const double len = ab.norm();
    const int first = static_cast<int>(
        std::lower_bound(q.begin(), q.end(), std::min(a.x(), b.x()) - eps, by_x) - q.begin());
    std::vector<std::pair<double, int>> on;
    for (int i = first; i < n && q[i].x() <= std::max(a.x(), b.x()) + eps; ++i) {
      if (is_corner[i]) continue;
      const double t = (q[i] - a).dot(ab) / (len * len);
      if (t <= 0 || t >= 1) continue;
      if (std::abs(cross(a, b, q[i])) / len <= eps) on.push_back({t, i});
    }
    std::sort(on.begin(), on.end());
    loop.push_back(sorted.index[h[e]]);
    for (auto& [t, i] : on)
      loop.push_back(sorted.index[i]);
  }
  return loop;
}

bool is_convex_polygon(const std::vector<Point2>& poly) {
  const double s = signed_area(poly) >= 0 ? 1.0 : -1.0;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& a = poly[(i + n - 1) % n];
    const Point2& b = poly[i];
    const Point2& c = poly[(i + 1) % n];
    // tolerance: boundary points placed on a straight edge are collinear up to round-off
    if (s * cross(a, b, c) < -1e-12 * (b - a).norm() * (c - b).norm()) return false;
  }
  return true;
}

}  // namespace vaultgraph::geometry
