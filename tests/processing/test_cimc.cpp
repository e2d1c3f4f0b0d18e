// CIMC smoothing (paper Sec. 4.2, Eqs. 6-8).
#include <catch2/catch.hpp>
#include <cmath>
#include <iostream>

#include "geometry/equilibrium/hodge_star_linear.hpp"
#include "geometry/processing/cimc_smooth.hpp"
#include "setups.hpp"

using namespace vaultgraph::geometry;

TEST_CASE("cimc: Eq. 8 denominator equals a finite-difference derivative of 4 A_i", "[cimc]") {
  const auto f = setups::fig5(0.05, 3);
  const PowerDiagram d = power_dual(f.t);
  int checked = 0;
  for (int i = 0; i < d.topology.num_vertices; ++i) {
    if (d.topology.isolated[i] || d.topology.on_boundary[i]) continue;
    const double den = cimc_newton_denominator(d, i);
    // central difference with the connectivity kept (tiny step, same faces)
    const double h = 1e-6;
    Triangulation tp = f.t, tm = f.t;
    tp.weights[i] += h;
    tm.weights[i] -= h;
    const double fd = 4 * (power_dual(tp).cell_areas[i] - power_dual(tm).cell_areas[i]) / (2 * h);
    CHECK(den == Approx(fd).epsilon(1e-5));
    if (++checked == 25) break;
  }
  CHECK(checked == 25);
}

TEST_CASE("cimc: Fig. 5 set-up, spread of 2F_i/A_i falls >= 10x in 35 iterations", "[cimc]") {
  for (double s : {0.08, 0.3}) {
    const auto f = setups::fig5(s, 5);
    CimcOptions o;
    o.H = 1.0;
    o.iterations = 35;
    const CimcResult r = cimc_smooth(f.t, f.F, o);
    const double s0 = r.log.front().spread, s1 = r.log.back().spread;
    INFO("weights up to " << s << " h^2: spread " << s0 << " -> " << s1 << " in "
                          << r.log.size() - 1 << " iterations");
    CHECK(s1 * 10 <= s0);
    // the result is a regular triangulation again: *1 >= 0 on interior edges
    const PowerDiagram d = power_dual(r.triangulation);
    const EdgeData<double> star = hodge_star(d);
    for (int e = 0; e < d.topology.num_edges(); ++e)
      if (!d.topology.is_boundary_edge(e)) CHECK(star[e] >= -1e-9);
    // boundary weights are fixed
    const auto b = f.ps.boundary_flags();
    for (int i = 0; i < f.ps.size(); ++i)
      if (b[i]) CHECK(r.triangulation.weights[i] == f.t.weights[i]);
  }
}

TEST_CASE("cimc: the median H and a CIMC input is a fixed point", "[cimc]") {
  // zero weights on an exact grid: every interior cell has the same area h^2, so with
  // uniform loads 2F/A is constant and nothing moves
  LayoutParams lp;
  lp.nx = lp.ny = 9;
  const PointSet ps = make_point_set(Domain::rectangle(0, 0, 1, 1), lp);
  const Triangulation t = regular_triangulation(ps, VertexData<double>(ps.size(), 0.0));
  VertexData<double> F(ps.size(), 0.0);
  const auto b = ps.boundary_flags();
  for (int i = 0; i < ps.size(); ++i)
    if (!b[i]) F[i] = 0.01;
  const CimcResult r = cimc_smooth(t, F);
  CHECK(r.H == Approx(2 * 0.01 / (0.125 * 0.125)));
  CHECK(r.converged);
  CHECK(r.log.size() == 1);
}

TEST_CASE("cimc: keep_topology keeps every edge", "[cimc]") {
  const auto f = setups::fig5(0.3, 7);
  CimcOptions o;
  o.H = 1.0;
  o.iterations = 10;
  o.keep_topology = true;
  const CimcResult r = cimc_smooth(f.t, f.F, o);
  CHECK(r.triangulation.faces == f.t.faces);
  for (const auto& L : r.log)
    CHECK(L.flips == 0);
  CHECK(r.log.back().merit < r.log.front().merit);
}

TEST_CASE("cimc: bad inputs give clear errors", "[cimc]") {
  const auto f = setups::fig5(0.1, 1);
  CHECK_THROWS_WITH(cimc_smooth(f.t, VertexData<double>(3, 0.0)),
                    Catch::Contains("3 loads for 169 vertices"));
  CimcOptions o;
  o.H = -1.0;
  CHECK_THROWS_WITH(cimc_smooth(f.t, f.F, o), Catch::Contains("H must be > 0"));
}

TEST_CASE("cimc: hidden vertices are repaired and reappear", "[cimc]") {
  // Fig. 5 set-up with four interior vertices pushed far below their neighbours' power:
  // hidden in the input (their lifted points lie above the lifted surface)
  auto f = setups::fig5(0.05, 4);
  VertexData<double> w = f.t.weights;
  const auto boundary = f.ps.boundary_flags();
  for (int v : {60, 84, 110, 130}) {
    REQUIRE_FALSE(boundary[v]);
    w[v] -= 0.2;
  }
  const Triangulation t = regular_triangulation(f.ps, w);
  REQUIRE(t.hidden.size() >= 4);
  CimcOptions o;
  o.H = 1.0;
  o.iterations = 20;
  const CimcResult r = cimc_smooth(t, f.F, o);
  CHECK(r.log.size() > 1);
  CHECK(r.log[0].hidden >= 4);
  CHECK(r.log[0].repaired >= 4);
  CHECK(r.triangulation.hidden.empty());
  CHECK(r.log.back().spread < r.log[0].spread);
  // without repair the hidden vertices stay hidden (their weights are never updated)
  o.repair_hidden = false;
  const CimcResult r2 = cimc_smooth(t, f.F, o);
  CHECK(r2.triangulation.hidden.size() >= 4);
}

TEST_CASE(
    "cimc: the smoothed triangulation is exactly the from-scratch regular triangulation of its "
    "weights (the iterations re-triangulate warm, by flips)",
    "[cimc]") {
  for (std::uint64_t seed : {3, 5, 8}) {
    for (double s : {0.08, 0.3}) {
      const auto f = setups::fig5(s, seed);
      CimcOptions o;
      o.H = 1.0;
      o.iterations = 10;
      const CimcResult r = cimc_smooth(f.t, f.F, o);
      REQUIRE(r.log.size() > 1);
      int flips = 0;
      for (const auto& L : r.log)
        flips += L.flips;
      CHECK(flips > 0);  // the connectivity did change on the way
      const Triangulation scratch =
          regular_triangulation(point_set_of(r.triangulation), r.triangulation.weights);
      CHECK(scratch.faces == r.triangulation.faces);
      CHECK(scratch.hidden == r.triangulation.hidden);
    }
  }
}
