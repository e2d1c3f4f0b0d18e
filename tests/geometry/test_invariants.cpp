// The invariants of docs/conventions.md (invariant 5 lives in test_triangulation.cpp), each on
// seeded random inputs, plus the unsupported-segment and self-weight properties of issue 3.
#include <tbb/task_arena.h>
#include <catch2/catch.hpp>
#include <cmath>

#include "fixtures.hpp"
#include "geometry/equilibrium/height_solve.hpp"
#include "geometry/input/boundary_segments.hpp"
#include "geometry/input/expression.hpp"

using namespace vaultgraph::geometry;
using namespace fixtures;
using Catch::Matchers::Contains;

namespace {
// Concave / holed jittered domains that go through constrained Delaunay + flips.
PointSet flip_domain(std::uint64_t seed) {
  LayoutParams lp;
  lp.layout = Layout::jittered_grid;
  lp.nx = lp.ny = 15;
  lp.seed = seed;
  return make_point_set(seed % 2 ? l_shape() : square_with_hole(), lp);
}
struct Pipeline {
  PointSet ps;
  Triangulation t;
  PowerDiagram d;
  EdgeData<double> r;
};
Pipeline run(const PointSet& ps, const VertexData<double>& w) {
  Pipeline p{ps, regular_triangulation(ps, w), {}, {}};
  p.d = power_dual(p.t);
  p.r = hodge_star(p.d);
  return p;
}
// sum_j r_ij (q_j - q_i) around vertex i for per-vertex values q
template <class Q>
Q star_sum(const PowerDiagram& d, const EdgeData<double>& r, int i, const std::vector<Q>& q) {
  Q s = q[i] * 0.0;
  for (std::size_t k = 0; k < d.topology.vertex_edges[i].size(); ++k) {
    const int e = d.topology.vertex_edges[i][k], j = d.topology.vertex_neighbors[i][k];
    s += r[e] * (q[j] - q[i]);
  }
  return s;
}
}  // namespace

TEST_CASE("invariant 1: Eq. 4 and Eq. 5 agree to 1e-9 on every interior edge, random weights",
          "[geometry][invariant1]") {
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const PointSet ps = seed <= 5 ? jittered_square(15, seed) : flip_domain(seed);
    const auto p = run(ps, random_scaled_weights(ps, 1.0 / 14, 0.7, seed));
    const auto r5 = hodge_star_cotan(p.d);
    double scale = 0;
    for (double x : p.r)
      scale = std::max(scale, std::abs(x));
    for (int e = 0; e < p.d.topology.num_edges(); ++e) {
      if (p.d.topology.is_boundary_edge(e)) continue;
      REQUIRE(std::abs(p.r[e] - r5[e]) <= 1e-9 * std::max(std::abs(p.r[e]), scale * 1e-3));
    }
  }
}

TEST_CASE("invariant 2: horizontal equilibrium sum_j r_ij (p_j - p_i) = 0 at interior vertices",
          "[geometry][invariant2]") {
  // seeds 1-5: convex square (CGAL path); 6-8: L-shape and holed square (flip path)
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const PointSet ps = seed <= 5 ? jittered_square(15, seed) : flip_domain(seed);
    const auto p = run(ps, random_scaled_weights(ps, 1.0 / 14, 0.7, seed));
    for (int i : interior_vertices(p.d)) {
      const Point2 s = star_sum(p.d, p.r, i, p.t.points);
      double mag = 0;  // scale: sum |r_ij| |p_j - p_i|
      for (std::size_t k = 0; k < p.d.topology.vertex_edges[i].size(); ++k)
        mag += std::abs(p.r[p.d.topology.vertex_edges[i][k]]) *
               (p.t.points[p.d.topology.vertex_neighbors[i][k]] - p.t.points[i]).norm();
      REQUIRE(s.norm() <= 1e-12 * mag);
    }
  }
}

TEST_CASE(
    "invariant 3: sum_j r_ij (Phi_j - Phi_i) = 2 A_i, and loads c A_i reproduce "
    "z = -(c/2) Phi + affine",
    "[geometry][invariant3]") {
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const PointSet ps0 = seed <= 5 ? jittered_square(13, seed) : flip_domain(seed);
    const auto w = random_scaled_weights(ps0, 1.0 / 12, 0.7, seed + 50);
    const auto phi = lifted_heights(ps0.points, w);
    PointSet ps = ps0;
    const double c = 2.5;
    auto affine = [](const Point2& q) { return 0.3 * q.x() - 1.1 * q.y() + 0.7; };
    for (int i = 0; i < ps.size(); ++i)
      ps.support_z[i] = -(c / 2) * phi[i] + affine(ps.points[i]);
    const auto p = run(ps, w);
    for (int i : interior_vertices(p.d)) {
      const double lhs = star_sum(p.d, p.r, i, phi);
      REQUIRE(lhs == Approx(2 * p.d.cell_areas[i]).epsilon(1e-9).margin(1e-14));
    }
    const ThrustNetwork net = solve_heights(p.d, p.r, loads_per_cell_area(p.d, c));
    for (int i = 0; i < ps.size(); ++i) {
      if (net.hidden[i]) continue;
      REQUIRE(net.vertices[i].z() ==
              Approx(-(c / 2) * phi[i] + affine(ps.points[i])).margin(1e-11));
    }
    REQUIRE(net.residual_max < 1e-12);
  }
}

TEST_CASE("invariant 4: w_i + 2 a.p_i + k translates the power diagram by -a, r unchanged",
          "[geometry][invariant4]") {
  // Derivation: |c' - p_i|^2 - w_i - 2 a.p_i = |c' + a - p_i|^2 - w_i - |a|^2 - 2 a.c', the
  // last two terms equal for all i, so c' + a is the old circumcenter: c' = c - a.
  // (So the shift is -a, not +a, with this sign of the weight change.)
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const PointSet ps = jittered_square(12, seed);
    const auto w = random_scaled_weights(ps, 1.0 / 11, 0.7, seed);
    const Point2 a(0.37, -0.21);
    const double k = 3.3;
    VertexData<double> w2 = w;
    for (int i = 0; i < ps.size(); ++i)
      w2[i] += 2 * a.dot(ps.points[i]) + k;
    const auto p1 = run(ps, w), p2 = run(ps, w2);
    REQUIRE(p1.t.faces == p2.t.faces);
    REQUIRE(p1.t.hidden == p2.t.hidden);
    for (std::size_t f = 0; f < p1.d.circumcenters.size(); ++f)
      REQUIRE((p2.d.circumcenters[f] - (p1.d.circumcenters[f] - a)).norm() < 1e-9);
    for (std::size_t e = 0; e < p1.r.size(); ++e)
      REQUIRE(p2.r[e] == Approx(p1.r[e]).margin(1e-9));
  }
}

TEST_CASE("invariant 6 (Fig. 8): max |z - s| falls as O(h^2) under refinement",
          "[geometry][invariant6]") {
  // Phi = (x^2 + y^2) / 2 (w = 0), s = (-2x^2 - 4y^2 - xy + 1) / 4, F_i = 3 A_i, supports z = s.
  const Expression s("(-2*x^2 - 4*y^2 - x*y + 1)/4");
  std::vector<double> err, rms, hs;
  for (int n : {9, 17, 33, 65}) {
    LayoutParams lp;
    lp.layout = Layout::jittered_grid;
    lp.nx = lp.ny = n;
    lp.seed = 8;
    PointSet ps = make_point_set(Domain::rectangle(-1, -1, 1, 1), lp);
    ps.support_z = evaluate(s, ps.points);
    const auto p = run(ps, constant_weights(ps.size(), 0.0));
    const ThrustNetwork net = solve_heights(p.d, p.r, loads_per_cell_area(p.d, 3.0));
    double e = 0, sq = 0;
    for (int i = 0; i < ps.size(); ++i) {
      const double d = std::abs(net.vertices[i].z() - s(ps.points[i]));
      e = std::max(e, d);
      sq += d * d;
    }
    err.push_back(e);
    rms.push_back(std::sqrt(sq / ps.size()));
    hs.push_back(2.0 / (n - 1));
  }
  for (std::size_t k = 1; k < err.size(); ++k) {
    const double order = std::log(err[k - 1] / err[k]) / std::log(hs[k - 1] / hs[k]);
    INFO("h " << hs[k] << " error " << err[k] << " observed order " << order);
    // the coarsest step (h = 0.25 -> 0.125) is pre-asymptotic on a jittered grid (~1.5)
    if (k >= 2) CHECK(order > 1.75);
    REQUIRE(order > 1.3);
    // the rms error is O(h^2) from the first refinement on (the max norm sees outliers of
    // the random jitter: order 1.43 at h = 1/64, measured)
    const double rms_order = std::log(rms[k - 1] / rms[k]) / std::log(hs[k - 1] / hs[k]);
    CHECK(rms_order > 1.7);
    WARN("Fig. 8: h " << hs[k] << " max error " << err[k] << " order " << order << "; rms "
                      << rms[k] << " order " << rms_order);
  }
  REQUIRE(err.back() < 1e-3);
}

TEST_CASE(
    "segments: cells along an unsupported concave segment close at their common dual "
    "vertex and are in horizontal equilibrium",
    "[geometry][segments]") {
  // Square with the top edge replaced by an arc of the circle centred at c = (0.5, 2)
  // (concave from the domain). With w_i = |p_i - c|^2 - R^2 on the arc (segment tuple
  // (a, b) = c) the bisectors of the arc edges meet at c.
  const Point2 c(0.5, 2.0);
  const double R = std::sqrt(0.25 + 1.0);
  Domain dom;
  dom.outer = {{0, 0}, {1, 0}};
  const int arc = 9;
  for (int k = 0; k <= arc; ++k) {
    const double t0 = std::atan2(1.0 - 2.0, 1.0 - 0.5), t1 = std::atan2(1.0 - 2.0, 0.0 - 0.5);
    const double t = t0 + (t1 - t0) * k / arc;
    dom.outer.push_back(c + R * Point2(std::cos(t), std::sin(t)));
  }
  LayoutParams lp;
  lp.layout = Layout::jittered_grid;
  lp.nx = lp.ny = 12;
  lp.boundary_spacing = 0.12;  // > arc chord (0.115): no extra points on the arc
  lp.seed = 4;
  PointSet ps = make_point_set(dom, lp);
  // unsupported: arc points strictly between its ends
  std::vector<int> arc_vertices;
  for (int i = 0; i < ps.size(); ++i) {
    const double rr = (ps.points[i] - c).norm();
    if (std::abs(rr - R) < 1e-9 && ps.points[i].x() > 1e-9 && ps.points[i].x() < 1 - 1e-9) {
      ps.supported[i] = false;
      arc_vertices.push_back(i);
    }
  }
  REQUIRE(arc_vertices.size() == arc - 1);
  // interior weights random, arc (and its supported ends) from the segment tuple
  VertexData<double> w = random_weights(ps.size(), 0.0, 0.002, 9);
  std::vector<int> seg = arc_vertices;
  for (int i = 0; i < ps.size(); ++i)
    if (std::abs((ps.points[i] - c).norm() - R) < 1e-9) seg.push_back(i);
  const double hk = 0.5 * (R * R - c.squaredNorm());
  w = segment_weights(ps.points, w, seg, c.x(), c.y(), hk);
  const auto p = run(ps, w);
  REQUIRE(p.d.segments.size() == 1);
  const SegmentTuple& st = p.d.segments[0];
  REQUIRE(st.a == Approx(c.x()));
  REQUIRE(st.b == Approx(c.y()));
  REQUIRE(st.vertices.size() == arc + 1);
  // all vertices of the segment have equal power distance to (a, b): independent of the code
  const Point2 ck(st.a, st.b);
  const double d0 = (ck - p.t.points[st.vertices[0]]).squaredNorm() - w[st.vertices[0]];
  for (int v : st.vertices)
    REQUIRE((ck - p.t.points[v]).squaredNorm() - w[v] == Approx(d0).epsilon(1e-10));
  // lifted points on the plane z = a x + b y + h
  const auto phi = lifted_heights(p.t.points, w);
  for (int v : st.vertices)
    REQUIRE(phi[v] ==
            Approx(st.a * p.t.points[v].x() + st.b * p.t.points[v].y() + st.h).margin(1e-12));
  for (int v : arc_vertices) {
    // cell closes at c_k: last corner is c_k, and the boundary dual edges end there
    REQUIRE((p.d.cells[v].back() - ck).norm() < 1e-12);
    // horizontal equilibrium through interior and boundary edges
    const Point2 s = star_sum(p.d, p.r, v, p.t.points);
    double mag = 0;
    for (int e : p.d.topology.vertex_edges[v])
      mag += std::abs(p.r[e]);
    REQUIRE(s.norm() <= 1e-10 * mag);
    // Eq. 7 also holds on the closed boundary cell
    REQUIRE(star_sum(p.d, p.r, v, phi) == Approx(2 * p.d.cell_areas[v]).epsilon(1e-8));
    for (int e : p.d.topology.vertex_edges[v])
      REQUIRE(p.r[e] >= -1e-12);
  }
  // Eq. 5 with the outer half-dual edge to c_k agrees with Eq. 4 on the segment's edges
  const auto r5 = hodge_star_cotan(p.d);
  int seg_edges = 0;
  for (int e = 0; e < p.d.topology.num_edges(); ++e)
    if (p.d.edge_segment[e] >= 0) {
      REQUIRE(r5[e] == Approx(p.r[e]).epsilon(1e-9).margin(1e-12));
      ++seg_edges;
    }
  REQUIRE(seg_edges == arc);
  // the hanging edge is solved for with loads and stands above the supports
  const ThrustNetwork net = solve_heights(p.d, p.r, loads_per_cell_area(p.d, 1.0));
  for (int v : arc_vertices)
    REQUIRE(net.vertices[v].z() > 0);
  REQUIRE(net.residual_max < 1e-12);
}

TEST_CASE("boundary conditions: an unsupported convex boundary vertex is an error naming it",
          "[geometry]") {
  PointSet ps = jittered_square(6, 2);
  const int v = ps.loops[0][2];
  ps.supported[v] = false;
  const Triangulation t = regular_triangulation(ps, constant_weights(ps.size(), 0.0));
  REQUIRE_THROWS_WITH(power_dual(t),
                      Contains("boundary vertex " + std::to_string(v)) && Contains("convex"));
}

TEST_CASE("height solve: reactions balance the loads and residual is round-off", "[geometry]") {
  const PointSet ps = jittered_square(12, 3);
  const auto p = run(ps, random_scaled_weights(ps, 1.0 / 11, 0.5, 3));
  const ThrustNetwork net = solve_heights(p.d, p.r, loads_per_cell_area(p.d, 1.0));
  double load = 0, react = 0;
  for (int i = 0; i < ps.size(); ++i)
    load += net.loads[i], react += net.reactions[i];
  REQUIRE(react == Approx(load).epsilon(1e-10));
  REQUIRE(net.residual_max < 1e-12);
  // positive loads: the vault stands above its supports (z = 0)
  for (int i : interior_vertices(p.d))
    REQUIRE(net.vertices[i].z() > 0);
}

TEST_CASE("height solve: a free vertex with no path to a support is an error naming it",
          "[geometry]") {
  const PointSet ps = jittered_square(6, 2);
  const auto p = run(ps, constant_weights(ps.size(), 0.0));
  const int v = interior_vertices(p.d).front();
  EdgeData<double> r = p.r;
  for (int e : p.d.topology.vertex_edges[v])
    r[e] = 0.0;
  REQUIRE_THROWS_WITH(solve_heights(p.d, r, loads_per_cell_area(p.d, 1.0)),
                      Contains("free vertex " + std::to_string(v)) && Contains("no path"));
  r = p.r;
  r[0] = std::nan("");
  REQUIRE_THROWS_WITH(solve_heights(p.d, r, loads_per_cell_area(p.d, 1.0)), Contains("edge 0"));
}

TEST_CASE("height solve: the solver reuses its analysis and matches a fresh solve", "[geometry]") {
  const PointSet ps = jittered_square(10, 5);
  const auto p = run(ps, constant_weights(ps.size(), 0.0));
  VertexData<bool> fixed(ps.size());
  for (int i = 0; i < ps.size(); ++i)
    fixed[i] = ps.supported[i];
  HeightSolver solver(p.d.topology, fixed);
  REQUIRE(solver.same_pattern(p.d.topology, fixed));
  const auto F = loads_per_cell_area(p.d, 1.0);
  const VertexData<double> z0(ps.size(), 0.0);
  for (double scale : {1.0, 2.0}) {
    EdgeData<double> r = p.r;
    for (auto& x : r)
      x *= scale;
    solver.factorize(r);
    const auto z = solver.solve(F, z0);
    const auto net = solve_heights(p.d, r, F);
    for (int i = 0; i < ps.size(); ++i)
      REQUIRE(z[i] == Approx(net.vertices[i].z()).margin(1e-14));
  }
}

TEST_CASE("self-weight: the fixed-point iteration converges to loads t rho A3(z)",
          "[geometry][selfweight]") {
  const PointSet ps = jittered_square(12, 6);
  const auto p = run(ps, constant_weights(ps.size(), 0.0));
  SelfWeightOptions o;
  o.thickness = 0.05;
  o.density = 2.0;
  o.tolerance = 1e-12;
  const ThrustNetwork net = solve_self_weight(p.d, p.r, o);
  REQUIRE(net.iterations > 1);
  REQUIRE(net.iterations < o.max_iterations);
  VertexData<double> z(ps.size());
  for (int i = 0; i < ps.size(); ++i)
    z[i] = net.vertices[i].z();
  const auto A3 = tributary_areas_3d(p.d, z);
  for (int i : interior_vertices(p.d))
    REQUIRE(net.loads[i] == Approx(o.thickness * o.density * A3[i]).epsilon(1e-9));
  REQUIRE(net.residual_max < 1e-12);
}

TEST_CASE(
    "self-weight: on the multigrid path (inexact heights, warm starts) the iteration converges "
    "to the direct path's fixed point",
    "[geometry][selfweight][multigrid]") {
  const PointSet ps = jittered_square(60, 6);
  const auto p = run(ps, stress_potential_weights(ps.points, Expression("x^2 + 5*y^2 + x*y")));
  SelfWeightOptions o;  // default tolerance 1e-10 on the loads
  o.thickness = 0.05;
  o.density = 2.0;
  o.solver.method = SolveMethod::direct;
  const ThrustNetwork a = solve_self_weight(p.d, p.r, o);
  o.solver.method = SolveMethod::multigrid;  // default height_tolerance
  const ThrustNetwork b = solve_self_weight(p.d, p.r, o);
  REQUIRE(b.iterations < o.max_iterations);
  double zmax = 0, diff = 0;
  for (int i = 0; i < ps.size(); ++i) {
    zmax = std::max(zmax, std::abs(a.vertices[i].z()));
    diff = std::max(diff, std::abs(a.vertices[i].z() - b.vertices[i].z()));
  }
  INFO("iterations direct " << a.iterations << " multigrid " << b.iterations);
  REQUIRE(diff <= 1e-8 * zmax);
}

TEST_CASE(
    "segments: an unsupported circular hole has a single cyclic segment tuple and its "
    "vertices are in horizontal equilibrium",
    "[geometry][segments]") {
  const Point2 c(1.5, 1.5);
  const double R = 0.5;
  Domain dom = Domain::rectangle(0, 0, 3, 3);
  std::vector<Point2> hole;
  for (int k = 0; k < 16; ++k)
    hole.push_back(c + R * Point2(std::cos(2 * M_PI * k / 16), std::sin(2 * M_PI * k / 16)));
  dom.holes.push_back(hole);
  LayoutParams lp;
  lp.layout = Layout::jittered_grid;
  lp.nx = lp.ny = 19;
  lp.seed = 2;
  lp.boundary_spacing = 0.2;  // > hole chord (0.195): only the 16 corners on the hole
  PointSet ps = make_point_set(dom, lp);
  REQUIRE(ps.loops[1].size() == 16);
  for (int v : ps.loops[1])
    ps.supported[v] = false;
  // random interior weights; the hole's weights from the tuple (a, b) = centre
  auto w = random_weights(ps.size(), 0.0, 1e-4, 3);
  w = segment_weights(ps.points, w, ps.loops[1], c.x(), c.y(), 0.5 * (R * R - c.squaredNorm()));
  const auto q = run(ps, w);
  REQUIRE(q.d.segments.size() == 1);
  REQUIRE(q.d.segments[0].cyclic);
  REQUIRE(q.d.segments[0].a == Approx(c.x()));
  REQUIRE(q.d.segments[0].b == Approx(c.y()));
  for (int v : ps.loops[1]) {
    const Point2 s = star_sum(q.d, q.r, v, q.t.points);
    double mag = 0;
    for (int e : q.d.topology.vertex_edges[v])
      mag += std::abs(q.r[e]);
    REQUIRE(s.norm() <= 1e-10 * mag);
  }
  const ThrustNetwork net = solve_heights(q.d, q.r, loads_per_cell_area(q.d, 1.0));
  REQUIRE(net.residual_max < 1e-12);
}

TEST_CASE("segments: weights that do not close a segment are an error naming a vertex",
          "[geometry][segments]") {
  const Point2 c(1.5, 1.5);
  Domain dom = Domain::rectangle(0, 0, 3, 3);
  std::vector<Point2> hole;
  for (int k = 0; k < 12; ++k)
    hole.push_back(c + 0.5 * Point2(std::cos(2 * M_PI * k / 12), std::sin(2 * M_PI * k / 12)));
  dom.holes.push_back(hole);
  LayoutParams lp;
  lp.nx = lp.ny = 13;
  lp.boundary_spacing = 0.3;
  PointSet ps = make_point_set(dom, lp);
  for (int v : ps.loops[1])
    ps.supported[v] = false;
  auto w = constant_weights(ps.size(), 0.0);
  w[ps.loops[1][3]] = 0.01;
  const Triangulation t = regular_triangulation(ps, w);
  REQUIRE_THROWS_WITH(power_dual(t), Contains("do not meet") && Contains("vertex"));
}

TEST_CASE("height solve: hidden vertices are excluded from the network", "[geometry]") {
  const PointSet ps = jittered_square(8, 3);
  auto w = constant_weights(ps.size(), 0.0);
  const int victim = interior_vertices(run(ps, w).d).front();
  w[victim] = -1.0;
  const auto p = run(ps, w);
  REQUIRE(p.t.hidden == std::vector<int>{victim});
  const ThrustNetwork net = solve_heights(p.d, p.r, loads_per_cell_area(p.d, 1.0));
  REQUIRE(net.hidden[victim]);
  REQUIRE(net.loads[victim] == 0.0);
  for (const auto& e : net.edges)
    REQUIRE((e[0] != victim && e[1] != victim));
}

TEST_CASE(
    "segments: close_segments makes arbitrary weights satisfy the closing condition, "
    "keeping the supported ends",
    "[geometry][segments]") {
  // square with a concave polyline top (not a circle: c_k must be fitted)
  PointSet ps = square_with_concave_top(0.05);
  std::vector<int> top;
  for (int i = 0; i < ps.size(); ++i)
    if (ps.points[i].y() > 0.6 && ps.points[i].x() > 1e-9 && ps.points[i].x() < 1 - 1e-9 &&
        ps.boundary_flags()[i]) {
      ps.supported[i] = false;
      top.push_back(i);
    }
  REQUIRE(top.size() == 7);
  const auto w0 = random_weights(ps.size(), 0.0, 0.003, 11);
  const Triangulation t0 = regular_triangulation(ps, w0);
  REQUIRE_THROWS_WITH(power_dual(t0), Contains("do not meet"));
  const auto w = close_segments(ps, w0);
  for (int i = 0; i < ps.size(); ++i)
    if (ps.supported[i]) REQUIRE(w[i] == w0[i]);  // only unsupported weights move
  const auto p = run(ps, w);
  REQUIRE(p.d.segments.size() == 1);
  for (int v : top) {
    const Point2 s = star_sum(p.d, p.r, v, p.t.points);
    double mag = 0;
    for (int e : p.d.topology.vertex_edges[v])
      mag += std::abs(p.r[e]);
    REQUIRE(s.norm() <= 1e-10 * mag);
  }
}

TEST_CASE("height solve: multigrid CG agrees with the direct LDLT solve", "[geometry][multigrid]") {
  const PointSet ps = jittered_square(90, 7);  // ~8000 vertices, several AMG levels
  const auto w = stress_potential_weights(ps.points, Expression("x^2 + 5*y^2 + x*y"));
  const auto p = run(ps, w);
  const auto F = loads_per_cell_area(p.d, 1.0);
  HeightSolverOptions direct, amg;
  direct.method = SolveMethod::direct;
  amg.method = SolveMethod::multigrid;
  amg.tolerance = 1e-12;
  amg.height_tolerance = 0;  // residual test only: the tight solve
  const ThrustNetwork a = solve_heights(p.d, p.r, F, direct);
  const ThrustNetwork b = solve_heights(p.d, p.r, F, amg);
  double zmax = 0, diff = 0;
  for (int i = 0; i < ps.size(); ++i) {
    zmax = std::max(zmax, std::abs(a.vertices[i].z()));
    diff = std::max(diff, std::abs(a.vertices[i].z() - b.vertices[i].z()));
  }
  REQUIRE(diff <= 1e-9 * zmax);
  VertexData<bool> fixed(ps.supported.begin(), ps.supported.end());
  HeightSolver solver(p.d.topology, fixed, amg);
  REQUIRE(solver.method() == SolveMethod::multigrid);
  solver.factorize(p.r);
  solver.solve(F, VertexData<double>(ps.size(), 0.0));
  const int cold = solver.last_iterations();
  REQUIRE(cold > 0);
  REQUIRE(cold < 40);  // mesh-independent convergence of the V-cycle
  solver.solve(F, VertexData<double>(ps.size(), 0.0));  // warm start from the solution
  REQUIRE(solver.last_iterations() < cold);
}

TEST_CASE(
    "height solve: the multigrid height-error stop gives heights within height_tolerance of "
    "LDLT",
    "[geometry][multigrid]") {
  // Two meshes and loads, three tolerances: the stopping rule (estimated max-norm error of
  // the CG iterate) must bound the true error against the direct solve, and stop earlier
  // than the residual test would.
  for (int side : {60, 110}) {
    const PointSet ps = jittered_square(side, 3);
    const auto w = stress_potential_weights(ps.points, Expression("x^2 + 5*y^2 + x*y"));
    const auto p = run(ps, w);
    for (int load = 0; load < 2; ++load) {
      VertexData<double> F = loads_per_cell_area(p.d, 1.0);
      if (load == 1)  // a rough load: a point load and a sign-changing field
        for (int i = 0; i < ps.size(); ++i)
          if (!ps.supported[i])
            F[i] *= 1.0 + std::sin(17 * ps.points[i].x()) + (i == ps.size() / 2 ? 1e3 : 0.0);
      HeightSolverOptions direct;
      direct.method = SolveMethod::direct;
      const ThrustNetwork a = solve_heights(p.d, p.r, F, direct);
      double zmax = 0;
      for (const auto& v : a.vertices)
        zmax = std::max(zmax, std::abs(v.z()));
      int previous = 0;
      for (double tol : {1e-6, 1e-9, 1e-11}) {
        HeightSolverOptions amg;
        amg.method = SolveMethod::multigrid;
        amg.tolerance = 1e-14;  // never the reason to stop
        amg.height_tolerance = tol;
        VertexData<bool> fixed(ps.supported.begin(), ps.supported.end());
        HeightSolver solver(p.d.topology, fixed, amg);
        solver.factorize(p.r);
        const auto z = solver.solve(F, VertexData<double>(ps.size(), 0.0));
        double err = 0;
        for (int i = 0; i < ps.size(); ++i)
          err = std::max(err, std::abs(z[i] - a.vertices[i].z()));
        INFO("side " << side << " load " << load << " tol " << tol << " error " << err / zmax
                     << " iterations " << solver.last_iterations());
        REQUIRE(err <= tol * zmax);
        REQUIRE(solver.last_iterations() >= previous);
        previous = solver.last_iterations();
      }
    }
  }
}

TEST_CASE(
    "height solve: multigrid with several smoother blocks agrees with LDLT and gives the same "
    "bytes on one thread and on all",
    "[geometry][multigrid]") {
  // 45,000 unknowns: three blocks of the hybrid Gauss-Seidel smoother (16,384 rows each),
  // so the Jacobi coupling between blocks and the parallel kernels are exercised
  const PointSet ps = jittered_square(213, 5);
  const auto p = run(ps, stress_potential_weights(ps.points, Expression("x^2 + 5*y^2 + x*y")));
  const auto F = loads_per_cell_area(p.d, 1.0);
  HeightSolverOptions direct, amg;
  direct.method = SolveMethod::direct;
  amg.method = SolveMethod::multigrid;
  amg.tolerance = 1e-12;
  amg.height_tolerance = 0;
  const ThrustNetwork a = solve_heights(p.d, p.r, F, direct);
  const ThrustNetwork b = solve_heights(p.d, p.r, F, amg);
  ThrustNetwork c;
  tbb::task_arena one_thread(1);
  one_thread.execute([&] { c = solve_heights(p.d, p.r, F, amg); });
  double zmax = 0, diff = 0;
  bool identical = true;
  for (int i = 0; i < ps.size(); ++i) {
    zmax = std::max(zmax, std::abs(a.vertices[i].z()));
    diff = std::max(diff, std::abs(a.vertices[i].z() - b.vertices[i].z()));
    identical = identical && b.vertices[i].z() == c.vertices[i].z();
  }
  INFO("unknowns " << ps.size() << " CG iterations " << b.cg_iterations);
  REQUIRE(diff <= 1e-9 * zmax);
  REQUIRE(b.cg_iterations < 40);  // the block-Jacobi coupling keeps the V-cycle effective
  REQUIRE(b.cg_iterations == c.cg_iterations);
  REQUIRE(identical);
}

TEST_CASE("height solve: multigrid refactorization on a kept pattern matches a fresh solver",
          "[geometry][multigrid]") {
  const PointSet ps = jittered_square(50, 11);
  const auto p = run(ps, stress_potential_weights(ps.points, Expression("x^2 + 5*y^2 + x*y")));
  const auto F = loads_per_cell_area(p.d, 1.0);
  HeightSolverOptions amg;
  amg.method = SolveMethod::multigrid;
  VertexData<bool> fixed(ps.supported.begin(), ps.supported.end());
  HeightSolver kept(p.d.topology, fixed, amg);
  kept.factorize(p.r);
  kept.solve(F, VertexData<double>(ps.size(), 0.0));
  EdgeData<double> r2 = p.r;
  for (std::size_t e = 0; e < r2.size(); ++e)
    r2[e] *= 1.0 + 0.5 * std::cos(static_cast<double>(e));
  kept.factorize(r2);  // the matrix comes back from the AMG, values refilled
  const auto z_kept = kept.solve(F, VertexData<double>(ps.size(), 0.0));
  HeightSolverOptions direct;
  direct.method = SolveMethod::direct;
  HeightSolver fresh(p.d.topology, fixed, direct);
  fresh.factorize(r2);
  const auto z_ref = fresh.solve(F, VertexData<double>(ps.size(), 0.0));
  double zmax = 0, err = 0;
  for (int i = 0; i < ps.size(); ++i) {
    zmax = std::max(zmax, std::abs(z_ref[i]));
    err = std::max(err, std::abs(z_kept[i] - z_ref[i]));
  }
  REQUIRE(err <= amg.height_tolerance * zmax);
}

TEST_CASE("loads: pressure loads with f = 1 sum to the domain area, cell areas tile it",
          "[geometry]") {
  const PointSet ps = make_point_set(l_shape(), LayoutParams{});
  const auto p = run(ps, constant_weights(ps.size(), 0.0));
  const auto F = loads_pressure(p.d, VertexData<double>(ps.size(), 1.0));
  double sum = 0;
  for (double f : F)
    sum += f;
  REQUIRE(sum == Approx(3.0).epsilon(1e-12));  // L-shape area
}

TEST_CASE("force density summary: min, max, mean, median, negatives and histogram", "[geometry]") {
  const ForceDensitySummary s = summarize({-1.0, 0.0, 1.0, 2.0, 8.0}, 3);
  REQUIRE(s.min == -1.0);
  REQUIRE(s.max == 8.0);
  REQUIRE(s.mean == Approx(2.0));
  REQUIRE(s.median == 1.0);
  REQUIRE(s.negative == 1);
  REQUIRE(s.count == 5);
  REQUIRE(s.histogram == std::vector<int>{3, 1, 1});
  const ForceDensitySummary t = summarize({5.0, 1.0, 3.0, 9.0}, 2, {true, true, false, true});
  REQUIRE(t.count == 3);
  REQUIRE(t.median == 5.0);
}
