// Target rise / target height (one factor lambda on all force densities, issue 13 §2) and the
// self-weight fixed point (Anderson-accelerated, "too weak" diagnosis, issue 13 §1). The
// truths: z = z_h + u / lambda exactly (the height system is linear in r), and the plain
// solvers run independently with the force densities scaled by the reported lambda.
#include <catch2/catch.hpp>
#include <cmath>

#include "fixtures.hpp"
#include "geometry/equilibrium/height_solve.hpp"
#include "geometry/equilibrium/network_metrics.hpp"
#include "geometry/input/expression.hpp"
#include "geometry/loads/load_model.hpp"

using namespace vaultgraph::geometry;
using namespace fixtures;
using Catch::Matchers::Contains;

namespace {
struct Setup {
  PowerDiagram d;
  EdgeData<double> r;
};
Setup setup(const PointSet& ps, const VertexData<double>& w) {
  Setup s{power_dual(regular_triangulation(ps, w)), {}};
  s.r = hodge_star(s.d);
  return s;
}
EdgeData<double> scaled(EdgeData<double> r, double lambda) {
  for (double& x : r)
    x *= lambda;
  return r;
}
HeightTarget rise(double T) {
  HeightTarget t;
  t.kind = HeightTarget::Kind::rise;
  t.value = T;
  return t;
}
ThrustNetwork targeted(const Setup& s, const HeightLoads& loads, bool constant,
                       const HeightTarget& t) {
  HeightSolver solver(s.d.topology, fixed_vertices(s.d));
  solver.factorize(s.r);
  return solve_loaded(s.d, s.r, loads, constant, t, {}, solver);
}
HeightLoads selfWeight(const PowerDiagram& d, double tr) {
  return [&d, tr](const VertexData<double>& z) {
    VertexData<double> F = tributary_areas_3d(d, z);
    for (double& f : F)
      f *= tr;
    return F;
  };
}
// the network's loads are t rho A3(z) of its own heights (interior vertices); returns z
VertexData<double> require_self_weight_loads(const PowerDiagram& d, const ThrustNetwork& net,
                                             double tr) {
  VertexData<double> z(net.vertices.size());
  for (std::size_t i = 0; i < z.size(); ++i)
    z[i] = net.vertices[i].z();
  const VertexData<double> A3 = tributary_areas_3d(d, z);
  for (int i : interior_vertices(d))
    REQUIRE(net.loads[i] == Approx(tr * A3[i]).epsilon(1e-8));
  return z;
}
// the fixed-point options with self-weight's exact derivative (Newton where Anderson is slow)
LoadFixedPointOptions with_derivative(const PowerDiagram& d, double tr) {
  LoadFixedPointOptions fp;
  fp.loads_jacobian = [&d, tr](const VertexData<double>& z) {
    return [&d, tr, z](const VertexData<double>& dz) {
      VertexData<double> dF =
          surface_tributary_areas_derivative(d.triangulation.points, d.topology.faces, z, dz);
      for (double& f : dF)
        f *= tr;
      return dF;
    };
  };
  return fp;
}
// L-shaped plan 10 m, Phi = (x^2 + y^2)/2 (1 kN/m per unit force-diagram length); with
// t = 0.12 m, rho = 20 kN/m^3 no heights carry it below Phi x 1.518
Setup l_plan() {
  LayoutParams lp;
  lp.layout = Layout::jittered_grid;
  lp.nx = lp.ny = 15;
  lp.seed = 3;
  Domain dom;
  dom.outer = {{0, 0}, {10, 0}, {10, 5}, {5, 5}, {5, 10}, {0, 10}};
  const PointSet ps = make_point_set(dom, lp);
  return setup(ps, constant_weights(ps.size(), 0.0));
}
// max over the interior vertices of |(L z)_i - F_i|, (L z)_i = sum_j r_ij (z_i - z_j) (paper
// Eq. 2), from the edges (independent of the solver)
double equilibrium_residual(const PowerDiagram& d, const EdgeData<double>& r,
                            const VertexData<double>& z, const VertexData<double>& F) {
  VertexData<double> Lz(z.size(), 0.0);
  for (int e = 0; e < d.topology.num_edges(); ++e) {
    const auto [i, j] = d.topology.edges[e];
    Lz[i] += r[e] * (z[i] - z[j]);
    Lz[j] += r[e] * (z[j] - z[i]);
  }
  double worst = 0;
  for (int i : interior_vertices(d))
    worst = std::max(worst, std::abs(Lz[i] - F[i]));
  return worst;
}
}  // namespace

TEST_CASE("target rise: fixed loads reach the rise exactly with lambda = plain rise / target",
          "[geometry][target]") {
  const PointSet ps = jittered_square(14, 2, 10.0);  // 10 m square
  const Setup s = setup(ps, random_scaled_weights(ps, 10.0 / 13, 0.3, 2));
  const VertexData<double> F = loads_pressure(s.d, VertexData<double>(ps.size(), 5.0));
  const double plain = network_metrics(solve_heights(s.d, s.r, F)).rise;
  for (double T : {0.5, 2.5, 4.0}) {
    const ThrustNetwork net = targeted(
        s, [&](const VertexData<double>&) { return F; }, true, rise(T));
    INFO("target " << T);
    REQUIRE(std::abs(network_metrics(net).rise - T) <= 1e-9 * T);
    // supports all at z = 0: z = u / lambda, so lambda = plain rise / T
    REQUIRE(net.lambda == Approx(plain / T).epsilon(1e-12));
    // the independent solve with the scaled force densities gives the same vault
    const ThrustNetwork check = solve_heights(s.d, scaled(s.r, net.lambda), F);
    for (int i = 0; i < ps.size(); ++i)
      REQUIRE(std::abs(check.vertices[i].z() - net.vertices[i].z()) <= 1e-12 * T);
    REQUIRE(net.force_densities[5] == Approx(net.lambda * s.r[5]).epsilon(1e-15));
    REQUIRE(net.residual_max < 1e-10);
  }
}

TEST_CASE("target rise: supports at different heights and a target height at a vertex",
          "[geometry][target]") {
  PointSet ps = jittered_square(12, 4, 8.0);
  for (int i = 0; i < ps.size(); ++i)
    if (ps.supported[i]) ps.support_z[i] = 0.1 * ps.points[i].x();  // 0 .. 0.8 m
  const Setup s = setup(ps, constant_weights(ps.size(), 0.0));
  const VertexData<double> F = loads_pressure(s.d, VertexData<double>(ps.size(), 3.0));
  const HeightLoads fixedF = [&](const VertexData<double>&) { return F; };
  const ThrustNetwork a = targeted(s, fixedF, true, rise(2.0));
  REQUIRE(std::abs(network_metrics(a).rise - 2.0) <= 2e-9);
  const int v = interior_vertices(s.d)[7];
  HeightTarget t;
  t.kind = HeightTarget::Kind::vertex_height;
  t.vertex = v;
  t.value = 1.7;
  const ThrustNetwork b = targeted(s, fixedF, true, t);
  REQUIRE(std::abs(b.vertices[v].z() - 1.7) <= 1.7e-9);
  // independent: the plain solve at b's lambda puts v at 1.7
  REQUIRE(solve_heights(s.d, scaled(s.r, b.lambda), F).vertices[v].z() ==
          Approx(1.7).epsilon(1e-12));
  SECTION("unreachable targets are errors saying why") {
    REQUIRE_THROWS_WITH(targeted(s, fixedF, true, rise(0.5)),
                        Contains("unreachable") && Contains("supports alone span a rise of 0.8"));
    t.value = -1;
    REQUIRE_THROWS_WITH(targeted(s, fixedF, true, t), Contains("unreachable"));
    int support = 0;
    while (!ps.supported[support])
      ++support;
    t.vertex = support;
    REQUIRE_THROWS_WITH(targeted(s, fixedF, true, t), Contains("is a support"));
    const VertexData<double> none(ps.size(), 0.0);
    REQUIRE_THROWS_WITH(targeted(
                            s, [&](const VertexData<double>&) { return none; }, true, rise(2.0)),
                        Contains("no free vertex carries load"));
  }
}

TEST_CASE("target rise with self-weight: rise exact, loads the self-weight of that surface",
          "[geometry][target][selfweight]") {
  const PointSet ps = jittered_square(16, 5, 6.0);
  const Setup s = setup(ps, stress_potential_weights(ps.points, Expression("(x^2 + 2*y^2)/2")));
  const double tr = 0.12 * 20;  // t = 0.12 m, rho = 20 kN/m^3
  for (double T : {0.6, 1.5, 3.0}) {
    const ThrustNetwork net = targeted(s, selfWeight(s.d, tr), false, rise(T));
    INFO("target " << T << ": lambda " << net.lambda << ", " << net.iterations << " iterations");
    REQUIRE(std::abs(network_metrics(net).rise - T) <= 1e-9 * T);
    REQUIRE(net.iterations <= 20);
    const VertexData<double> z = require_self_weight_loads(s.d, net, tr);
    // independent: the plain self-weight fixed point with r scaled by lambda is this vault
    SelfWeightOptions o;
    o.thickness = 0.12;
    o.density = 20;
    o.tolerance = 1e-12;
    const ThrustNetwork plain = solve_self_weight(s.d, scaled(s.r, net.lambda), o);
    for (int i = 0; i < ps.size(); ++i)
      REQUIRE(std::abs(plain.vertices[i].z() - z[i]) <= 1e-7 * T);
  }
}

TEST_CASE(
    "target rise with self-weight on the multigrid path: the inexact early solves end on the "
    "direct solver's vault",
    "[geometry][target][selfweight][multigrid]") {
  // 90 x 90 points (8,100 unknowns: a multigrid hierarchy of several levels). The early steps'
  // CG solves stop at forcing x the last load change (LoadFixedPointOptions::forcing); the
  // truth is the same fixed point solved by the direct factorization (exact solves)
  const PointSet ps = jittered_square(90, 7, 10.0);
  const Setup s = setup(ps, stress_potential_weights(ps.points, Expression("(x^2 + y^2)/2")));
  const double tr = 0.1 * 20, T = 2.0;
  HeightSolverOptions mg;
  mg.method = SolveMethod::multigrid;
  HeightSolver iterative(s.d.topology, fixed_vertices(s.d), mg);
  iterative.factorize(s.r);
  REQUIRE(iterative.method() == SolveMethod::multigrid);
  HeightSolverOptions ldlt;
  ldlt.method = SolveMethod::direct;
  HeightSolver direct(s.d.topology, fixed_vertices(s.d), ldlt);
  direct.factorize(s.r);
  const ThrustNetwork a =
      solve_loaded(s.d, s.r, selfWeight(s.d, tr), false, rise(T), {}, iterative);
  const ThrustNetwork b = solve_loaded(s.d, s.r, selfWeight(s.d, tr), false, rise(T), {}, direct);
  INFO("lambda " << a.lambda << " (direct " << b.lambda << "), " << a.iterations << " iterations");
  REQUIRE(std::abs(network_metrics(a).rise - T) <= 1e-9 * T);
  REQUIRE(a.iterations <= 20);
  REQUIRE(a.lambda == Approx(b.lambda).epsilon(1e-8));
  double worst = 0;
  for (int i = 0; i < ps.size(); ++i)
    worst = std::max(worst, std::abs(a.vertices[i].z() - b.vertices[i].z()));
  INFO("max |z_multigrid - z_direct| = " << worst);
  REQUIRE(worst <= 1e-8 * T);
  require_self_weight_loads(s.d, a, tr);
}

TEST_CASE("self-weight: Anderson acceleration converges within 20 iterations on a steep vault",
          "[geometry][selfweight]") {
  const PointSet ps = jittered_square(20, 8, 4.0);
  const Setup s = setup(ps, stress_potential_weights(ps.points, Expression("2*(x^2 + y^2)")));
  SelfWeightOptions o;
  o.thickness = 0.2;
  o.density = 20;
  const ThrustNetwork net = solve_self_weight(s.d, s.r, o);
  const NetworkMetrics m = network_metrics(net);
  INFO("rise " << m.rise << " m, " << net.iterations << " iterations");
  REQUIRE(m.rise > 0.25 * m.span);  // strongly curved
  REQUIRE(net.iterations <= 20);
  require_self_weight_loads(s.d, net, 4.0);
}

TEST_CASE("self-weight: a force diagram too weak for the load says by how much to scale it",
          "[geometry][selfweight]") {
  const Setup s = l_plan();  // t = 0.12 m, rho = 20 kN/m^3: no heights carry it
  SelfWeightOptions o;
  o.thickness = 0.12;
  o.density = 20;
  std::string message;
  try {
    solve_self_weight(s.d, s.r, o);
  } catch (const GeometryError& e) {
    message = e.what();
  }
  INFO(message);
  REQUIRE_THAT(message, Contains("too weak") && Contains("Scale the force densities"));
  const auto at = message.find("by more than ");
  REQUIRE(at != std::string::npos);
  const double factor = std::stod(message.substr(at + 13));
  REQUIRE(factor > 1);
  // the factor is a real threshold: 1.5 times it carries the load (rise/span 0.75) within 20
  // iterations, 0.8 times it still does not. (Closer to the threshold the vault is taller
  // and the iteration slower: 1.2 times gives rise/span 1.5 in 25 iterations.)
  const ThrustNetwork net = solve_self_weight(s.d, scaled(s.r, 1.5 * factor), o);
  REQUIRE(net.iterations <= 20);
  REQUIRE(network_metrics(net).rise < 10);
  REQUIRE_THROWS_WITH(solve_self_weight(s.d, scaled(s.r, 0.8 * factor), o), Contains("too weak"));
}

TEST_CASE(
    "self-weight near the threshold: Newton converges within 20 iterations to the fixed point "
    "of the plain iteration",
    "[geometry][selfweight][newton]") {
  // the L-shape (threshold 1.518 x Phi): the contraction of the fixed-point map tends to 1 at
  // the fold, where Anderson alone took 22 (k = 2) .. 40 (k = 1.52) iterations. The truths: the
  // equilibrium residual L z - F(z) from the edges, and the Anderson iteration alone (no
  // loads derivative) with a budget of 1000 iterations
  const Setup s = l_plan();
  SelfWeightOptions o;
  o.thickness = 0.12;
  o.density = 20;
  const double tr = o.thickness * o.density;
  for (double k : {1.52, 1.6, 1.8, 2.0, 3.0, 4.0}) {
    const EdgeData<double> r = scaled(s.r, k);
    const ThrustNetwork net = solve_self_weight(s.d, r, o);
    const VertexData<double> z = require_self_weight_loads(s.d, net, tr);
    const VertexData<double> F = selfWeight(s.d, tr)(z);
    double largest = 0;
    for (double f : F)
      largest = std::max(largest, std::abs(f));
    HeightSolver solver(s.d.topology, fixed_vertices(s.d));
    solver.factorize(r);
    LoadFixedPointOptions plain;
    plain.max_iterations = 1000;
    const ThrustNetwork slow = solve_loaded(s.d, r, selfWeight(s.d, tr), false, {}, plain, solver);
    double apart = 0;
    for (std::size_t i = 0; i < z.size(); ++i)
      apart = std::max(apart, std::abs(slow.vertices[i].z() - z[i]));
    // the same solve through solve_load_fixed_point, for its counts of steps and solves
    const auto solve = [&](const VertexData<double>& b, const VertexData<double>& zf,
                           double accuracy) { return solver.solve(b, zf, accuracy); };
    const LoadFixedPointResult counts =
        solve_load_fixed_point(solve, selfWeight(s.d, tr), s.d.triangulation.support_z,
                               fixed_vertices(s.d), false, {}, with_derivative(s.d, tr));
    REQUIRE(counts.iterations == net.iterations);
    INFO("k " << k << ": " << net.iterations << " iterations (" << counts.newton_steps
              << " Newton, " << counts.solves << " solves; Anderson alone " << slow.iterations
              << "), rise " << network_metrics(net).rise << " m, max |z - z_plain| " << apart);
    REQUIRE(net.iterations <= 20);
    REQUIRE(equilibrium_residual(s.d, r, z, F) <= 1e-10 * largest);
    REQUIRE(apart <= 1e-8 * network_metrics(net).rise);
  }
}

TEST_CASE("self-weight near the threshold with a target rise: Newton on z and mu",
          "[geometry][selfweight][newton][target]") {
  // a target rise of 1.2 x span on the L-shape needs lambda close to the threshold; the truth:
  // the plain solve with Phi scaled by the reported lambda gives the same vault
  const Setup s = l_plan();
  const double tr = 0.12 * 20, T = 12.0;
  HeightSolver solver(s.d.topology, fixed_vertices(s.d));
  solver.factorize(s.r);
  const LoadFixedPointOptions fp = with_derivative(s.d, tr);
  const ThrustNetwork net = solve_loaded(s.d, s.r, selfWeight(s.d, tr), false, rise(T), fp, solver);
  INFO("lambda " << net.lambda << ", " << net.iterations << " iterations");
  REQUIRE(net.iterations <= 20);
  REQUIRE(std::abs(network_metrics(net).rise - T) <= 1e-9 * T);
  const VertexData<double> z = require_self_weight_loads(s.d, net, tr);
  const VertexData<double> F = selfWeight(s.d, tr)(z);
  REQUIRE(equilibrium_residual(s.d, scaled(s.r, net.lambda), z, F) <=
          1e-10 * *std::max_element(F.begin(), F.end()));
}

TEST_CASE(
    "self-weight near the threshold: Newton's inexact GMRES (Eisenstat-Walker) takes fewer "
    "height solves than a fixed 1e-6 and reaches the same fixed point",
    "[geometry][selfweight][newton]") {
  // the truth for the fixed point: the same iteration with every Newton system solved to a
  // relative residual of 1e-6 (newton_forcing_max = 1e-6, the forcing of earlier versions)
  const Setup s = l_plan();
  const double tr = 0.12 * 20;
  int fewer = 0;
  for (double k : {1.6, 1.8, 2.0}) {
    const EdgeData<double> r = scaled(s.r, k);
    HeightSolver solver(s.d.topology, fixed_vertices(s.d));
    solver.factorize(r);
    const auto solve = [&](const VertexData<double>& b, const VertexData<double>& zf,
                           double accuracy) { return solver.solve(b, zf, accuracy); };
    LoadFixedPointOptions exact = with_derivative(s.d, tr);
    exact.newton_forcing_max = exact.newton_gmres_tolerance;
    const LoadFixedPointOptions inexact = with_derivative(s.d, tr);
    const auto run = [&](const LoadFixedPointOptions& o) {
      return solve_load_fixed_point(solve, selfWeight(s.d, tr), s.d.triangulation.support_z,
                                    fixed_vertices(s.d), false, {}, o);
    };
    const LoadFixedPointResult a = run(exact), b = run(inexact);
    double apart = 0, top = 0;
    for (std::size_t i = 0; i < a.z.size(); ++i)
      apart = std::max(apart, std::abs(a.z[i] - b.z[i])), top = std::max(top, std::abs(a.z[i]));
    INFO("k " << k << ": solves " << b.solves << " (fixed 1e-6: " << a.solves << "), Newton "
              << b.newton_steps << " (" << a.newton_steps << "), max |dz| " << apart);
    REQUIRE(b.newton_steps > 0);
    REQUIRE(b.solves <= a.solves);
    fewer += b.solves < a.solves;
    REQUIRE(apart <= 1e-8 * top);
  }
  REQUIRE(fewer >= 2);
}

namespace {

/// graphs/dome.json's plan and force diagram at n x n points (Phi = (x^2 + y^2)/2 on [-1, 1]^2).
Setup dome(int n) {
  LayoutParams lp;
  lp.layout = Layout::jittered_grid;
  lp.nx = lp.ny = n;
  lp.seed = 3;
  lp.jitter = 0.25;
  const PointSet ps = make_point_set(Domain::rectangle(-1, -1, 1, 1), lp);
  return setup(ps, stress_potential_weights(ps.points, Expression("(x^2 + y^2)/2")));
}

}  // namespace

TEST_CASE("self-weight on a dome Anderson carries well: the switch to Newton does not cost solves",
          "[geometry][selfweight][newton]") {
  // graphs/dome.json's vault (Phi = (x^2 + y^2)/2 on [-1, 1]^2, t = 0.1 m) at 40 x 40 points,
  // densities 20 x 1.1 ... 1.9 (the studio's ld.density moves). The truth: Anderson alone (no
  // loads derivative) on the same system; with the derivative at hand the iteration may only
  // switch to Newton where that is no dearer (one step's contraction there oscillates from 0.05
  // to 0.6 while Anderson converges in ~10-15 steps)
  const Setup s = dome(40);
  HeightSolver solver(s.d.topology, fixed_vertices(s.d));
  solver.factorize(s.r);
  const auto solve = [&](const VertexData<double>& b, const VertexData<double>& zf,
                         double accuracy) { return solver.solve(b, zf, accuracy); };
  for (int k = 1; k <= 9; ++k) {
    const double tr = 0.1 * 20 * (1 + 0.1 * k);
    const auto run = [&](const LoadFixedPointOptions& o) {
      return solve_load_fixed_point(solve, selfWeight(s.d, tr), s.d.triangulation.support_z,
                                    fixed_vertices(s.d), false, {}, o);
    };
    const LoadFixedPointResult anderson = run({}), both = run(with_derivative(s.d, tr));
    INFO("density x " << 1 + 0.1 * k << ": " << both.solves << " solves (" << both.newton_steps
                      << " Newton), Anderson alone " << anderson.solves);
    REQUIRE(both.solves <= anderson.solves);
  }
}

TEST_CASE("self-weight: Anderson mixes the loads, one load evaluation per step",
          "[geometry][selfweight][target]") {
  // the dome of the test above at 30 x 30 points, with and without a target rise: the loads
  // F(z) (the 3D tributary areas) are evaluated once at the start and once per step (the
  // heights of the mixed loads), where mixing heights needed two per step; the answer is the
  // fixed point all the same (loads = self-weight of the returned surface to the tolerance)
  const Setup s = dome(30);
  HeightSolver solver(s.d.topology, fixed_vertices(s.d));
  solver.factorize(s.r);
  const auto solve = [&](const VertexData<double>& b, const VertexData<double>& zf,
                         double accuracy) { return solver.solve(b, zf, accuracy); };
  const double tr = 0.1 * 20;
  for (const HeightTarget& t : {HeightTarget{}, rise(0.8)}) {
    int calls = 0;
    const HeightLoads weight = selfWeight(s.d, tr);
    const HeightLoads counted = [&](const VertexData<double>& z) {
      ++calls;
      return weight(z);
    };
    const LoadFixedPointResult x = solve_load_fixed_point(
        solve, counted, s.d.triangulation.support_z, fixed_vertices(s.d), false, t, {});
    INFO("target " << int(t.kind) << ": " << x.iterations << " iterations, " << calls
                   << " load evaluations");
    REQUIRE(x.iterations > 3);
    REQUIRE(x.newton_steps == 0);
    REQUIRE(calls == x.iterations + 1);
    const VertexData<double> F = weight(x.z);
    double change = 0, largest = 0;
    for (std::size_t i = 0; i < F.size(); ++i)
      change = std::max(change, std::abs(F[i] - x.F[i])), largest = std::max(largest, F[i]);
    REQUIRE(change <= 1e-10 * largest);
    if (t.kind == HeightTarget::Kind::rise) {
      double top = 0;
      for (double z : x.z)
        top = std::max(top, z);
      REQUIRE(std::abs(top - 0.8) <= 1e-9 * 0.8);
    }
  }
}
