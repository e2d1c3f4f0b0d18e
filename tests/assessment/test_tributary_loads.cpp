// The tributary self-weight (Eq. A7, tributary_loads.hpp) against exact areas: a plane (exact
// for any subdivision) and the hemisphere over an inscribed polygon (a 1D integral).
#include <catch2/catch.hpp>
#include <cmath>
#include <numeric>

#include "geometry/assessment/tributary_loads.hpp"
#include "geometry/loads/load_model.hpp"
#include "sphere_dome.hpp"

using namespace vaultgraph::geometry;

namespace {
/// z = a x + b y + c, thickness t: an envelope whose middle surface is a plane.
class PlaneEnvelope : public fixtures::BandEnvelope {
 public:
  PlaneEnvelope(double a, double b, double t) : BandEnvelope(-t / 2, t / 2), a_(a), b_(b) {}
  double middle(const Point2& p) const override { return a_ * p.x() + b_ * p.y() + 1; }

 private:
  double a_, b_;
};

/// Area of the unit hemisphere above a regular N-gon inscribed in r = 1 (vertex at angle
/// 0): per sector |theta| <= pi / N the cap over the plan triangle, int (1 - sqrt(1 -
/// rho(theta)^2)) dtheta with rho = cos(pi / N) / cos(theta) (Simpson).
double hemisphere_area_over_polygon(int N) {
  const int m = 20000;
  const double h = 2 * M_PI / N / m;
  double sum = 0;
  for (int k = 0; k <= m; ++k) {
    const double theta = -M_PI / N + k * h;
    const double rho = std::cos(M_PI / N) / std::cos(theta);
    const double f = 1 - std::sqrt(std::max(0.0, 1 - rho * rho));
    sum += f * (k == 0 || k == m ? 1 : k % 2 ? 4 : 2);
  }
  return N * sum * h / 3;
}
}  // namespace

TEST_CASE("Tributary self-weight on a plane: density t sqrt(1 + a^2 + b^2) A_i / 3, exactly") {
  const Triangulation tri = fixtures::ring_dome_triangulation(2.0, 3, 0.3);
  const PlaneEnvelope plane(0.3, -0.7, 0.25);
  const VertexData<double> area = plan_tributary_areas(tri.points, tri.faces);
  for (int m : {1, 3}) {
    const VertexData<double> f = tributary_self_weight(tri.points, tri.faces, plane, 20, m);
    for (std::size_t i = 0; i < f.size(); ++i)
      CHECK(f[i] == Approx(20 * 0.25 * std::sqrt(1 + 0.09 + 0.49) * area[i]).epsilon(1e-12));
  }
}

TEST_CASE("Tributary self-weight of the hemisphere: the sphere's area over the polygonal plan") {
  const int rings = 6;  // outer ring: a 36-gon
  const Triangulation tri = fixtures::ring_dome_triangulation(1.0, rings, 0.3);
  const fixtures::SphereDome dome(1.0, 0.1);
  const double exact = 0.1 * hemisphere_area_over_polygon(6 * rings);
  double previous_error = INFINITY;
  for (int m : {4, 16, 64}) {
    const VertexData<double> f = tributary_self_weight(tri.points, tri.faces, dome, 1, m);
    const double total = std::accumulate(f.begin(), f.end(), 0.0);
    const double error = std::abs(total / exact - 1);
    INFO("subdivisions " << m << ": total " << total << ", exact " << exact);
    CHECK(error < previous_error);
    previous_error = error;
  }
  CHECK(previous_error < 2e-3);
  // the polygonal plan itself misses the weight over the rim strip: 2 pi R^2 t is more
  CHECK(exact < 0.1 * 2 * M_PI);
}

TEST_CASE("Tributary self-weight: bad subdivisions are an error") {
  const Triangulation tri = fixtures::ring_dome_triangulation(1.0, 2);
  const fixtures::SphereDome dome(1.0, 0.1);
  CHECK_THROWS_WITH(tributary_self_weight(tri.points, tri.faces, dome, 1, 0),
                    Catch::Contains("subdivisions"));
}
