// The convex hull loop of explicit points (polygon.hpp) and the duplicate search of
// validate_points, against brute-force definitions written here: a point is on the hull
// boundary iff it lies on a supporting line of the set; duplicates by comparing all pairs.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "geometry/input/point_set.hpp"
#include "geometry/input/polygon.hpp"

using namespace vaultgraph::geometry;

namespace {

// Points on the boundary of the convex hull, by definition: p is on it iff some line through
// two points of the set has every point on one side (or on it) and p on it. O(n^3).
std::vector<int> brute_force_hull_loop(const std::vector<Point2>& p) {
  const int n = static_cast<int>(p.size());
  const double eps = 1e-12;
  std::set<int> on;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      if (a == b) continue;
      const double len = (p[b] - p[a]).norm();
      bool supporting = true;
      for (int c = 0; c < n && supporting; ++c)
        supporting = cross(p[a], p[b], p[c]) / len >= -eps;
      if (!supporting) continue;
      for (int c = 0; c < n; ++c)
        if (std::abs(cross(p[a], p[b], p[c])) / len <= eps) on.insert(c);
    }
  // CCW order by angle around the centroid of the boundary points
  Point2 centre(0, 0);
  for (int v : on)
    centre += p[v] / static_cast<double>(on.size());
  std::vector<int> loop(on.begin(), on.end());
  std::sort(loop.begin(), loop.end(), [&](int u, int v) {
    return std::atan2(p[u].y() - centre.y(), p[u].x() - centre.x()) <
           std::atan2(p[v].y() - centre.y(), p[v].x() - centre.x());
  });
  return loop;
}

std::vector<int> starting_at_smallest(std::vector<int> loop) {
  std::rotate(loop.begin(), std::min_element(loop.begin(), loop.end()), loop.end());
  return loop;
}

}  // namespace

TEST_CASE("convex hull loop: equals the brute-force boundary on round, gridded and mixed sets",
          "[geometry][hull]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<std::vector<Point2>> sets;
  {  // points on a circle (every one a corner) around random interior points
    std::vector<Point2> p;
    for (int k = 0; k < 60; ++k) {
      const double t = 2 * M_PI * (k + 0.5 * u(rng) * 0.9) / 60;
      p.emplace_back(3 * std::cos(t), 3 * std::sin(t));
    }
    for (int k = 0; k < 90; ++k)
      p.emplace_back(u(rng), u(rng));
    std::shuffle(p.begin(), p.end(), rng);
    sets.push_back(p);
  }
  {  // a 12 x 12 lattice: 44 boundary points, most of them collinear on the 4 edges
    std::vector<Point2> p;
    for (int j = 0; j < 12; ++j)
      for (int i = 0; i < 12; ++i)
        p.emplace_back(i * 0.25, j * 0.5);
    std::shuffle(p.begin(), p.end(), rng);
    sets.push_back(p);
  }
  {  // jittered interior, points exactly on the edges of a triangle, a vertical edge
    std::vector<Point2> p = {{0, 0}, {4, 0}, {4, 4}};
    for (int k = 1; k < 8; ++k)
      p.emplace_back(4.0 * k / 8, 0), p.emplace_back(4, 4.0 * k / 8),
          p.emplace_back(4.0 * k / 8, 4.0 * k / 8);
    for (int k = 0; k < 80; ++k) {
      const double x = 2 + 1.9 * u(rng), y = 0.05 + (x - 0.1) * 0.5 * (1 + u(rng));
      if (y < x - 0.05) p.emplace_back(x, y);
    }
    std::shuffle(p.begin(), p.end(), rng);
    sets.push_back(p);
  }
  for (const auto& p : sets) {
    const std::vector<int> expected = starting_at_smallest(brute_force_hull_loop(p));
    REQUIRE(expected.size() >= 3);
    REQUIRE(starting_at_smallest(convex_hull_loop(p)) == expected);
    REQUIRE(starting_at_smallest(convex_hull_loop(sort_lexicographically(p))) == expected);
    const PointSet ps = make_point_set(p);
    REQUIRE(ps.loops.size() == 1);
    REQUIRE(starting_at_smallest(ps.loops[0]) == expected);
    REQUIRE(ps.convex);
  }
}

TEST_CASE("duplicates: the smallest duplicated position with its two smallest indices",
          "[geometry][hull]") {
  std::vector<Point2> p;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 200; ++k)
    p.emplace_back(u(rng), u(rng));
  p[150] = p[20];  // a duplicate pair, and a triple at a smaller position
  p[90] = p[170] = p[40] = Point2(0.001, 0.5);
  // brute force: among all equal pairs, the lexicographically smallest position, then the two
  // smallest indices there
  int a = -1, b = -1;
  for (int i = 0; i < 200; ++i)
    for (int j = i + 1; j < 200; ++j)
      if (p[i] == p[j]) {
        const bool smaller = a < 0 || p[i].x() < p[a].x() ||
                             (p[i].x() == p[a].x() && p[i].y() < p[a].y()) ||
                             (p[i] == p[a] && (i < a || (i == a && j < b)));
        if (smaller) a = i, b = j;
      }
  REQUIRE(a == 40);
  REQUIRE(b == 90);
  REQUIRE_THROWS_WITH(validate_points(p), Catch::Contains("points 40 and 90 are duplicates"));
  REQUIRE_THROWS_WITH(make_point_set(p), Catch::Contains("points 40 and 90 are duplicates"));
}
