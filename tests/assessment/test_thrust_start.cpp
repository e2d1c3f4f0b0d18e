// The starting point of min_thickness (thrust_start.hpp) against the spheres' closed form: a
// height z at plan radius r lies on the extrados R + s t / 2 when s = 2 (sqrt(r^2 + z^2) - R) / t
// and on the intrados R - s t / 2 when s = 2 (R - sqrt(r^2 + z^2)) / t.
#include <catch2/catch.hpp>
#include <cmath>

#include "geometry/assessment/thrust_start.hpp"
#include "sphere_dome.hpp"

using namespace vaultgraph::geometry;

TEST_CASE("containing_scale: the thinnest envelope of the sphere dome around given heights") {
  const double R = 5, t = 0.5;
  const fixtures::SphereDome dome(R, t);
  const VertexData<Point2> p{{0, 0}, {3, 0}, {0, -4}, {1, 1}};
  // above the middle at 0 (0.1 m), below it at 1 (0.05 m), on the middle at 2 and 3
  const VertexData<double> z{R + 0.1, std::sqrt(R * R - 9) - 0.05, 3.0, dome.middle(p[3])};
  const double s_above = 2 * (R + 0.1 - R) / t;
  const double s_below = 2 * (R - std::hypot(3.0, z[1])) / t;
  CHECK(containing_scale(dome, p, z, {0, 2, 3}, 1e-3, 10) == Approx(s_above).epsilon(1e-8));
  CHECK(containing_scale(dome, p, z, {1, 3}, 1e-3, 10) == Approx(s_below).epsilon(1e-8));
  CHECK(containing_scale(dome, p, z, {0, 1, 2, 3}, 1e-3, 10) ==
        Approx(std::max(s_above, s_below)).epsilon(1e-8));
  CHECK(containing_scale(dome, p, z, {2, 3}, 1e-3, 10) == 1e-3);  // on the middle surface
  CHECK(containing_scale(dome, p, z, {0}, 1e-3, 0.5 * s_above) == 0.5 * s_above);  // not even s_hi
}

TEST_CASE("thinnest_containing_stretch finds the stretch that puts heights on the middle surface") {
  const double R = 5, t = 0.5;
  const fixtures::SphereDome dome(R, t);
  VertexData<Point2> p;
  VertexData<double> dz;
  std::vector<int> vertices;
  for (int k = 0; k < 8; ++k) {  // half the middle surface's heights: the stretch k = 2 fits
    p.push_back(0.5 * k * Point2(std::cos(k), std::sin(k)));
    dz.push_back(0.5 * dome.middle(p.back()));
    vertices.push_back(k);
  }
  const StartScale fit = thinnest_containing_stretch(dome, p, dz, 0.0, vertices, 0.3, 1e-3, 10);
  CHECK(fit.s == 1e-3);
  VertexData<double> z(p.size());
  for (int i : vertices)
    z[i] = fit.k * dz[i];
  CHECK(containing_scale(dome, p, z, vertices, 1e-4, 10) <= 1e-3);
  CHECK(fit.k == Approx(2).epsilon(1e-3));
}

TEST_CASE(
    "feasible_thickness_start: supports stay at the springing, the free vertices' heights are "
    "stretched onto the middle surface, s is 5 % above the thinnest envelope") {
  const double R = 5, t = 0.5;
  const fixtures::SphereDome dome(R, t);
  VertexData<Point2> p;
  VertexData<double> z_start;
  VertexData<bool> free_height, supported;
  for (int k = 0; k < 8; ++k) {  // free: half the middle surface's heights above z0 = 0
    p.push_back(0.5 * k * Point2(std::cos(k), std::sin(k)));
    z_start.push_back(0.5 * dome.middle(p.back()));
    free_height.push_back(true);
    supported.push_back(false);
  }
  // a support with a free height on the rim: its start height (far above the extrados,
  // sqrt((R + t/2)^2 - R^2) = 1.6 m) must not count, it stays at the springing
  p.push_back({R, 0});
  z_start.push_back(3.0);
  free_height.push_back(true);
  supported.push_back(true);
  // a vertex whose height is not free (a fixed support) is not bounded at all
  p.push_back({0, R});
  z_start.push_back(100.0);
  free_height.push_back(false);
  supported.push_back(true);
  const StartScale start =
      feasible_thickness_start(dome, p, free_height, supported, z_start, 0.0, 0.3, 1e-3, 10);
  CHECK(start.k == Approx(2).epsilon(1e-3));
  CHECK(start.s == Approx(1.05e-3).epsilon(1e-9));
  // one vertex at the crown, 0.1 t above the middle surface: the stretch R / (R + 0.1 t)
  // puts it on the middle surface
  const VertexData<Point2> crown{{0, 0}};
  const StartScale above =
      feasible_thickness_start(dome, crown, {true}, {false}, {R + 0.1 * t}, 0.0, 1.0, 1e-3, 10);
  CHECK(above.s == Approx(1.05e-3).epsilon(1e-9));
  CHECK(above.k == Approx(R / (R + 0.1 * t)).epsilon(1e-4));
  const StartScale capped = feasible_thickness_start(dome, crown, {true}, {false}, {R + 0.1 * t},
                                                     0.0, 1.0, 1e-3, 1.02e-3);
  CHECK(capped.s == 1.02e-3);  // never above s_hi
}
