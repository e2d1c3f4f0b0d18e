// Point-set generation and validation (see point_set.hpp).
#include "geometry/input/point_set.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "geometry/core/number_text.hpp"
#include "geometry/input/plan.hpp"
#include "geometry/input/polygon.hpp"

namespace vaultgraph::geometry {

Domain Domain::rectangle(double xmin, double ymin, double xmax, double ymax) {
  Domain d;
  d.outer = {{xmin, ymin}, {xmax, ymin}, {xmax, ymax}, {xmin, ymax}};
  return d;
}

VertexData<bool> PointSet::boundary_flags() const {
  VertexData<bool> b(points.size(), false);
  for (const auto& loop : loops)
    for (int v : loop)
      b[v] = true;
  return b;
}

// Duplicates are neighbours in lexicographic order; ties in order are broken by index, so the
// first equal pair is the smallest duplicated position with its two smallest indices.
static void check_no_duplicates(const SortedPoints& sorted) {
  for (std::size_t k = 1; k < sorted.points.size(); ++k)
    if (sorted.points[k] == sorted.points[k - 1]) {
      const int a = sorted.index[k - 1], b = sorted.index[k];  // a < b: ties sorted by index
      throw GeometryError("points " + std::to_string(a) + " and " + std::to_string(b) +
                          " are duplicates at " + format_point(sorted.points[k]));
    }
}

void validate_points(const std::vector<Point2>& p, bool check_duplicates) {
  const int n = static_cast<int>(p.size());
  if (n < 3)
    throw GeometryError("point set has " + std::to_string(n) +
                        " point(s); at least 3 are needed for a triangulation");
  double scale = 0.0;
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(p[i].x()) || !std::isfinite(p[i].y()))
      throw GeometryError("point " + std::to_string(i) + " has a non-finite coordinate " +
                          format_point(p[i]));
    scale = std::max({scale, std::abs(p[i].x()), std::abs(p[i].y())});
  }
  if (check_duplicates) check_no_duplicates(sort_lexicographically(p));

  // all collinear? line through p0 and the point farthest from it
  int far = 0;
  for (int i = 1; i < n; ++i)
    if ((p[i] - p[0]).squaredNorm() > (p[far] - p[0]).squaredNorm()) far = i;
  const double len = (p[far] - p[0]).norm();
  const double eps = 1e-12 * std::max(scale, 1.0);
  bool all = true;
  for (int i = 0; i < n && all; ++i)
    if (std::abs(cross(p[0], p[far], p[i])) / len > eps) all = false;
  if (all)
    throw GeometryError("all " + std::to_string(n) +
                        " points are collinear (on the line through point 0 and point " +
                        std::to_string(far) + "); no triangle can be formed");
}

static std::vector<Point2> loop_points(const PointSet& ps, const std::vector<int>& loop) {
  std::vector<Point2> q;
  q.reserve(loop.size());
  for (int v : loop)
    q.push_back(ps.points[v]);
  return q;
}

void check_duplicates_among(const std::vector<Point2>& p, const std::vector<int>& candidates) {
  if (candidates.empty()) return;
  std::vector<std::pair<std::pair<double, double>, int>> c;
  for (int v : candidates)
    c.push_back({{p[v].x(), p[v].y()}, v});
  std::sort(c.begin(), c.end());
  // the group validate_points would report: smallest (x, y), its two smallest indices
  bool found = false;
  std::pair<double, double> key;
  int a = -1, b = -1;
  for (int i = 0; i < static_cast<int>(p.size()); ++i) {
    const std::pair<double, double> k{p[i].x(), p[i].y()};
    auto it = std::lower_bound(c.begin(), c.end(), std::make_pair(k, -1));
    bool dup = false;
    for (; it != c.end() && it->first == k; ++it)
      dup = dup || it->second != i;
    if (!dup) continue;
    if (!found || k < key) {
      found = true, key = k, a = i, b = -1;
    } else if (k == key) {
      if (i < a)
        b = a, a = i;
      else if (b < 0 || i < b)
        b = i;
    }
  }
  if (found && b < 0) {  // a's partner: the other index at the same position
    for (int i = 0; i < static_cast<int>(p.size()); ++i)
      if (i != a && p[i] == p[a]) {
        b = i;
        break;
      }
    if (b < a) std::swap(a, b);
  }
  if (found)
    throw GeometryError("points " + std::to_string(a) + " and " + std::to_string(b) +
                        " are duplicates at " + format_point(p[a]));
}

void validate_point_set(const PointSet& ps, bool check_duplicates) {
  validate_points(ps.points, check_duplicates);
  const int n = ps.size();
  if (ps.supported.size() != ps.points.size())
    throw GeometryError("supported flags: " + std::to_string(ps.supported.size()) + " given for " +
                        std::to_string(n) + " points");
  if (ps.support_z.size() != ps.points.size())
    throw GeometryError("support_z: " + std::to_string(ps.support_z.size()) + " given for " +
                        std::to_string(n) + " points");
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(ps.support_z[i]))
      throw GeometryError("support_z of point " + std::to_string(i) + " is not finite");
  if (ps.loops.empty()) throw GeometryError("point set has no outer boundary loop");
  std::vector<int> seen(n, -1);
  for (std::size_t l = 0; l < ps.loops.size(); ++l) {
    if (ps.loops[l].size() < 3)
      throw GeometryError("boundary loop " + std::to_string(l) + " has fewer than 3 vertices");
    for (int v : ps.loops[l]) {
      if (v < 0 || v >= n)
        throw GeometryError("boundary loop " + std::to_string(l) + " names vertex " +
                            std::to_string(v) + ", out of range [0, " + std::to_string(n) + ")");
      if (seen[v] >= 0)
        throw GeometryError("vertex " + std::to_string(v) + " appears twice on boundary loops (" +
                            std::to_string(seen[v]) + " and " + std::to_string(l) + ")");
      seen[v] = static_cast<int>(l);
    }
  }
}

// Normalise orientation: outer CCW, holes CW.
static void orient_loops(const std::vector<Point2>& p, std::vector<std::vector<int>>& loops) {
  for (std::size_t l = 0; l < loops.size(); ++l) {
    std::vector<Point2> q;
    for (int v : loops[l])
      q.push_back(p[v]);
    const double a = signed_area(q);
    if ((l == 0 && a < 0) || (l > 0 && a > 0)) std::reverse(loops[l].begin(), loops[l].end());
  }
}

// The common end of every make_point_set: supports, the convex flag, validation.
// `hull_loop`: loops[0] is convex_hull_loop of all points (no need to compute it again);
// `points_checked`: the points passed validate_points with duplicates already.
static PointSet finish(PointSet ps, bool hull_loop = false, bool points_checked = false) {
  ps.supported = ps.boundary_flags();
  ps.support_z.assign(ps.points.size(), 0.0);
  // convex: one convex loop that is the convex hull of all points (nothing outside it)
  ps.convex = ps.loops.size() == 1 && is_convex_polygon(loop_points(ps, ps.loops[0]));
  if (ps.convex && !hull_loop) {
    std::vector<int> hull = convex_hull_loop(ps.points), loop = ps.loops[0];
    std::sort(hull.begin(), hull.end());
    std::sort(loop.begin(), loop.end());
    ps.convex = hull == loop;
  }
  validate_point_set(ps, /*check_duplicates=*/!points_checked);
  return ps;
}

PointSet make_point_set(std::vector<Point2> points) {
  // one lexicographic sort serves the duplicate search and the hull (1e6 points: 3 sorts
  // before, of which 2 duplicate searches)
  validate_points(points, /*check_duplicates=*/false);
  const SortedPoints sorted = sort_lexicographically(points);
  check_no_duplicates(sorted);
  PointSet ps;
  ps.points = std::move(points);
  ps.loops.push_back(convex_hull_loop(sorted));
  return finish(std::move(ps), /*hull_loop=*/true, /*points_checked=*/true);
}

PointSet make_point_set(const std::vector<Point2>& points, std::vector<std::vector<int>> loops) {
  PointSet ps;
  ps.points = points;
  validate_points(points);
  for (std::size_t l = 0; l < loops.size(); ++l)
    for (int v : loops[l])
      if (v < 0 || v >= static_cast<int>(points.size()))
        throw GeometryError("boundary loop " + std::to_string(l) + " names vertex " +
                            std::to_string(v) + ", out of range");
  orient_loops(points, loops);
  ps.loops = std::move(loops);
  return finish(std::move(ps), /*hull_loop=*/false, /*points_checked=*/true);
}

PointSet make_point_set(const Domain& domain, const LayoutParams& prm) {
  return make_point_set(plan_from_domain(domain), prm);
}

}  // namespace vaultgraph::geometry
