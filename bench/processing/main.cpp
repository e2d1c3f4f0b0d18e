// Processing benchmark and figure reproduction (paper Sec. 4.2, 4.3, 5, Table 1).
// Prints one block per figure: our numbers beside the paper's, and wall times.
// Usage: bench_processing [fig5|fig6|fig7|qp|fit|reciprocal|scale ...]  (default: all but scale)
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "geometry/cimc_smooth.hpp"
#include "geometry/expression.hpp"
#include "geometry/fit_weights.hpp"
#include "geometry/height_solve.hpp"
#include "geometry/hodge_star.hpp"
#include "geometry/odt_remesh.hpp"
#include "geometry/point_set.hpp"
#include "geometry/power_diagram.hpp"
#include "geometry/qp_edit.hpp"
#include "geometry/triangulation.hpp"
#include "geometry/weights.hpp"
#include "geometry/weights_from_reciprocal.hpp"

using namespace vaultgraph::geometry;
using Clock = std::chrono::steady_clock;

static double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

static PointSet grid(int n, double x0, double x1, std::uint64_t seed, double jitter) {
  LayoutParams lp;
  lp.layout = jitter > 0 ? Layout::jittered_grid : Layout::grid;
  lp.nx = lp.ny = n;
  lp.seed = seed;
  lp.jitter = jitter;
  return make_point_set(Domain::rectangle(x0, x0, x1, x1), lp);
}

static double mean_interior_r(const PowerDiagram& d) {
  const EdgeData<double> r = hodge_star(d);
  double s = 0;
  int c = 0;
  for (int e = 0; e < d.topology.num_edges(); ++e)
    if (!d.topology.is_boundary_edge(e)) {
      s += r[e];
      ++c;
    }
  return s / c;
}

static double spikes(const Triangulation& t, const VertexData<double>& F) {
  // max |z_i - mean of neighbours| of the solved surface: a spike measure
  const PowerDiagram d = power_dual(t);
  const ThrustNetwork net = solve_heights(d, hodge_star(d), F);
  double m = 0;
  for (int i = 0; i < d.topology.num_vertices; ++i) {
    if (d.topology.isolated[i] || d.topology.on_boundary[i]) continue;
    double s = 0;
    for (int j : d.topology.vertex_neighbors[i])
      s += net.vertices[j].z();
    m = std::max(m, std::abs(net.vertices[i].z() - s / d.topology.vertex_neighbors[i].size()));
  }
  return m;
}

static void fig5() {
  std::printf("== Fig. 5: CIMC smoothing, supported boundary, H = 1, F_i = 0.03\n");
  for (double s : {0.08, 0.3}) {
    const PointSet ps = grid(13, 0, 3, 5, 0.3);
    Uniform01 rng(6);
    const auto b = ps.boundary_flags();
    VertexData<double> w(ps.size(), 0.0), F(ps.size(), 0.0);
    for (int i = 0; i < ps.size(); ++i)
      if (!b[i]) {
        w[i] = rng(-s, s) * 0.0625;
        F[i] = 0.03;
      }
    const Triangulation t = regular_triangulation(ps, w);
    std::printf("  %d vertices, %zu faces, initial weights up to %.2f h^2 (%zu hidden)\n",
                ps.size(), t.faces.size(), s, t.hidden.size());
    for (int its : {1, 5, 15, 35}) {
      CimcOptions o;
      o.H = 1.0;
      o.iterations = its;
      const auto t0 = Clock::now();
      const CimcResult r = cimc_smooth(t, F, o);
      const double ms = ms_since(t0);
      const auto& L = r.log.back();
      std::printf(
          "  after %2d it: spread %.4g (x%.1f less), max|H_i-H| %.4g, hidden %d, lambda %.3g, "
          "spike %.4g -> %.4g, %.2f ms (paper Table 1: 35 it, 50 ms)\n",
          L.iteration, L.spread, r.log.front().spread / L.spread, L.max_deviation, L.hidden,
          L.lambda, spikes(t, F), spikes(r.triangulation, F), ms);
    }
    // plain weight averaging (Fig. 5f)
    VertexData<double> wa = t.weights;
    Triangulation ta = t;
    for (int k = 0; k < 500; ++k) {
      const PowerDiagram d = power_dual(ta);
      VertexData<double> next = wa;
      for (int i = 0; i < ps.size(); ++i) {
        if (b[i] || d.topology.isolated[i]) continue;
        double sum = 0;
        for (int j : d.topology.vertex_neighbors[i])
          sum += wa[j];
        next[i] = sum / d.topology.vertex_neighbors[i].size();
      }
      wa = next;
      ta = regular_triangulation(ps, wa);
    }
    const PowerDiagram da = power_dual(ta);
    const auto Ha = cimc_curvatures(da, F);
    double sum = 0, sum2 = 0;
    int c = 0;
    for (double h : Ha)
      if (std::isfinite(h)) {
        sum += h;
        sum2 += h * h;
        ++c;
      }
    std::printf("  weight averaging, 500 it: spread %.4g, spike %.4g\n",
                std::sqrt(sum2 / c - (sum / c) * (sum / c)), spikes(ta, F));
  }
}

static void fig6() {
  std::printf("== Fig. 6: ODT remeshing, 17x17 grid of [-1,1]^2, Phi = x^2 + 5y^2 + xy\n");
  const Expression phi("x^2 + 5*y^2 + x*y");
  const StressPotential analytic = analytic_stress_potential(phi);
  for (double jitter : {0.0, 0.25}) {
    const PointSet ps = grid(17, -1, 1, 11, jitter);
    const Triangulation t = regular_triangulation(ps, stress_potential_weights(ps.points, phi));
    const PowerDiagram d0 = power_dual(t);
    const double r0 = mean_interior_r(d0);
    const VertexData<double> F0 = loads_per_cell_area(d0, 1.0);
    struct Run {
      const char* name;
      OdtStep step;
      const StressPotential* phi;
    };
    const StressPotential est = butterfly_stress_potential(t, 2);
    for (const Run& run : {Run{"plain Eq.14, analytic", OdtStep::plain, &analytic},
                           Run{"damped 0.1, analytic", OdtStep::damped, &analytic},
                           Run{"line search, analytic", OdtStep::line_search, &analytic},
                           Run{"line search, butterfly", OdtStep::line_search, &est}}) {
      OdtOptions o;
      o.step = run.step;
      o.max_iterations = 300;
      const auto t0 = Clock::now();
      try {
        const OdtResult r = odt_remesh(t, *run.phi, F0, o);
        const double ms = ms_since(t0);
        const double r1 = mean_interior_r(power_dual(r.triangulation));
        std::printf(
            "  jitter %.2f, %-24s: %3zu it, converged %d, E %.6g -> %.6g, mean r %.4g -> %.4g "
            "(%+.1f%%), %.1f ms\n",
            jitter, run.name, r.log.size() - 1, int(r.converged), r.log.front().energy,
            r.log.back().energy, r0, r1, 100 * (r1 - r0) / r0, ms);
      } catch (const std::exception& e) {
        std::printf("  jitter %.2f, %-24s: failed: %s\n", jitter, run.name, e.what());
      }
    }
  }
  std::printf("  paper: -24%% (analytic, 90 it, 0.3 s), -25%% (estimated, 100 it, 0.1 s)\n");
}

static int ed_rows(const PowerDiagram& d) {
  int c = 0;
  for (int e = 0; e < d.topology.num_edges(); ++e)
    c += !d.topology.is_boundary_edge(e);
  return c;
}

static void qp() {
  std::printf("== Sec. 5 inset / Table 1: QPEdit (Eq. 15), Gaussian weight edit\n");
  for (int n : {27, 28}) {
    const PointSet ps = grid(n, 0, 1, 5, 0.3);
    const double h = 1.0 / (n - 1);
    Uniform01 rng(6);
    const auto b = ps.boundary_flags();
    VertexData<double> w(ps.size(), 0.0);
    for (int i = 0; i < ps.size(); ++i)
      if (!b[i]) w[i] = rng(-0.05, 0.05) * h * h;
    const Triangulation t = regular_triangulation(ps, w);
    const PowerDiagram d = power_dual(t);
    for (double dw : {2.0, 4.0, 8.0}) {
      const VertexData<double> w_hat =
          gaussian_bump(ps.points, w, Point2(0.5, 0.5), dw * h * h, 0.02);
      QpEditOptions o;
      o.epsilon = 1e-3;
      auto t0 = Clock::now();
      QpEditor ed(d, o);
      const double setup = ms_since(t0);
      t0 = Clock::now();
      const QpEditResult r = ed.solve(w_hat);
      const double cold = ms_since(t0);
      VertexData<double> w2 = w_hat;
      w2[ps.size() / 2 + 3] += 0.1 * h * h;
      t0 = Clock::now();
      const QpEditResult r2 = ed.solve(w2);
      const double warm = ms_since(t0);
      const double ytop = r.qp.y.lpNorm<Eigen::Infinity>();
      std::printf(
          "  %d vertices, %d rows, bump %.0f h^2: %zu active (%.1f%%), setup %.2f ms, cold solve "
          "%.2f ms (%d active-set it, %d factorizations, %s), warm re-solve %.2f ms (%d it); "
          "kkt %.2g (|y| %.2g), viol %.2g  [paper: 0.2 s with OOQP]\n",
          ps.size(), ed_rows(d), dw, r.active_edges.size(),
          100.0 * r.active_edges.size() / ed_rows(d), setup, cold, r.qp.active_set_iterations,
          r.qp.factorizations, r.qp.method.c_str(), warm, r2.qp.active_set_iterations,
          r.qp.kkt_residual, ytop, r.qp.max_violation);
    }
  }
}

int main(int argc, char** argv) {
  std::vector<std::string> what;
  for (int i = 1; i < argc; ++i)
    what.emplace_back(argv[i]);
  auto want = [&](const char* k) {
    if (what.empty()) return std::strcmp(k, "scale") != 0;
    for (const auto& w : what)
      if (w == k) return true;
    return false;
  };
  if (want("fig5")) fig5();
  if (want("fig6")) fig6();
  if (want("qp")) qp();
  return 0;
}
