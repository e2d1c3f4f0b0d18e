// Point sets, expressions and weights: layouts, supports and every bad input of issue 3.
#include <catch2/catch.hpp>

#include <cmath>

#include "../processing/setups.hpp"
#include "geometry/equilibrium/power_diagram.hpp"
#include "geometry/input/boundary_segments.hpp"
#include "geometry/input/expression.hpp"
#include "geometry/input/free_edges.hpp"
#include "geometry/input/point_set.hpp"
#include "geometry/input/weights.hpp"
#include "geometry/triangulation/predicates.hpp"
#include "geometry/triangulation/triangulation.hpp"

using namespace vaultgraph::geometry;
using Catch::Matchers::Contains;

TEST_CASE("point set: grid on a rectangle is exactly the lattice, boundary supported",
          "[geometry]") {
  LayoutParams lp;
  lp.nx = 5, lp.ny = 5;
  const PointSet ps = make_point_set(Domain::rectangle(0, 0, 1, 1), lp);
  REQUIRE(ps.size() == 25);
  REQUIRE(ps.loops.size() == 1);
  REQUIRE(ps.loops[0].size() == 16);
  REQUIRE(ps.convex);
  int supported = 0;
  for (bool s : ps.supported)
    supported += s;
  REQUIRE(supported == 16);
  for (const auto& p : ps.points) {
    const double gx = p.x() * 4, gy = p.y() * 4;
    REQUIRE(std::abs(gx - std::round(gx)) < 1e-12);
    REQUIRE(std::abs(gy - std::round(gy)) < 1e-12);
  }
}

TEST_CASE("point set: jittered and random layouts are deterministic for a seed", "[geometry]") {
  LayoutParams lp;
  lp.layout = Layout::jittered_grid;
  lp.nx = 9, lp.ny = 7, lp.seed = 42;
  const auto a = make_point_set(Domain::rectangle(0, 0, 2, 1), lp);
  const auto b = make_point_set(Domain::rectangle(0, 0, 2, 1), lp);
  REQUIRE(a.points == b.points);
  lp.seed = 43;
  const auto c = make_point_set(Domain::rectangle(0, 0, 2, 1), lp);
  REQUIRE(a.points != c.points);
  lp.layout = Layout::random;
  lp.n = 50;
  const auto r = make_point_set(Domain::rectangle(0, 0, 2, 1), lp);
  REQUIRE(r.size() == 50 + static_cast<int>(r.loops[0].size()));
  // Uniform01 is bit-exact: the standard fixes the 10000th output of mt19937_64(5489) as
  // 9981545732273789042, and we map it as (x >> 11) / 2^53.
  Uniform01 u(5489);
  for (int k = 0; k < 9999; ++k)
    u();
  REQUIRE(u() == 0.5411006783847329);
}

TEST_CASE("point set: polygon with a hole records outer CCW and hole CW loops", "[geometry]") {
  Domain d = Domain::rectangle(0, 0, 3, 3);
  d.holes.push_back({{1, 1}, {2, 1}, {2, 2}, {1, 2}});  // given CCW, stored CW
  LayoutParams lp;
  lp.nx = lp.ny = 13;
  const PointSet ps = make_point_set(d, lp);
  REQUIRE(ps.loops.size() == 2);
  REQUIRE_FALSE(ps.convex);
  for (const auto& p : ps.points) {
    const bool strictly_in_hole = p.x() > 1 && p.x() < 2 && p.y() > 1 && p.y() < 2;
    REQUIRE_FALSE(strictly_in_hole);
  }
}

TEST_CASE("point set: explicit points take their convex hull as supported boundary", "[geometry]") {
  const std::vector<Point2> p{{0, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}, {1, 1}};
  const PointSet ps = make_point_set(p);
  REQUIRE(ps.loops[0].size() == 5);  // (1,0) lies on a hull edge and is kept
  REQUIRE(ps.supported == VertexData<bool>{true, true, true, true, true, false});
}

TEST_CASE("point set: bad inputs are GeometryErrors naming the index", "[geometry]") {
  REQUIRE_THROWS_WITH(make_point_set(std::vector<Point2>{{0, 0}, {1, 0}}), Contains("2 point(s)"));
  REQUIRE_THROWS_WITH(make_point_set(std::vector<Point2>{{0, 0}, {1, 0}, {0, 1}, {1, 0}}),
                      Contains("points 1 and 3 are duplicates"));
  REQUIRE_THROWS_WITH(make_point_set(std::vector<Point2>{{0, 0}, {1, 1}, {2, 2}, {3, 3}}),
                      Contains("collinear"));
  REQUIRE_THROWS_WITH(make_point_set(std::vector<Point2>{{0, 0}, {1, 0}, {0, std::nan("")}}),
                      Contains("point 2 has a non-finite coordinate"));
  REQUIRE_THROWS_WITH(make_point_set(std::vector<Point2>{{0, 0}, {1, 0}, {0, 1}, {HUGE_VAL, 1}}),
                      Contains("point 3 has a non-finite coordinate"));
  Domain d = Domain::rectangle(0, 0, 1, 1);
  d.holes.push_back({{0.5, 0.5}, {1.5, 0.5}, {1.5, 0.7}});
  REQUIRE_THROWS_WITH(make_point_set(d, LayoutParams{}),
                      Contains("hole 0 edge 0") && Contains("crosses outer loop"));
  REQUIRE_THROWS_AS(make_point_set(d, LayoutParams{}), GeometryError);
}

TEST_CASE("expression: evaluates x, y and reports the position of a syntax error", "[geometry]") {
  const Expression f("x^2 + 3*y - sin(0)");
  REQUIRE(f(2.0, 1.0) == Approx(7.0));
  REQUIRE_THROWS_WITH(Expression("x + * y"), Contains("position 4"));
  REQUIRE_THROWS_WITH(Expression("x + z"), Contains("z"));
  // found by fuzzing: muparser stopped at the NUL and took "x" for the whole expression
  REQUIRE_THROWS_WITH(Expression(std::string("x\0 + (", 6)),
                      Contains("NUL character (at position 1)"));
  REQUIRE_THROWS_WITH(evaluate(Expression("log(x)"), {{1, 0}, {-1, 0}}), Contains("point 1"));
}

TEST_CASE("weights: stress potential gives w = x^2 + y^2 - 2 Phi and lifts back to Phi",
          "[geometry]") {
  const VertexData<Point2> p{{0.3, 0.1}, {-1, 2}, {4, 0.5}};
  const Expression phi("x^2 + 5*y^2 + x*y");
  const auto w = stress_potential_weights(p, phi);
  const auto back = lifted_heights(p, w);
  for (std::size_t i = 0; i < p.size(); ++i)
    REQUIRE(back[i] == Approx(phi(p[i])));
  const auto b = gaussian_bump(p, VertexData<double>(3, 0.0), p[0], 2.0, 0.5);
  REQUIRE(b[0] == Approx(2.0));
  REQUIRE(b[2] < 1e-10);
  const auto o = feature_offset(p, VertexData<double>(3, 0.0), {{{-2, 2}, {0, 2}}}, 1.01, 5.0);
  REQUIRE(o == VertexData<double>{0, 5, 0});
  REQUIRE_THROWS_WITH(validate_weights({0, std::nan(""), 0}, 3), Contains("weight of point 1"));
}

// Issue 13: a 32-gon oculus (radius 1.2) in [-4, 4]^2 with an unsupported rim. The layout's
// points on the 32-gon's straight edges used to be collinear, hence convex, and PowerDual
// failed at 101 x 101 ("boundary vertex 401 ... is convex"). With the free edges bowed every
// lattice size from 9 to 129 gives a valid design: every unsupported vertex a strict right
// turn (exact predicate), and the power dual of the closed segment's weights succeeds.

TEST_CASE("free edges: the oculus with an unsupported rim is valid at every lattice size 9..129",
          "[point_set][free_edges]") {
  for (int nx = 9; nx <= 129; ++nx) {
    PointSet ps = setups::oculus(nx);
    INFO("nx = " << nx);
    // the failure of the issue first: collinear rim points at 101 x 101
    if (nx == 101) CHECK_THROWS_WITH(check_unsupported_concave(ps), Catch::Contains("loop 1"));
    const int on_edges = int(ps.loops[1].size()) - int(loop_corners(ps, 1).size());
    CHECK(loop_corners(ps, 1).size() == 32);
    CHECK(bow_unsupported_edges(ps) == on_edges);
    REQUIRE_NOTHROW(check_unsupported_concave(ps));
    // the independent check: every rim vertex a strict right turn (exact predicate), every
    // moved point inside the square minus the 32-gon's disc of radius 1.2 (bowed outwards)
    const auto& L = ps.loops[1];
    const int m = int(L.size());
    for (int j = 0; j < m; ++j) {
      CHECK(orientation(ps.points[L[(j + m - 1) % m]], ps.points[L[j]], ps.points[L[(j + 1) % m]]) <
            0);
      CHECK(ps.points[L[j]].norm() <= 1.2 + 1e-12);
    }
    validate_point_set(ps);
    const Triangulation t =
        regular_triangulation(ps, close_segments(ps, VertexData<double>(ps.size(), 0.0)));
    CHECK_NOTHROW(power_dual(t));
  }
}

TEST_CASE("free edges: a straight free edge bows to a circular arc into the domain",
          "[point_set][free_edges]") {
  // the bottom edge of [0, 4] x [0, 2] unsupported between its supported corners: 8 points
  // at spacing 0.5; the arc through (0, 0), (4, 0) with sag <= 0.125 (a quarter spacing), all
  // points at the same distance from one centre on x = 2 (the circle), above y = 0
  LayoutParams lp;
  lp.nx = 9;
  lp.ny = 5;
  PointSet ps = make_point_set(Domain::rectangle(0, 0, 4, 2), lp);
  std::vector<int> bottom;
  for (int v : ps.loops[0])
    if (ps.points[v].y() == 0 && ps.points[v].x() > 0 && ps.points[v].x() < 4) bottom.push_back(v);
  REQUIRE(bottom.size() == 7);
  for (int v : bottom)
    ps.supported[v] = false;
  CHECK(bow_unsupported_edges(ps) == 7);
  CHECK_FALSE(ps.convex);
  double ymax = 0;
  for (int v : bottom) {
    CHECK(ps.points[v].y() > 0);
    ymax = std::max(ymax, ps.points[v].y());
  }
  CHECK(ymax <= 0.125 + 1e-12);
  // circle through (0,0), (4,0) and the apex (2, ymax): centre (2, c), c = (ymax^2 - 4) / (2 ymax)
  const double c = (ymax * ymax - 4) / (2 * ymax), R = std::hypot(2.0, c);
  for (int v : bottom)
    CHECK(std::abs((ps.points[v] - Point2(2, c)).norm() - R) < 1e-12);
  REQUIRE_NOTHROW(check_unsupported_concave(ps));
  // a convex corner left unsupported is named as the user wrote it: loop 0, corner 1 (4, 0)
  PointSet bad = make_point_set(Domain::rectangle(0, 0, 4, 2), lp);
  bad.supported[bad.loops[0][loop_corners(bad, 0)[1]]] = false;
  CHECK_THROWS_WITH(check_unsupported_concave(bad),
                    Catch::Contains("loop 0 (outer), corner 1 (4, 0)"));
}
