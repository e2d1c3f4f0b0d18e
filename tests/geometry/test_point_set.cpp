// Point sets, expressions and weights: layouts, supports and every bad input of issue 3.
#include <catch2/catch.hpp>

#include "geometry/input/expression.hpp"
#include "geometry/input/point_set.hpp"
#include "geometry/input/weights.hpp"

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
