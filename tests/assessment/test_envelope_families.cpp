// The parametric families' cases not covered in tests/geometry/test_envelopes.cpp, against
// closed forms: the segmental barrel (rise f < half span a: one arc of radius
// rho = (a^2 + f^2) / (2f) centred rho - f below the crown), a barrel along a rotated axis
// (constant along it, its plan the rotated rectangle) and a rotated cross / pavilion vault
// (the unrotated one seen in rotated coordinates).
#include <catch2/catch.hpp>
#include <cmath>

#include "geometry/assessment/parametric_envelopes.hpp"

using namespace vaultgraph::geometry;

namespace {
Point2 rotated(const Point2& p, double angle) {
  return Point2(std::cos(angle) * p.x() - std::sin(angle) * p.y(),
                std::sin(angle) * p.x() + std::cos(angle) * p.y());
}
}  // namespace

TEST_CASE("segmental barrel: one arc of radius (a^2 + f^2) / (2 f) centred below the springing") {
  BarrelParams p;
  p.span = 8, p.rise = 2, p.length = 6, p.axis_angle = M_PI / 2, p.springing = 1;
  p.thickness = 0.4;  // axis along y: the section is in x
  const auto barrel = make_barrel_envelope(p);
  const double rho = (16.0 + 4.0) / 4.0, zc = 1 + 2 - rho;  // 5 and -2
  for (const double x : {-3.9, -2.5, 0.0, 1.0, 3.0}) {
    const Point2 q(x, 0.7);
    CHECK(barrel->middle(q) == Approx(zc + std::sqrt(rho * rho - x * x)));
    for (const double s : {0.5, 1.0, 2.0}) {
      const double ri = rho - s * 0.2, re = rho + s * 0.2;
      CHECK(barrel->bounds(q, s).hi == Approx(zc + std::sqrt(re * re - x * x)));
      CHECK(barrel->bounds(q, s).lo == Approx(std::max(1.0, zc + std::sqrt(ri * ri - x * x))));
    }
    // the slope of the arc, across the axis (x)
    const double h = 1e-6;
    const double slope =
        (barrel->middle(q + Point2(h, 0)) - barrel->middle(q - Point2(h, 0))) / (2 * h);
    CHECK(barrel->middle_gradient(q).x() == Approx(slope).margin(1e-6));
    CHECK(barrel->middle_gradient(q).x() ==
          Approx(-x / std::sqrt(rho * rho - x * x)).margin(1e-12));
    CHECK(barrel->middle_gradient(q).y() == Approx(0).margin(1e-12));
  }
  CHECK(barrel->middle(Point2(4, 0)) == Approx(1));  // the springing at the half span
  CHECK(barrel->middle(Point2(0, 0)) == Approx(3));  // the crown: springing + rise
}

TEST_CASE("barrel along a rotated axis: constant along it, its plan the rotated rectangle") {
  BarrelParams p;
  p.centre = Point2(1, -2), p.span = 6, p.rise = 3, p.length = 10, p.axis_angle = M_PI / 6;
  const auto barrel = make_barrel_envelope(p);
  const Point2 along(std::cos(M_PI / 6), std::sin(M_PI / 6)), across(-along.y(), along.x());
  for (const double u : {-2.5, 0.3, 2.0}) {
    const Point2 q = p.centre + u * across;
    CHECK(barrel->middle(q) == Approx(std::sqrt(9 - u * u)));  // semicircular, radius 3
    for (const double v : {-4.9, 2.0, 4.5})
      CHECK(barrel->middle(q + v * along) == Approx(barrel->middle(q)));
    CHECK_FALSE(barrel->contains(q + 5.01 * along));
  }
  const auto loops = barrel->springing_outline(0.5);
  REQUIRE(loops.size() == 1);
  for (const Point2& q : loops[0]) {
    const double u = (q - p.centre).dot(across), v = (q - p.centre).dot(along);
    CHECK(std::abs(u) <= 3 + 1e-12);
    CHECK(std::abs(v) <= 5 + 1e-12);
    CHECK(std::max(std::abs(u) - 3, std::abs(v) - 5) == Approx(0).margin(1e-12));  // on a side
  }
}

TEST_CASE("rotated cross and pavilion vaults are the unrotated ones in rotated coordinates") {
  CrossingParams p;
  p.span_x = 10, p.span_y = 6, p.rise = 5, p.thickness = 0.5;
  CrossingParams turned = p;
  turned.angle = 0.4, turned.centre = Point2(2, 3);
  for (const bool cross : {true, false}) {
    const auto a = cross ? make_cross_vault_envelope(p) : make_pavilion_vault_envelope(p);
    const auto b = cross ? make_cross_vault_envelope(turned) : make_pavilion_vault_envelope(turned);
    for (const Point2& q : {Point2(1, 2), Point2(-4, 1), Point2(3.5, -2.5), Point2(4.9, 0.1)}) {
      const Point2 r = turned.centre + rotated(q, 0.4);
      CHECK(b->middle(r) == Approx(a->middle(q)));
      CHECK(b->bounds(r, 0.7).lo == Approx(a->bounds(q, 0.7).lo));
      CHECK(b->bounds(r, 0.7).hi == Approx(a->bounds(q, 0.7).hi));
      const Point2 g = rotated(a->middle_gradient(q), 0.4);  // the gradient turns with the plan
      CHECK(b->middle_gradient(r).x() == Approx(g.x()).margin(1e-12));
      CHECK(b->middle_gradient(r).y() == Approx(g.y()).margin(1e-12));
    }
  }
}
