// Warm-started regular triangulation (regular_triangulation_update) against the from-scratch
// one (CGAL Regular_triangulation_2 on convex domains, constrained Delaunay + flips on holed
// ones) on seeded random inputs, and the filtered power test against CGAL's exact one.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <catch2/catch.hpp>

#include "fixtures.hpp"
#include "geometry/triangulation/predicates.hpp"

using namespace vaultgraph::geometry;
using namespace fixtures;

namespace {

void require_same(const Triangulation& a, const Triangulation& b) {
  REQUIRE(a.faces == b.faces);
  REQUIRE(a.hidden == b.hidden);
  REQUIRE(a.loops == b.loops);
  REQUIRE(a.nonregular == b.nonregular);
  REQUIRE(a.method == b.method);
  REQUIRE(a.points == b.points);
  REQUIRE(a.weights == b.weights);
}

// interior points moved by up to `move` h (kept inside the domain's bounding box margin)
PointSet moved(const PointSet& ps, double h, double move, Uniform01& rng) {
  PointSet q = ps;
  const auto boundary = ps.boundary_flags();
  for (int i = 0; i < ps.size(); ++i)
    if (!boundary[i]) q.points[i] += Point2(rng(-move, move), rng(-move, move)) * h;
  return q;
}

}  // namespace

TEST_CASE("power_side: the filtered test equals CGAL's exact one, degenerate cases included",
          "[geometry][predicates]") {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  const K kernel;
  const auto exact = kernel.power_side_of_oriented_power_circle_2_object();
  Uniform01 rng(5);
  int zeros = 0, checked = 0;
  for (int k = 0; k < 20000; ++k) {
    Point2 p[4];
    double w[4];
    const int mode = k % 3;  // 0: random; 1: integer lattice (exactly cocircular); 2: near it
    for (int i = 0; i < 4; ++i) {
      if (mode == 0) {
        p[i] = Point2(rng(-1, 1), rng(-1, 1));
        w[i] = rng(-0.5, 0.5);
      } else {
        p[i] = Point2(std::floor(rng(0, 3)), std::floor(rng(0, 3)));
        w[i] = mode == 1 ? 0.0 : rng(-1, 1) * 1e-15;
      }
    }
    if (orientation(p[0], p[1], p[2]) <= 0) continue;
    const K::Weighted_point_2 A(K::Point_2(p[0].x(), p[0].y()), w[0]),
        B(K::Point_2(p[1].x(), p[1].y()), w[1]), C(K::Point_2(p[2].x(), p[2].y()), w[2]),
        D(K::Point_2(p[3].x(), p[3].y()), w[3]);
    const int want = static_cast<int>(exact(A, B, C, D));
    REQUIRE(power_side(p[0], w[0], p[1], w[1], p[2], w[2], p[3], w[3]) == want);
    zeros += want == 0;
    ++checked;
  }
  REQUIRE(checked > 5000);
  REQUIRE(zeros > 100);  // the exact fallback was exercised
}

TEST_CASE(
    "regular_triangulation_update: equals the from-scratch CGAL triangulation after weight and "
    "position changes (convex domain, seeded random inputs)",
    "[geometry][invariant5]") {
  int warm = 0, rebuilt_with_hidden = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const int n = 12 + int(seed % 4) * 3;
    const double h = 1.0 / (n - 1);
    PointSet ps = jittered_square(n, seed);
    VertexData<double> w = random_scaled_weights(ps, h, 0.3, 100 + seed);
    Triangulation t = regular_triangulation(ps, w);
    Uniform01 rng(200 + seed);
    const auto boundary = ps.boundary_flags();
    // a chain of updates, each from the previous result, as CIMC and ODT use it
    for (int step = 0; step < 12; ++step) {
      const double dw = step % 4 == 3 ? 1.0 : 0.1;  // every 4th step large: hides vertices
      for (int i = 0; i < ps.size(); ++i)
        if (!boundary[i]) w[i] += rng(-dw, dw) * h * h;
      if (step % 2 == 1) ps = moved(ps, h, 0.05, rng);
      const Triangulation up = regular_triangulation_update(t, ps, w);
      const Triangulation scratch = regular_triangulation(ps, w);
      require_same(up, scratch);
      warm += up.flips > 0;  // the CGAL path reports 0 flips: these came from the warm path
      rebuilt_with_hidden += !scratch.hidden.empty();
      t = up;
    }
  }
  REQUIRE(warm > 20);
  REQUIRE(rebuilt_with_hidden > 0);
}

TEST_CASE(
    "regular_triangulation_update: equals the from-scratch triangulation on a holed domain "
    "(seeded random inputs)",
    "[geometry][invariant5]") {
  int differing_flips = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    LayoutParams lp;
    lp.layout = Layout::jittered_grid;
    lp.nx = lp.ny = 16;
    lp.seed = seed;
    PointSet ps = make_point_set(square_with_hole(), lp);
    const double h = 3.0 / 15;
    VertexData<double> w = random_scaled_weights(ps, h, 0.1, 300 + seed);
    Triangulation t = regular_triangulation(ps, w);
    Uniform01 rng(400 + seed);
    const auto boundary = ps.boundary_flags();
    for (int step = 0; step < 8; ++step) {
      for (int i = 0; i < ps.size(); ++i)
        if (!boundary[i]) w[i] += rng(-0.05, 0.05) * h * h;
      if (step % 2 == 1) ps = moved(ps, h, 0.03, rng);
      const Triangulation up = regular_triangulation_update(t, ps, w);
      const Triangulation scratch = regular_triangulation(ps, w);
      require_same(up, scratch);
      differing_flips += up.flips != scratch.flips;  // warm: flips from the old connectivity
      t = up;
    }
  }
  REQUIRE(differing_flips > 10);
}

TEST_CASE("regular_triangulation_update: degenerate inputs are rebuilt, equal to CGAL",
          "[geometry][invariant5]") {
  // an exact grid with zero weights: every square is cocircular, so the regular triangulation
  // is not unique and the update must give CGAL's choice
  LayoutParams lp;
  lp.layout = Layout::grid;
  lp.nx = lp.ny = 9;
  const PointSet ps = make_point_set(Domain::rectangle(0, 0, 1, 1), lp);
  const VertexData<double> w(ps.size(), 0.0);
  const Triangulation t = regular_triangulation(ps, w);
  VertexData<double> w1 = w;
  w1[ps.size() / 2] = 1e-3;
  require_same(regular_triangulation_update(t, ps, w1), regular_triangulation(ps, w1));
  require_same(regular_triangulation_update(t, ps, w), t);
  // a changed boundary weight is a rebuild too
  VertexData<double> w2 = w1;
  w2[ps.loops[0][3]] = 1e-3;
  require_same(regular_triangulation_update(t, ps, w2), regular_triangulation(ps, w2));
}
