// The parametric envelopes (nodes/geometry/assessment) against closed forms: heights of the
// concentric spheres and cylinders, pointed arches through their two centres, the shell volume
// 2/3 pi ((R + t/2)^3 - (R - t/2)^3) and the spherical-cap area 2 pi R f, the half-bicylinder
// (pavilion) area 8 a^2 and the groin-vault area (4 pi - 8) a^2, integrated here with our own
// quadrature; gradients and s-derivatives against central finite differences.
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>

#include "geometry/assessment/parametric_envelopes.hpp"

using namespace vaultgraph::geometry;
using Catch::Matchers::Contains;

namespace {

/// Midpoint rule in phi for x = a sin(phi) on [-a, a]: the substitution absorbs the
/// 1 / sqrt(a^2 - x^2) of a vertical tangent at x = +-a (dx = a cos(phi) dphi).
template <class F>
double integrate_sine_substituted(double a, int n, F f) {
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const double phi = -M_PI / 2 + M_PI * (i + 0.5) / n;
    sum += f(a * std::sin(phi)) * a * std::cos(phi) * (M_PI / n);
  }
  return sum;
}

/// Integral of f over the disk of radius a about c, in polar coordinates with rho = a sin(phi).
double integrate_disk(const Point2& c, double a, const std::function<double(Point2)>& f) {
  const int n_rho = 800, n_theta = 256;
  double sum = 0;
  for (int i = 0; i < n_rho; ++i) {
    const double phi = (M_PI / 2) * (i + 0.5) / n_rho, rho = a * std::sin(phi);
    const double drho = a * std::cos(phi) * (M_PI / 2) / n_rho;
    for (int k = 0; k < n_theta; ++k) {
      const double theta = 2 * M_PI * (k + 0.5) / n_theta;
      sum +=
          f(c + rho * Point2(std::cos(theta), std::sin(theta))) * rho * drho * (2 * M_PI / n_theta);
    }
  }
  return sum;
}

double integrate_rectangle(double hx, double hy, const std::function<double(Point2)>& f) {
  return integrate_sine_substituted(hx, 600, [&](double x) {
    return integrate_sine_substituted(hy, 600, [&](double y) { return f(Point2(x, y)); });
  });
}

double shell_weight(const Envelope& e, const Point2& p) {
  return e.weight_per_plan_area(p, 1.0, 1.0);  // density 1: m^3 of masonry per m^2 of plan
}

/// Central differences of the middle surface and of the bounds in s, checked at p.
void check_derivatives(const Envelope& e, const Point2& p, double s) {
  const double h = 1e-6;
  const Point2 g = e.middle_gradient(p);
  const double gx = (e.middle(p + Point2(h, 0)) - e.middle(p - Point2(h, 0))) / (2 * h);
  const double gy = (e.middle(p + Point2(0, h)) - e.middle(p - Point2(0, h))) / (2 * h);
  CHECK(g.x() == Approx(gx).margin(1e-6));
  CHECK(g.y() == Approx(gy).margin(1e-6));
  const double hs = 1e-5;
  const EnvelopeBounds b = e.bounds(p, s), bp = e.bounds(p, s + hs), bm = e.bounds(p, s - hs);
  CHECK(b.dlo_ds == Approx((bp.lo - bm.lo) / (2 * hs)).margin(1e-7));
  CHECK(b.dhi_ds == Approx((bp.hi - bm.hi) / (2 * hs)).margin(1e-7));
  CHECK(b.d2lo_ds2 == Approx((bp.dlo_ds - bm.dlo_ds) / (2 * hs)).margin(1e-6));
  CHECK(b.d2hi_ds2 == Approx((bp.dhi_ds - bm.dhi_ds) / (2 * hs)).margin(1e-6));
  CHECK(b.lo <= e.middle(p) + 1e-12);
  CHECK(b.hi >= e.middle(p) - 1e-12);
}

}  // namespace

TEST_CASE("hemispherical dome: concentric spheres R -+ s t / 2, derivatives", "[envelope]") {
  DomeParams p;
  p.centre = Point2(1, 2), p.radius = 5, p.rise = 5, p.springing = 0.5, p.thickness = 0.4;
  const auto dome = make_dome_envelope(p);
  CHECK(dome->kind() == "dome");
  CHECK(dome->springing_height() == 0.5);
  for (double rho : {0.0, 1.0, 3.0, 4.7}) {
    for (double s : {0.5, 1.0, 1.7}) {
      const Point2 q = p.centre + rho * Point2(0.6, 0.8);
      const EnvelopeBounds b = dome->bounds(q, s);
      const double ri = 5 - s * 0.2, re = 5 + s * 0.2;
      CHECK(b.hi == Approx(0.5 + std::sqrt(re * re - rho * rho)));
      CHECK(b.lo == Approx(ri > rho ? 0.5 + std::sqrt(ri * ri - rho * rho) : 0.5));
      CHECK(dome->middle(q) == Approx(0.5 + std::sqrt(25 - rho * rho)));
      CHECK(dome->thickness(q) == 0.4);
    }
  }
  // Between the intrados' springing circle (R - t/2) and the extrados' one (R + t/2) the
  // intrados is the springing plane; beyond R + t/2 the plan ends.
  const Point2 ring = p.centre + Point2(5.1, 0);
  CHECK(dome->bounds(ring, 1).lo == 0.5);
  CHECK(dome->bounds(ring, 1).dlo_ds == 0);
  CHECK(dome->bounds(ring, 1).hi == Approx(0.5 + std::sqrt(5.2 * 5.2 - 5.1 * 5.1)));
  CHECK(dome->contains(ring));
  CHECK_FALSE(dome->contains(p.centre + Point2(0, 5.21)));
  for (const Point2& q : {Point2(2, 3), Point2(-1.5, 4), Point2(4.5, 2.1)})
    for (double s : {0.6, 1.0, 1.4})
      check_derivatives(*dome, q, s);
}

TEST_CASE("dome self-weight integrates to the shell volume and the cap area", "[envelope]") {
  const double R = 5, t = 0.5;
  DomeParams p;
  p.radius = R, p.rise = R, p.thickness = t;
  const auto dome = make_dome_envelope(p);
  // Hemisphere: the exact volume between the spheres is 2/3 pi ((R+t/2)^3 - (R-t/2)^3)
  // = 2 pi R^2 t + pi t^3 / 6; weight_per_plan_area lumps it on the middle surface
  // (2 pi R^2 t), a relative difference t^2 / (12 R^2) = 8e-4 here.
  const double exact = 2.0 / 3.0 * M_PI * (std::pow(R + t / 2, 3) - std::pow(R - t / 2, 3));
  const double lumped =
      integrate_disk(p.centre, R, [&](Point2 q) { return shell_weight(*dome, q); });
  CHECK(std::abs(lumped / exact - 1) < 1e-3);
  CHECK(lumped == Approx(2 * M_PI * R * R * t).epsilon(1e-5));
  // The bounds themselves enclose exactly the shell: the integral of hi - lo over the
  // extrados' plan disk.
  const double between = integrate_disk(p.centre, R + t / 2, [&](Point2 q) {
    const EnvelopeBounds b = dome->bounds(q, 1);
    return b.hi - b.lo;
  });
  CHECK(between == Approx(exact).epsilon(2e-4));
  // A shallow cap (rise f < R): area 2 pi R f, so the lumped weight is 2 pi R f t.
  DomeParams cap = p;
  cap.rise = 2;
  const auto shallow = make_dome_envelope(cap);
  const double a = std::sqrt(2 * (2 * R - 2));
  CHECK(shallow->middle(Point2(a, 0)) == Approx(0).margin(1e-12));
  CHECK(shallow->middle(Point2::Zero()) == Approx(2));
  const double w =
      integrate_disk(cap.centre, a, [&](Point2 q) { return shell_weight(*shallow, q); });
  CHECK(w == Approx(2 * M_PI * R * 2 * t).epsilon(1e-4));
  check_derivatives(*shallow, Point2(1, 2), 1.0);
  // The springing outline is the middle surface's springing circle, counter-clockwise.
  const auto loops = shallow->springing_outline(0.5);
  REQUIRE(loops.size() == 1);
  double area2 = 0;
  for (size_t i = 0; i < loops[0].size(); ++i) {
    const Point2 &u = loops[0][i], &v = loops[0][(i + 1) % loops[0].size()];
    area2 += u.x() * v.y() - u.y() * v.x();
    CHECK(u.norm() == Approx(a));
    CHECK((v - u).norm() <= 0.5);
  }
  CHECK(area2 > 0);
}

TEST_CASE("barrels: semicircular and pointed cross-sections", "[envelope]") {
  BarrelParams p;
  p.centre = Point2(0, 0), p.span = 8, p.rise = 4, p.length = 6, p.axis_angle = M_PI / 2;
  p.thickness = 0.4;
  const auto semi = make_barrel_envelope(p);  // axis along y: the section is in x
  CHECK(semi->kind() == "barrel");
  CHECK(semi->middle(Point2(2, 1)) == Approx(std::sqrt(16 - 4)));
  CHECK(semi->bounds(Point2(2, 1), 1).hi == Approx(std::sqrt(4.2 * 4.2 - 4)));
  CHECK(semi->bounds(Point2(2, 1), 1).lo == Approx(std::sqrt(3.8 * 3.8 - 4)));
  CHECK(semi->middle(Point2(2, 2.9)) == semi->middle(Point2(2, -2.9)));
  CHECK(semi->contains(Point2(4.19, 2.9)));
  CHECK_FALSE(semi->contains(Point2(4.21, 0)));
  CHECK_FALSE(semi->contains(Point2(0, 3.01)));
  // The hollow cross-section is half an annulus: area pi a t.
  const double section = integrate_sine_substituted(4.2, 4000, [&](double x) {
    const EnvelopeBounds b = semi->bounds(Point2(x, 0), 1);
    return b.hi - b.lo;
  });
  CHECK(section == Approx(M_PI * 4 * 0.4).epsilon(2e-4));
  check_derivatives(*semi, Point2(1.3, 0.2), 1.0);
  check_derivatives(*semi, Point2(-3.1, 0.2), 0.8);

  // Pointed: span 2a = 8, rise 6; each half is an arc of radius (a^2 + f^2) / (2a) = 6.5
  // centred on the springing line on the far side of the crown, at x = +-(6.5 - 4).
  p.rise = 6;
  const auto pointed = make_barrel_envelope(p);
  CHECK(pointed->middle(Point2(0, 0)) == Approx(6));
  CHECK(pointed->middle(Point2(4, 0)) == Approx(0).margin(1e-12));
  for (double x : {-3.5, -2.0, -0.5, 0.7, 2.5}) {
    const Point2 centre(x < 0 ? 2.5 : -2.5, 0);  // (x, z) of the arc's centre
    const double z = pointed->middle(Point2(x, 0.3));
    CHECK(std::hypot(x - centre.x(), z) == Approx(6.5));
    CHECK(std::hypot(x - centre.x(), pointed->bounds(Point2(x, 0), 1.5).hi) == Approx(6.5 + 0.3));
    check_derivatives(*pointed, Point2(x, 0.3), 1.2);
  }
}

TEST_CASE("cross and pavilion vaults: the higher and the lower of two barrels", "[envelope]") {
  CrossingParams p;
  p.span_x = p.span_y = 10, p.rise = 5, p.thickness = 0.5;
  const auto cross = make_cross_vault_envelope(p);
  const auto pavilion = make_pavilion_vault_envelope(p);
  CHECK(cross->kind() == "cross_vault");
  CHECK(pavilion->kind() == "pavilion_vault");
  for (const Point2& q : {Point2(1, 2), Point2(-4, 1), Point2(3.5, -4.5), Point2(4.9, 0)}) {
    const double m = std::min(q.x() * q.x(), q.y() * q.y());
    const double M = std::max(q.x() * q.x(), q.y() * q.y());
    CHECK(cross->middle(q) == Approx(std::sqrt(25 - m)));
    CHECK(pavilion->middle(q) == Approx(std::sqrt(25 - M)));
    CHECK(cross->bounds(q, 1).hi == Approx(std::sqrt(5.25 * 5.25 - m)));
    CHECK(pavilion->bounds(q, 1).lo == Approx(std::sqrt(std::max(0.0, 4.75 * 4.75 - M))));
    check_derivatives(*cross, q, 1.0);
    check_derivatives(*pavilion, q, 1.1);
  }
  // Face arch of the cross vault, springing line of the pavilion vault, both on a side.
  CHECK(cross->middle(Point2(0, -5)) == Approx(5));
  CHECK(pavilion->middle(Point2(0, -5)) == Approx(0).margin(1e-12));
  // Surface areas: the pavilion vault is half a Steinmetz bicylinder (8 a^2), the cross
  // vault the rest of the two barrels ((4 pi - 8) a^2).
  const double a = 5, t = 0.5;
  const double wp = integrate_rectangle(a, a, [&](Point2 q) { return shell_weight(*pavilion, q); });
  const double wc = integrate_rectangle(a, a, [&](Point2 q) { return shell_weight(*cross, q); });
  CHECK(wp == Approx(8 * a * a * t).epsilon(1e-3));
  CHECK(wc == Approx((4 * M_PI - 8) * a * a * t).epsilon(1e-3));
  CHECK(cross->contains(Point2(5.2, 5.2)));
  CHECK_FALSE(cross->contains(Point2(5.3, 0)));
  CHECK(pavilion->springing_outline(1.0)[0].size() == 40);
}

TEST_CASE("envelope parameters out of range are errors that say which", "[envelope]") {
  DomeParams d;
  d.rise = 6;
  CHECK_THROWS_WITH(make_dome_envelope(d), Contains("rise 6 exceeds the radius 5"));
  d.rise = 5, d.thickness = 10;
  CHECK_THROWS_WITH(make_dome_envelope(d), Contains("thickness 10"));
  d.thickness = -1;
  CHECK_THROWS_WITH(make_dome_envelope(d), Contains("thickness must be a positive"));
  BarrelParams b;
  b.length = 0;
  CHECK_THROWS_WITH(make_barrel_envelope(b), Contains("length"));
  CrossingParams c;
  c.span_x = std::nan("");
  CHECK_THROWS_WITH(make_cross_vault_envelope(c), Contains("half span"));
}
