// Target-rise benchmark (issue 13 §2): HeightSolve with self-weight and a target rise (lambda
// and z solved together, load_fixed_point.hpp) against one plain HeightSolve of fixed loads on
// the same network. n jittered-grid points on a 10 m square, Phi = (x^2 + y^2)/2, boundary
// supported at z = 0; self-weight 0.1 m at 20 kN/m^3, target rise 2 m. Each timing is the
// solver set-up (symbolic analysis or AMG hierarchy) + factorization + solve(s), best of
// `repeats` runs. Target of the issue: target rise <= 3x plain. "exact" is the same target
// solve with every step's solve exact (LoadFixedPointOptions::forcing = 0), for comparison.
// Usage: bench_loads [--repeats R] [n ...]   (default n: 10000 100000)
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "geometry/equilibrium/height_solve.hpp"
#include "geometry/equilibrium/hodge_star.hpp"
#include "geometry/equilibrium/network_metrics.hpp"
#include "geometry/equilibrium/power_diagram.hpp"
#include "geometry/input/expression.hpp"
#include "geometry/input/point_set.hpp"
#include "geometry/input/weights.hpp"
#include "geometry/loads/load_model.hpp"
#include "geometry/triangulation/triangulation.hpp"
#include "vaultgraph/engine/process_memory.hpp"

using namespace vaultgraph::geometry;
using Clock = std::chrono::steady_clock;

static double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

int main(int argc, char** argv) {
  std::vector<long> sizes;
  int repeats = 3;
  for (int a = 1; a < argc; ++a) {
    if (std::string(argv[a]) == "--repeats" && a + 1 < argc)
      repeats = std::atoi(argv[++a]);
    else
      sizes.push_back(std::atol(argv[a]));
  }
  if (sizes.empty()) sizes = {10000, 100000};
  vaultgraph::configureProcessMemory();
  std::printf("%8s %9s | %9s %9s %6s | %10s %6s %9s | %9s %6s %5s\n", "n", "solver", "plain s",
              "target s", "ratio", "iterations", "lambda", "rise m", "exact s", "ratio", "its");
  for (long n : sizes) {
    const int side = static_cast<int>(std::lround(std::sqrt(static_cast<double>(n))));
    LayoutParams lp;
    lp.layout = Layout::jittered_grid;
    lp.nx = lp.ny = side;
    lp.seed = 1;
    const PointSet ps = make_point_set(Domain::rectangle(0, 0, 10, 10), lp);
    const PowerDiagram d = power_dual(regular_triangulation(
        ps, stress_potential_weights(ps.points, Expression("(x^2 + y^2)/2"))));
    const EdgeData<double> r = hodge_star(d);
    const VertexData<double> F = loads_pressure(d, VertexData<double>(ps.size(), 2.0));
    const HeightLoads selfWeight = [&d](const VertexData<double>& z) {
      VertexData<double> A = tributary_areas_3d(d, z);
      for (double& a : A)
        a *= 0.1 * 20;
      return A;
    };
    // with the loads' derivative, as HeightSolve passes it (Newton where Anderson is slow)
    LoadFixedPointOptions newton;
    newton.loads_jacobian = [&d](const VertexData<double>& z) {
      auto area =
          std::make_shared<const SurfaceAreaJacobian>(d.triangulation.points, d.topology.faces, z);
      return [area](const VertexData<double>& dz) {
        VertexData<double> dA = area->apply(dz);
        for (double& a : dA)
          a *= 0.1 * 20;
        return dA;
      };
    };
    HeightTarget target;
    target.kind = HeightTarget::Kind::rise;
    target.value = 2.0;
    double plain = 1e300, targeted = 1e300, exact = 1e300, lambda = 0, rise = 0;
    int iterations = 0, exact_iterations = 0;
    SolveMethod method = SolveMethod::automatic;
    for (int k = 0; k < repeats; ++k) {
      auto t = Clock::now();
      {
        HeightSolver solver(d.topology, fixed_vertices(d));
        solver.factorize(r);
        const ThrustNetwork net = solve_heights(d, r, F, solver);
        method = solver.method();
      }
      plain = std::min(plain, since(t));
      t = Clock::now();
      {
        HeightSolver solver(d.topology, fixed_vertices(d));
        solver.factorize(r);
        const ThrustNetwork net = solve_loaded(d, r, selfWeight, false, target, newton, solver);
        targeted = std::min(targeted, since(t));
        iterations = net.iterations;
        lambda = net.lambda;
        rise = network_metrics(net).rise;
      }
      t = Clock::now();
      {
        HeightSolver solver(d.topology, fixed_vertices(d));
        solver.factorize(r);
        LoadFixedPointOptions every_solve_exact = newton;
        every_solve_exact.forcing = 0;
        const ThrustNetwork net =
            solve_loaded(d, r, selfWeight, false, target, every_solve_exact, solver);
        exact = std::min(exact, since(t));
        exact_iterations = net.iterations;
      }
    }
    if (std::getenv("BENCH_LOADS_PARTS")) {  // where the time goes: CG iterations per solve
      HeightSolver solver(d.topology, fixed_vertices(d));
      solver.factorize(r);
      std::string log;
      const auto solve = [&](const VertexData<double>& b, const VertexData<double>& zf,
                             double accuracy) {
        const auto t = Clock::now();
        VertexData<double> z = solver.solve(b, zf, accuracy);
        log += " " + std::to_string(solver.last_iterations()) + "/" +
               std::to_string(int(1000 * since(t))) + "ms";
        return z;
      };
      const VertexData<double> z0(ps.size(), 0.0);
      LoadFixedPointOptions o = newton;
      o.span = 10;
      solve_load_fixed_point(solve, selfWeight, z0, fixed_vertices(d), false, target, o);
      std::printf("solves (cg iterations/time):%s\n", log.c_str());
    }
    std::printf("%8d %9s | %9.3f %9.3f %6.2f | %10d %6.3f %9.6f | %9.3f %6.2f %5d\n", ps.size(),
                method == SolveMethod::multigrid ? "multigrid" : "direct", plain, targeted,
                targeted / plain, iterations, lambda, rise, exact, exact / plain, exact_iterations);
  }
  return 0;
}
