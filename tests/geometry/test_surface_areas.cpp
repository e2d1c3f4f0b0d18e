// surface_tributary_areas (load_model.hpp) against exact truths: on a plane z = a x + b y + c
// every face's area is its plan area times sqrt(1 + a^2 + b^2), and on any surface the result
// is, bit for bit, the face-by-face sum of (|(b - a) x (c - a)| / 2) / 3 in face order (the
// definition; the implementation computes it in separate passes).
#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "geometry/loads/half_sqrt_thirds.hpp"
#include "geometry/loads/load_model.hpp"

using namespace vaultgraph::geometry;

namespace {

struct Mesh {
  VertexData<Point2> points;
  std::vector<Face> faces;
};

/// A jittered n x n grid on [0, 1]^2, each cell split into two CCW triangles.
Mesh grid(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  Mesh m;
  const double h = 1.0 / (n - 1);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const bool inner = i > 0 && j > 0 && i < n - 1 && j < n - 1;
      m.points.emplace_back(h * (i + (inner ? jitter(rng) : 0)),
                            h * (j + (inner ? jitter(rng) : 0)));
    }
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const int a = j * n + i, b = a + 1, c = a + n, d = c + 1;
      m.faces.push_back({a, b, d});
      m.faces.push_back({a, d, c});
    }
  return m;
}

}  // namespace

TEST_CASE("surface tributary areas on a plane: plan thirds times sqrt(1 + a^2 + b^2)") {
  const Mesh m = grid(25, 7);
  const double a = 0.7, b = -1.3;
  VertexData<double> z(m.points.size());
  for (std::size_t i = 0; i < z.size(); ++i)
    z[i] = a * m.points[i].x() + b * m.points[i].y() + 2;
  const VertexData<double> A3 = surface_tributary_areas(m.points, m.faces, z);
  const VertexData<double> A2 = plan_tributary_areas(m.points, m.faces);
  const double stretch = std::sqrt(1 + a * a + b * b);
  double total = 0;
  for (std::size_t i = 0; i < z.size(); ++i) {
    CHECK(A3[i] == Approx(stretch * A2[i]).epsilon(1e-13));
    total += A3[i];
  }
  CHECK(total == Approx(stretch).epsilon(1e-13));  // the plan is the unit square
}

TEST_CASE("surface tributary areas: the face-by-face sums, bit for bit") {
  for (unsigned seed : {1u, 2u, 3u}) {
    const Mesh m = grid(40, seed);
    std::mt19937 rng(seed + 100);
    std::uniform_real_distribution<double> height(0, 3);
    VertexData<double> z(m.points.size());
    for (double& zi : z)
      zi = height(rng);
    VertexData<double> expected(z.size(), 0.0);
    for (const Face& f : m.faces) {
      const Point3 p0(m.points[f[0]].x(), m.points[f[0]].y(), z[f[0]]);
      const Point3 p1(m.points[f[1]].x(), m.points[f[1]].y(), z[f[1]]);
      const Point3 p2(m.points[f[2]].x(), m.points[f[2]].y(), z[f[2]]);
      const double area = 0.5 * (p1 - p0).cross(p2 - p0).norm();
      for (int v : f)
        expected[v] += area / 3.0;
    }
    const VertexData<double> A3 = surface_tributary_areas(m.points, m.faces, z);
    REQUIRE(A3.size() == expected.size());
    std::size_t differing = 0;
    for (std::size_t i = 0; i < z.size(); ++i)
      differing += A3[i] != expected[i];
    CHECK(differing == 0);
  }
}

TEST_CASE("half_sqrt_thirds: every vector width this CPU has gives the scalar expression's bits") {
  // random magnitudes over many decades, exact squares, zeros and a length that leaves a tail
  // in every width; the scalar (0.5 sqrt(x)) / 3 is the definition
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> mantissa(1.0, 2.0);
  std::uniform_int_distribution<int> exponent(-60, 60);
  std::vector<double> x(1003);
  for (double& v : x)
    v = std::ldexp(mantissa(rng), exponent(rng));
  x[0] = 0;
  x[1] = 9;
  x[2] = 1e-300;
  int tested = 0;
  for (SimdWidth w : {SimdWidth::sse2, SimdWidth::avx, SimdWidth::avx512, SimdWidth::widest}) {
    if (!simd_width_supported(w)) {
      CHECK_THROWS(half_sqrt_thirds(x.data(), x.size(), w));
      continue;
    }
    ++tested;
    INFO("width " << int(w));
    std::vector<double> t = x;
    half_sqrt_thirds(t.data(), t.size(), w);
    int differ = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
      differ += t[i] != (0.5 * std::sqrt(x[i])) / 3.0;
    CHECK(differ == 0);
    CHECK(t[1] == 0.5);
  }
  CHECK(tested >= 2);  // sse2 and widest at least
}
