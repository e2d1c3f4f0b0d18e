// HermiteGrid: bicubic Hermite patches reproduce bicubic polynomials and are C1.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "geometry/processing/hermite_grid.hpp"

using namespace vaultgraph::geometry;

namespace {

// a bicubic polynomial (degree 3 in x and in y) and its derivatives, by hand
double f(double x, double y) {
  return 1 - 2 * x + 0.5 * y + x * y - 3 * x * x * y + 0.7 * x * x * x * y * y * y + y * y * y;
}
double fx(double x, double y) {
  return -2 + y - 6 * x * y + 2.1 * x * x * y * y * y;
}
double fy(double x, double y) {
  return 0.5 + x - 3 * x * x + 2.1 * x * x * x * y * y + 3 * y * y;
}
double fxy(double x, double y) {
  return 1 - 6 * x + 6.3 * x * x * y * y;
}
double fxx(double x, double y) {
  return -6 * y + 4.2 * x * y * y * y;
}
double fyy(double x, double y) {
  return 4.2 * x * x * x * y + 6 * y;
}

HermiteGrid sampled(double spacing, int n) {
  HermiteGrid g(Point2(-0.3, -0.2), spacing, n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const Point2 q = g.node(i, j);
      g.set(i, j, f(q.x(), q.y()), Point2(fx(q.x(), q.y()), fy(q.x(), q.y())), fxy(q.x(), q.y()));
    }
  return g;
}

}  // namespace

TEST_CASE("hermite grid: a bicubic polynomial is reproduced with its derivatives", "[hermite]") {
  const HermiteGrid g = sampled(0.17, 9);
  for (double x = -0.25; x < 1.0; x += 0.043)
    for (double y = -0.15; y < 1.1; y += 0.051) {
      const Jet2 j = g.jet(Point2(x, y));
      CHECK(j.value == Approx(f(x, y)).margin(1e-12));
      CHECK(j.gradient.x() == Approx(fx(x, y)).margin(1e-11));
      CHECK(j.gradient.y() == Approx(fy(x, y)).margin(1e-11));
      CHECK(j.hessian(0, 0) == Approx(fxx(x, y)).margin(1e-9));
      CHECK(j.hessian(0, 1) == Approx(fxy(x, y)).margin(1e-9));
      CHECK(j.hessian(1, 0) == j.hessian(0, 1));
      CHECK(j.hessian(1, 1) == Approx(fyy(x, y)).margin(1e-9));
    }
}

TEST_CASE("hermite grid: arbitrary nodal data give a C1 interpolant", "[hermite]") {
  HermiteGrid g(Point2(0, 0), 1.0, 4, 4);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i)  // data no polynomial of low degree fits
      g.set(i, j, std::sin(3.0 * i + j), Point2(std::cos(i * j + 1.0), i - 2.0 * j), 0.3 * i);
  // nodal values and slopes are interpolated
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      const Jet2 n = g.jet(g.node(i, j));
      CHECK(n.value == Approx(std::sin(3.0 * i + j)).margin(1e-14));
      CHECK(n.gradient.x() == Approx(std::cos(i * j + 1.0)).margin(1e-13));
      CHECK(n.gradient.y() == Approx(i - 2.0 * j).margin(1e-13));
    }
  // across the cell edge x = 1 and y = 2: value and gradient continuous, second derivative not
  double hessian_jump = 0;
  for (double t = 0.05; t < 3; t += 0.1) {
    const double e = 1e-9;
    const Jet2 a = g.jet(Point2(1 - e, t)), b = g.jet(Point2(1 + e, t));
    CHECK(std::abs(a.value - b.value) < 1e-7);
    CHECK((a.gradient - b.gradient).norm() < 1e-6);
    const Jet2 c = g.jet(Point2(t, 2 - e)), d = g.jet(Point2(t, 2 + e));
    CHECK(std::abs(c.value - d.value) < 1e-7);
    CHECK((c.gradient - d.gradient).norm() < 1e-6);
    hessian_jump = std::max(hessian_jump, (a.hessian - b.hessian).norm());
  }
  CHECK(hessian_jump > 1e-3);  // C1, not C2: the test can tell the two apart
  // value() is jet()'s value, bit for bit, inside, on cell edges and extrapolated
  int differ = 0;
  for (double y = -0.5; y < 3.6; y += 0.07)
    for (double x = -0.5; x < 3.6; x += 0.11)
      differ += g.value(Point2(x, y)) != g.jet(Point2(x, y)).value;
  CHECK(differ == 0);
  CHECK(g.value(Point2(1, 2)) == g.jet(Point2(1, 2)).value);
}

TEST_CASE("hermite grid: too few nodes or a bad spacing is an error", "[hermite]") {
  CHECK_THROWS_AS(HermiteGrid(Point2(0, 0), 1.0, 1, 4), GeometryError);
  CHECK_THROWS_AS(HermiteGrid(Point2(0, 0), 0.0, 3, 3), GeometryError);
  CHECK_THROWS_AS(HermiteGrid(Point2(0, 0), std::nan(""), 3, 3), GeometryError);
}

TEST_CASE("hermite grid: a NaN corner poisons its cells only, contains() is the node rectangle",
          "[hermite]") {
  HermiteGrid g = sampled(0.5, 5);  // nodes at -0.3 + 0.5 k, k = 0..4
  const double nan = std::numeric_limits<double>::quiet_NaN();
  g.set(0, 0, nan, Point2(nan, nan), nan);
  CHECK(std::isnan(g.jet(Point2(-0.1, 0.0)).value));    // a cell with that corner
  CHECK(std::isfinite(g.jet(Point2(1.2, 1.3)).value));  // a cell without it
  CHECK(g.jet(Point2(1.2, 1.3)).value == Approx(f(1.2, 1.3)).margin(1e-12));
  CHECK(g.contains(Point2(-0.3, -0.2)));
  CHECK(g.contains(Point2(1.7, 1.8)));
  CHECK_FALSE(g.contains(Point2(1.71, 0.5)));
  CHECK_FALSE(g.contains(Point2(0.5, -0.21)));
  CHECK_FALSE(g.contains(Point2(nan, 0.5)));
  // beyond the rectangle the nearest cell's polynomial extrapolates (exact for a bicubic)
  const HermiteGrid h = sampled(0.5, 5);
  CHECK(h.jet(Point2(2.3, -0.6)).value == Approx(f(2.3, -0.6)).margin(1e-10));
}
