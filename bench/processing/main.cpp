// Processing benchmark and figure reproduction (paper Sec. 4.2, 4.3, 5, Table 1).
// Prints one block per figure: our numbers beside the paper's, and wall times.
// Usage: bench_processing [reps=N] [threads=2] [--plain-malloc]
// [fig5|fig6|fig6b|fig6c|fig7|fig8|fig1|qp|
// qprand|qpslider|qpnode|qpjump|qpcold|qpdrag|qpmatrix|fig10|fig11|fit|scale ...] (default: all but
// scale, qpdrag and the profiling aids qpslider, qpnode, qpjump, qpcold). Times of fig5, fig6,
// fig7, fig1 and scale are the best of N runs (default 5; 1 for scale): the machine is shared, the
// minimum is the least disturbed run.
#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "geometry/equilibrium/height_solve.hpp"
#include "geometry/equilibrium/hodge_star.hpp"
#include "geometry/equilibrium/hodge_star_linear.hpp"
#include "geometry/equilibrium/power_diagram.hpp"
#include "geometry/fitting/fit_weights.hpp"
#include "geometry/fitting/weights_from_reciprocal.hpp"
#include "geometry/input/expression.hpp"
#include "geometry/input/point_set.hpp"
#include "geometry/input/weights.hpp"
#include "geometry/optimization/qp_normal_matrix.hpp"
#include "geometry/processing/cimc_smooth.hpp"
#include "geometry/processing/odt_remesh.hpp"
#include "geometry/processing/qp_edit.hpp"
#include "geometry/triangulation/triangulation.hpp"
#include "setups.hpp"
#include "vaultgraph/engine/process_memory.hpp"

using namespace vaultgraph::geometry;
using Clock = std::chrono::steady_clock;

static double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

static int g_reps = 5;
// threads=2: QPEdit's normal matrix factorized on two threads (QpOptions::two_thread_factorization)
static bool g_two_threads = false;

// QPEdit's options in the weight-slider benches: eps = 1e-3, the two-thread factorization when
// asked (threads=2).
static QpEditOptions slider_edit_options() {
  QpEditOptions o;
  o.epsilon = 1e-3;
  o.qp.two_thread_factorization = g_two_threads;
  return o;
}
static int g_scale_reps = 1;

// Runs f() reps times (at least once); returns the best wall time in ms.
template <class F>
static double best_ms(F&& f, int reps = g_reps) {
  double best = 1e300;
  for (int k = 0; k < std::max(1, reps); ++k) {
    const auto t0 = Clock::now();
    f();
    best = std::min(best, ms_since(t0));
  }
  return best;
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
  return setups::mean_interior(hodge_star(d), d);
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
      CimcResult r;
      const double ms = best_ms([&] { r = cimc_smooth(t, F, o); });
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

// only: "" (every variant), "analytic" (Fig. 6b's run only) or "butterfly" (Fig. 6c's)
static void fig6(const char* only = "") {
  std::printf("== Fig. 6: ODT remeshing, 17x17 grid of [-1,1]^2, Phi = x^2 + 5y^2 + xy\n");
  const Expression phi("x^2 + 5*y^2 + x*y");
  const StressPotential analytic = analytic_stress_potential(phi);
  for (double jitter : {0.0, 0.25}) {
    if (*only && jitter == 0) continue;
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
    StressPotential est;
    const double est_ms = best_ms([&] { est = butterfly_stress_potential(t, 2); });
    if (jitter > 0 && (!*only || std::strstr("butterfly", only)))
      std::printf("  jitter %.2f, Phi_0 estimate (butterfly x2 + MLS set-up): %.2f ms\n", jitter,
                  est_ms);
    for (const Run& run : {Run{"plain Eq.14, analytic", OdtStep::plain, &analytic},
                           Run{"damped 0.1, analytic", OdtStep::damped, &analytic},
                           Run{"line search, analytic", OdtStep::line_search, &analytic},
                           Run{"line search, butterfly", OdtStep::line_search, &est}}) {
      if (*only && (run.step != OdtStep::line_search || !std::strstr(run.name, only))) continue;
      OdtOptions o;
      o.step = run.step;
      o.max_iterations = 300;
      try {
        OdtResult r;
        const double ms = best_ms([&] { r = odt_remesh(t, *run.phi, F0, o); });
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

// What a weight slider calls on every move (issue 13): a random edit, w^ uniform in
// [-0.004, 0.004], of the zero weights on a jittered 27 x 28 grid of the unit square (756 sites,
// graphs/sec5_qp_edit.json's), eps = 1e-3. "node" is what the QPEdit node does on a fresh
// evaluation (power_dual + QpEditor + one cold solve, as in one CLI run); "slider" is the
// editor QPEdit keeps (QpEditorPool) re-solving after a slider step (w^ of the next seed
// blended 10 % in) from the previous answer's active set; "jump" is that kept editor given an
// unrelated random edit (the previous seed's slider step solved before). Each timed solve
// starts from the same state in every repetition (the solve before it is repeated, untimed).
static void qprand() {
  std::printf("== QPEdit, random edits +-0.004 of a 758-vertex jittered grid (eps = 1e-3)\n");
  const PointSet ps = setups::sec5_grid();
  const Triangulation t = regular_triangulation(ps, VertexData<double>(ps.size(), 0.0));
  struct Stat {
    double sum = 0, worst = 0;
    void add(double v) { sum += v, worst = std::max(worst, v); }
  } node_t, slider_t, jump_t;
  double sum_dual = 0, sum_setup = 0, sum_cold = 0;  // the node's parts, in its best run
  int slider_schur = 0, slider_factorizations = 0, slider_steps = 0;
  // the fresh node's cold solves: interior-point iterations, polishes that took more than one
  // active-set iteration (a factorization each)
  int node_ip_iterations = 0, node_ip_worst = 0, node_repolished = 0;
  std::uint64_t digest = 14695981039346656037ULL;  // FNV-1a over the answers' weights' words
  const int seeds = 50;
  const PowerDiagram kept_d = power_dual(t);
  const QpEditOptions o = slider_edit_options();
  QpEditor kept(kept_d, o);  // what QpEditorPool keeps for QPEdit
  VertexData<double> previous = random_weights(ps.size(), -0.004, 0.004, 999);
  for (int seed = 1; seed <= seeds; ++seed) {
    const VertexData<double> w_hat = random_weights(ps.size(), -0.004, 0.004, seed);
    const VertexData<double> w_next = random_weights(ps.size(), -0.004, 0.004, seed + 1000);
    VertexData<double> w2 = w_hat;  // a slider step: 10 % of the next seed's edit blended in
    for (int i = 0; i < ps.size(); ++i)
      w2[i] = 0.9 * w_hat[i] + 0.1 * w_next[i];
    QpEditResult r, rs, rj;
    double node = 1e300, slider = 1e300, jump = 1e300, parts[3] = {0, 0, 0};
    for (int rep = 0; rep < std::max(1, g_reps); ++rep) {
      auto t0 = Clock::now();
      const PowerDiagram d = power_dual(t);
      const double dual = ms_since(t0);
      QpEditor ed(d, o);
      const double setup = ms_since(t0) - dual;
      r = ed.solve(w_hat);
      const double total = ms_since(t0);
      if (total < node) parts[0] = dual, parts[1] = setup, parts[2] = total - dual - setup;
      node = std::min(node, total);
      kept.solve(previous);  // untimed: the state before the jump
      t0 = Clock::now();
      rj = kept.solve(w_hat);
      jump = std::min(jump, ms_since(t0));
      t0 = Clock::now();
      rs = kept.solve(w2);
      slider = std::min(slider, ms_since(t0));
    }
    previous = w2;
    for (const QpEditResult* a : {&r, &rj, &rs})  // the answers' bytes, path-independent
      for (double v : a->triangulation.weights) {
        std::uint64_t b;
        std::memcpy(&b, &v, sizeof b);
        digest = (digest ^ b) * 1099511628211ULL;
      }
    node_t.add(node);
    slider_t.add(slider);
    jump_t.add(jump);
    sum_dual += parts[0];
    sum_setup += parts[1];
    sum_cold += parts[2];
    slider_schur += rs.qp.method == "schur-active-set";
    slider_factorizations += rs.qp.factorizations;
    slider_steps += rs.qp.schur_steps;
    node_ip_iterations += r.qp.interior_point_iterations;
    node_ip_worst = std::max(node_ip_worst, r.qp.interior_point_iterations);
    node_repolished += r.qp.active_set_iterations > 1;
    if (seed <= 3)
      std::printf(
          "  seed %d: %zu active, %s (%d active-set it, %d interior-point it, %d "
          "factorizations), node %.2f ms; jump %.2f ms (%s); slider %.2f ms (%s, %d Schur "
          "steps, %d factorizations)\n",
          seed, r.active_edges.size(), r.qp.method.c_str(), r.qp.active_set_iterations,
          r.qp.interior_point_iterations, r.qp.factorizations, node, jump, rj.qp.method.c_str(),
          slider, rs.qp.method.c_str(), rs.qp.schur_steps, rs.qp.factorizations);
  }
  std::printf(
      "  %d seeds (%d vertices), best of %d each: node (fresh) mean %.2f ms, worst %.2f ms; "
      "kept editor, slider step: mean %.2f ms, worst %.2f ms; kept editor, unrelated edit: "
      "mean %.2f ms, worst %.2f ms  [target: every edit <= 5, warm <= 2]\n",
      seeds, ps.size(), std::max(1, g_reps), node_t.sum / seeds, node_t.worst, slider_t.sum / seeds,
      slider_t.worst, jump_t.sum / seeds, jump_t.worst);
  std::printf(
      "  node time, mean of the parts: power_dual %.2f ms, QpEditor set-up %.2f ms, cold "
      "solve %.2f ms; slider steps: %d of %d by the Schur-complement method, %.1f steps and "
      "%.1f factorizations on average; digest of the answers' weights %016llx\n",
      sum_dual / seeds, sum_setup / seeds, sum_cold / seeds, slider_schur, seeds,
      double(slider_steps) / seeds, double(slider_factorizations) / seeds,
      static_cast<unsigned long long>(digest));
  std::printf(
      "  node's cold solves: %.1f interior-point iterations on average (at most %d); %d of %d "
      "polished in more than one active-set iteration\n",
      double(node_ip_iterations) / seeds, node_ip_worst, node_repolished, seeds);
}

// The fresh node's cold solves only, untimed (a quick check of a change to the interior point):
// interior-point iterations per edit and the FNV digest of the 50 answers' weights.
static void qpcold() {
  const PointSet ps = setups::sec5_grid();
  const Triangulation t = regular_triangulation(ps, VertexData<double>(ps.size(), 0.0));
  const PowerDiagram d = power_dual(t);
  const QpEditOptions o = slider_edit_options();
  std::uint64_t digest = 14695981039346656037ULL;
  int sum = 0, worst = 0, fact = 0, asit = 0;
  std::string its;
  for (int seed = 1; seed <= 50; ++seed) {
    QpEditor ed(d, o);
    const QpEditResult r = ed.solve(random_weights(ps.size(), -0.004, 0.004, seed));
    for (double v : r.triangulation.weights) {
      std::uint64_t b;
      std::memcpy(&b, &v, sizeof b);
      digest = (digest ^ b) * 1099511628211ULL;
    }
    sum += r.qp.interior_point_iterations;
    worst = std::max(worst, r.qp.interior_point_iterations);
    its += " " + std::to_string(r.qp.interior_point_iterations);
    fact += r.qp.factorizations;
    asit += r.qp.active_set_iterations;
  }
  std::printf("  qpcold: %.2f factorizations, %.2f active-set iterations on average\n", fact / 50.0,
              asit / 50.0);
  std::printf(
      "  qpcold: %.2f interior-point iterations on average (at most %d), digest %016llx\n   %s\n",
      sum / 50.0, worst, static_cast<unsigned long long>(digest), its.c_str());
}

// Profiling aids (perf record bench_processing qpslider / qpnode / qpjump): one case of
// qprand alone, 50 edits x 10 timed solves. slider: the kept editor's slider step (w^ with 10 %
// of another edit blended in) after solving w^ untimed; node: power_dual + QpEditor + one cold
// solve; jump: the kept editor given w^ after an unrelated edit solved untimed.
enum class QpCase { slider, node, jump };
static void qpcase(QpCase c) {
  const PointSet ps = setups::sec5_grid();
  const Triangulation t = regular_triangulation(ps, VertexData<double>(ps.size(), 0.0));
  const PowerDiagram kept_d = power_dual(t);
  const QpEditOptions o = slider_edit_options();
  QpEditor kept(kept_d, o);
  double total = 0;
  int count = 0;
  for (int seed = 1; seed <= 50; ++seed) {
    const VertexData<double> w_hat = random_weights(ps.size(), -0.004, 0.004, seed);
    const VertexData<double> w_other =
        random_weights(ps.size(), -0.004, 0.004, seed + (c == QpCase::slider ? 1000 : 2000));
    VertexData<double> w2 = w_hat;  // the slider step
    for (int i = 0; i < ps.size(); ++i)
      w2[i] = 0.9 * w_hat[i] + 0.1 * w_other[i];
    if (c == QpCase::slider) kept.solve(w_hat);
    for (int rep = 0; rep < 10; ++rep) {
      if (c != QpCase::node) kept.solve(c == QpCase::slider ? w_hat : w_other);
      const auto t0 = Clock::now();
      if (c == QpCase::node) {
        const PowerDiagram d = power_dual(t);
        QpEditor ed(d, o);
        ed.solve(w_hat);
      } else {
        kept.solve(c == QpCase::slider ? w2 : w_hat);
      }
      total += ms_since(t0);
      ++count;
    }
  }
  const char* name = c == QpCase::slider ? "qpslider" : c == QpCase::node ? "qpnode" : "qpjump";
  std::printf("  %s: %d solves, mean %.3f ms\n", name, count, total / count);
}

// QPEdit's normal matrix alone (issue 13's cold path): M = 2I + A^T D A for the *1 rows of
// qprand's 758-vertex triangulation, each row scaled to unit inf-norm as QpSolver does;
// QpNormalMatrix's construction (ordering, symbolic analysis), one factorization (D
// log-uniform over 1e-4 .. 1e4, as interior-point iterates spread) and one solve, best of N.
static void qpmatrix() {
  const PointSet ps = setups::sec5_grid();
  const Triangulation t = regular_triangulation(ps, VertexData<double>(ps.size(), 0.0));
  const PowerDiagram d = power_dual(t);
  const HodgeStarLinear hs = hodge_star_linear(t.points, d.topology);
  const int n = int(t.points.size()), m = int(hs.A.rows());
  Eigen::VectorXd scale = Eigen::VectorXd::Zero(m);
  for (int j = 0; j < hs.A.outerSize(); ++j)
    for (Eigen::SparseMatrix<double>::InnerIterator it(hs.A, j); it; ++it)
      scale[it.row()] = std::max(scale[it.row()], std::abs(it.value()));
  const Eigen::SparseMatrix<double> A = scale.cwiseInverse().asDiagonal() * hs.A;
  Eigen::SparseMatrix<double> P(n, n);
  P.setIdentity();
  P *= 2.0;
  Uniform01 rng(3);
  Eigen::VectorXd D(m), b(n), x;
  for (int i = 0; i < m; ++i)
    D[i] = std::pow(10.0, rng(-4, 4));
  for (int j = 0; j < n; ++j)
    b[j] = rng(-1, 1);
  const int reps = 300;
  double construct = 1e300, factorize = 1e300, solve = 1e300;
  QpNormalMatrix::Shape shape;
  for (int rep = 0; rep < reps; ++rep) {
    auto t0 = Clock::now();
    QpNormalMatrix M(P, A, g_two_threads);
    construct = std::min(construct, ms_since(t0));
    shape = M.shape();
    for (int k = 0; k < 10; ++k) {  // the interior point factorizes one matrix many times
      t0 = Clock::now();
      M.factorize(D, 1e-9);
      factorize = std::min(factorize, ms_since(t0));
      t0 = Clock::now();
      x = M.solve(b);
      solve = std::min(solve, ms_since(t0));
    }
  }
  std::printf(
      "== QPEdit's normal matrix, %d x %d, %d rows: %d supernodes (widest %d), %lld panel "
      "entries (L: %lld, %.0f multiply-adds); construction %.3f ms, factorization %.4f ms, solve "
      "%.4f ms (best of %d; |x| "
      "%.17g)\n",
      n, n, m, shape.supernodes, shape.widest, shape.entries, shape.factor_entries, shape.flops,
      construct, factorize, solve, reps, x.norm());
}

// A weight slider dragged (issue 13's "warm re-solves"): the kept editor solves edit a
// (untimed, cold and once warm), then 10 steps of 10 % each towards edit b, every step warm from
// the one before (the Schur-complement method's state carried along, as under a real slider;
// qprand's slider step instead follows an unrelated edit solved by the interior point). 10 drags
// (a, b = seeds s, s + 1000); the drag is repeated reps times on a fresh editor (the same
// states every time) and each step's best time kept.
static void qpdrag() {
  std::printf("== QPEdit, a weight slider dragged: 10 drags x 10 warm steps, 758 vertices\n");
  const PointSet ps = setups::sec5_grid();
  const Triangulation t = regular_triangulation(ps, VertexData<double>(ps.size(), 0.0));
  const PowerDiagram d = power_dual(t);
  const QpEditOptions o = slider_edit_options();
  const int drags = 10, steps = 10;
  std::vector<double> best(std::size_t(drags * steps), 1e300);
  int schur = 0, schur_steps = 0;
  for (int rep = 0; rep < std::max(1, g_reps); ++rep)
    for (int drag = 0; drag < drags; ++drag) {
      const VertexData<double> a = random_weights(ps.size(), -0.004, 0.004, drag + 1);
      const VertexData<double> b = random_weights(ps.size(), -0.004, 0.004, drag + 1001);
      QpEditor ed(d, o);
      ed.solve(a);
      ed.solve(a);  // warm: builds the Schur-complement method's G and order (once per editor)
      for (int k = 1; k <= steps; ++k) {
        VertexData<double> w = a;
        for (int i = 0; i < ps.size(); ++i)
          w[i] = a[i] + 0.1 * k * (b[i] - a[i]);
        const auto t0 = Clock::now();
        const QpEditResult r = ed.solve(w);
        double& slot = best[std::size_t(drag * steps + k - 1)];
        slot = std::min(slot, ms_since(t0));
        if (rep == 0) {
          schur += r.qp.method == "schur-active-set";
          schur_steps += r.qp.schur_steps;
        }
      }
    }
  double sum = 0, worst = 0;
  for (double v : best)
    sum += v, worst = std::max(worst, v);
  std::printf(
      "  %d warm steps, best of %d each: mean %.2f ms, worst %.2f ms; %d by the Schur-complement "
      "method, %.1f Schur steps on average  [target: warm <= 2]\n",
      drags * steps, std::max(1, g_reps), sum / best.size(), worst, schur,
      double(schur_steps) / best.size());
}

// Fig. 10: the unsupported segment's dual vertex moved to (0, b), h penalized, eps = 1e-3:
// the primal-dual iteration cycles and the dual active-set method finishes.
static void fig10() {
  std::printf("== Fig. 10: QPEdit moving an unsupported segment's dual vertex (eps = 1e-3)\n");
  // 17 x 17: graphs/fig10_segment_edit.json; 27 x 27 (48 arc chords): the paper's size;
  // 71 x 71 (140 chords, ~4,700 vertices): above QpOptions::dense_limit (no dual fallback)
  for (int nx : {17, 27, 71})
    for (double b : {2.2, 1.8, 1.4, 1.0}) {
      const setups::Fig10 f = setups::fig10(nx, nx > 27 ? 140 : nx > 17 ? 48 : 24);
      const PowerDiagram d = power_dual(f.t);
      QpEditOptions o;
      o.epsilon = 1e-3;
      o.segments = {{0, 0.0, b}};
      double best = 1e300, best1 = 1e300;
      QpEditResult r;
      try {
        for (int rep = 0; rep < 3; ++rep) {
          const auto t0 = Clock::now();
          r = qp_edit(d, f.t.weights, o);
          best = std::min(best, ms_since(t0));
        }
        // the same with a single primal-dual iteration before the fallbacks
        QpEditOptions o1 = o;
        o1.qp.max_active_set_iterations = 1;
        for (int rep = 0; rep < 3; ++rep) {
          const auto t0 = Clock::now();
          qp_edit(d, f.t.weights, o1);
          best1 = std::min(best1, ms_since(t0));
        }
      } catch (const std::exception& e) {
        std::printf("  %d vertices, b = %.1f: failed: %s\n", f.ps.size(), b, e.what());
        continue;
      }
      std::printf(
          "  %d vertices, b = %.1f: %zu active rows, %s (%d primal-dual it, %d interior-point it, "
          "%d dual steps), "
          "min *1 - eps %.2g, kkt %.2g, viol %.2g, %.1f ms (setup included, best of 3; %.1f ms "
          "with 1 primal-dual it)\n",
          f.ps.size(), b, r.active_edges.size(), r.qp.method.c_str(), r.qp.active_set_iterations,
          r.qp.interior_point_iterations, r.qp.dual_steps, r.min_star - o.epsilon,
          r.qp.kkt_residual, r.qp.max_violation, best, best1);
    }
}

// Fig. 11 (graphs/fig11_sharp_features.json): all weights 0 on a jittered 17 x 17 grid of
// [-1, 1]^2 (seed 3, jitter 0.2); +0.01 / -0.01 within 0.07 of the two diagonals, held fixed.
static void fig11() {
  std::printf("== Fig. 11: QPEdit with sharp features held fixed\n");
  const PointSet ps = grid(17, -1, 1, 3, 0.2);
  const VertexData<double> w0(ps.size(), 0.0);
  const Triangulation t = regular_triangulation(ps, w0);
  const PowerDiagram d = power_dual(t);
  VertexData<double> w =
      feature_offset(ps.points, w0, {{Point2(-0.6, -0.6), Point2(0.6, 0.6)}}, 0.07, 0.01);
  w = feature_offset(ps.points, w, {{Point2(-0.6, 0.6), Point2(0.6, -0.6)}}, 0.07, -0.01);
  QpEditOptions o;
  o.fixed.assign(ps.size(), false);
  int fixed = 0;
  for (int i = 0; i < ps.size(); ++i)
    if (w[i] != 0) o.fixed[i] = true, ++fixed;
  QpEditResult r;
  const double ms = best_ms([&] { r = qp_edit(d, w, o); }, std::max(g_reps, 10));
  std::printf(
      "  %d vertices, %d fixed: %zu active rows, %s (%d primal-dual it, %d interior-point it), "
      "kkt %.2g, %.2f ms (setup included)  [paper: 0.1 s]\n",
      ps.size(), fixed, r.active_edges.size(), r.qp.method.c_str(), r.qp.active_set_iterations,
      r.qp.interior_point_iterations, r.qp.kkt_residual, ms);
}

// Face stress tensor from the primal and reciprocal diagrams (our formula; the paper's is in
// a supplement we do not have): sigma_f = 1/(2|f|) sum_{e in f} r_e e (x) e, half of every
// edge's force to each of its faces. For Phi = (x^2+y^2)/2 the analytic tensor is
// cof(Hess Phi) = I; on a right-isoceles grid sigma_f = I exactly.
static std::pair<double, double> stress_deviation(const PowerDiagram& d) {
  const EdgeData<double> r = hodge_star(d);
  const auto& p = d.triangulation.points;
  double mx = 0, sum = 0, area = 0;
  for (std::size_t f = 0; f < d.topology.faces.size(); ++f) {
    const Face& F = d.topology.faces[f];
    bool interior = true;
    Eigen::Matrix2d S = Eigen::Matrix2d::Zero();
    for (int k = 0; k < 3; ++k) {
      const int a = F[k], b = F[(k + 1) % 3];
      const int e = d.topology.find_edge(a, b);
      if (d.topology.is_boundary_edge(e)) interior = false;
      const Point2 v = p[b] - p[a];
      S += r[e] * v * v.transpose();
    }
    if (!interior) continue;  // boundary faces miss the outer half of their edges' forces
    const Point2 u = p[F[1]] - p[F[0]], w = p[F[2]] - p[F[0]];
    const double A = 0.5 * std::abs(u.x() * w.y() - u.y() * w.x());
    S /= 2 * A;
    const double dev = (S - Eigen::Matrix2d::Identity()).norm();
    mx = std::max(mx, dev);
    sum += A * dev;
    area += A;
  }
  return {mx, sum / area};
}

static void fig8() {
  std::printf("== Fig. 8: stress tensors vs the analytic one, Phi = (x^2+y^2)/2, unstructured\n");
  // (a slanted polygon trips the existing triangulation on near-collinear boundary points:
  // see the report; a rectangle keeps the test on the remeshing)
  Domain dom = Domain::rectangle(-1, -1, 1, 1);
  LayoutParams lp;
  lp.layout = Layout::random;
  lp.n = 250;
  lp.seed = 8;
  const PointSet ps = make_point_set(dom, lp);
  const Triangulation t = regular_triangulation(ps, VertexData<double>(ps.size(), 0.0));
  const auto [m0, a0] = stress_deviation(power_dual(t));
  const auto t0 = Clock::now();
  const OdtResult r =
      odt_remesh(t, butterfly_stress_potential(t, 2), loads_per_cell_area(power_dual(t), 3.0));
  const double ms = ms_since(t0);
  const auto [m1, a1] = stress_deviation(power_dual(r.triangulation));
  std::printf(
      "  %d vertices: max |sigma_f - sigma| %.4g -> %.4g, area-weighted mean %.4g -> %.4g "
      "(%zu it, %.1f ms; Phi estimated by butterfly)\n",
      ps.size(), m0, m1, a0, a1, r.log.size() - 1, ms);
}

static void fig7() {
  std::printf("== Fig. 7: ODT remeshing, grid-like mesh with two supported holes\n");
  Domain dom = Domain::rectangle(-1, -1, 1, 1);
  dom.holes.push_back({{-0.65, -0.25}, {-0.25, -0.25}, {-0.25, 0.25}, {-0.65, 0.25}});
  dom.holes.push_back({{0.25, -0.25}, {0.65, -0.25}, {0.65, 0.25}, {0.25, 0.25}});
  LayoutParams lp;
  lp.layout = Layout::jittered_grid;  // grid-like (an exact 19 x 19 grid also works)
  lp.jitter = 0.1;
  lp.seed = 7;
  lp.nx = lp.ny = 19;
  const PointSet ps = make_point_set(dom, lp);
  const Expression phi("x^2 + 3*y^2 + 0.5*x*y");
  const Triangulation t = regular_triangulation(ps, stress_potential_weights(ps.points, phi));
  const PowerDiagram d0 = power_dual(t);
  const double r0 = mean_interior_r(d0);
  OdtResult r;
  const double ms = best_ms(
      [&] { r = odt_remesh(t, butterfly_stress_potential(t, 2), loads_per_cell_area(d0, 1.0)); });
  const PowerDiagram d1 = power_dual(r.triangulation);
  const double r1 = mean_interior_r(d1);
  const auto s0 = summarize(hodge_star(d0)), s1 = summarize(hodge_star(d1));
  std::printf(
      "  %d vertices, %zu faces: %zu it (converged %d), mean r %.4g -> %.4g (%+.1f%%), max r %.4g "
      "-> %.4g, %.1f ms  [paper: 287 vertices, 180 it, 0.9 s, -10%%]\n",
      ps.size(), t.faces.size(), r.log.size() - 1, int(r.converged), r0, r1, 100 * (r1 - r0) / r0,
      s0.max, s1.max, ms);
}

static void fig1() {
  std::printf("== Fig. 1 right: 5 smoothing iterations at 758 vertices\n");
  const PointSet ps = grid(27, 0, 1, 3, 0.3);  // 729 interior+boundary (27 x 27)
  const double h = 1.0 / 26;
  Uniform01 rng(4);
  const auto b = ps.boundary_flags();
  VertexData<double> w(ps.size(), 0.0), F(ps.size(), 0.0);
  for (int i = 0; i < ps.size(); ++i)
    if (!b[i]) {
      w[i] = rng(-0.3, 0.3) * h * h;
      F[i] = h * h;
    }
  const Triangulation t = regular_triangulation(ps, w);
  CimcOptions o;
  o.iterations = 5;
  CimcResult r;
  const double ms = best_ms([&] { r = cimc_smooth(t, F, o); });
  std::printf("  %d vertices: spread %.4g -> %.4g (x%.1f) in %zu it, %.1f ms [paper: 0.3 s]\n",
              ps.size(), r.log.front().spread, r.log.back().spread,
              r.log.front().spread / r.log.back().spread, r.log.size() - 1, ms);
}

static void fit() {
  std::printf("== Sec. 3.4: FitWeights and WeightsFromReciprocal on forward-made meshes\n");
  for (int n : {12, 20, 28}) {
    const PointSet ps = grid(n, 0, 1, 3, 0.3);
    const double h = 1.0 / (n - 1);
    Uniform01 rng(9);
    VertexData<double> w(ps.size());
    for (double& x : w)
      x = rng(0, 0.2) * h * h;
    const Triangulation t = regular_triangulation(ps, w);
    const PowerDiagram d = power_dual(t);
    const EdgeData<double> r = hodge_star(d);
    const ThrustNetwork net = solve_heights(d, r, loads_per_cell_area(d, 1.0));
    FitMesh m{net.vertices, net.faces, net.supported, net.loads};
    auto t0 = Clock::now();
    const FitWeightsResult fr = fit_weights(m);
    const double ms = ms_since(t0);
    t0 = Clock::now();
    const ReciprocalResult rr = weights_from_reciprocal(t, r);
    const double ms2 = ms_since(t0);
    std::printf(
        "  %d vertices: FitWeights residual %.3g -> %.3g (rms %.3g), %.1f ms; reciprocal: %d eq, "
        "%d unknowns, rank %d, kernel %d, residual %.2g, %.1f ms (with SVD)\n",
        ps.size(), fr.residual_before_max, fr.residual_after_max, fr.residual_after_rms, ms,
        rr.equations, rr.unknowns, rr.rank, rr.kernel_dimension, rr.residual_max, ms2);
  }
  // with an unsupported boundary segment: the Fig. 10 set-up made by the forward pipeline
  for (int nx : {9, 17}) {
    const setups::Fig10 f = setups::fig10(nx);
    const PowerDiagram d = power_dual(f.t);
    const ThrustNetwork net = solve_heights(d, hodge_star(d), loads_per_cell_area(d, 1.0));
    FitMesh m{net.vertices, net.faces, net.supported, net.loads};
    const auto t0 = Clock::now();
    const FitWeightsResult fr = fit_weights(m);
    const double ms = ms_since(t0);
    std::printf(
        "  %d vertices, %d unsupported segment: FitWeights residual %.3g -> %.3g (rms %.3g), "
        "%d QP solves (%s), %d active, %.1f ms\n",
        f.ps.size(), fr.segments, fr.residual_before_max, fr.residual_after_max,
        fr.residual_after_rms, fr.proximal_iterations, fr.qp.method.c_str(), fr.active_edges, ms);
  }
}

static void scale() {
  std::printf("== Scale\n");
  for (int n : {100, 317}) {
    const PointSet ps = grid(n, 0, 1, 3, 0.3);
    const double h = 1.0 / (n - 1);
    Uniform01 rng(4);
    const auto b = ps.boundary_flags();
    VertexData<double> w(ps.size(), 0.0), F(ps.size(), 0.0);
    for (int i = 0; i < ps.size(); ++i)
      if (!b[i]) {
        w[i] = rng(-0.1, 0.1) * h * h;
        F[i] = h * h;
      }
    const Triangulation t = regular_triangulation(ps, w);
    CimcOptions o;
    o.iterations = 1;
    CimcResult r;
    const double cimc_ms = best_ms([&] { r = cimc_smooth(t, F, o); }, g_scale_reps);
    std::printf("  CIMC, 1 iteration at %d vertices: %.1f ms (%d trial triangulations)\n",
                ps.size(), cimc_ms, r.log.back().trials + 1);
    const Expression phi("x^2 + 5*y^2 + x*y");
    const Triangulation tp = regular_triangulation(ps, stress_potential_weights(ps.points, phi));
    const PowerDiagram d0 = power_dual(tp);
    OdtOptions oo;
    const auto t0 = Clock::now();
    const OdtResult rr =
        odt_remesh(tp, analytic_stress_potential(phi), loads_per_cell_area(d0, 1.0), oo);
    const double ms = ms_since(t0);
    const double r0 = mean_interior_r(d0), r1 = mean_interior_r(power_dual(rr.triangulation));
    std::printf(
        "  ODT (analytic Phi) at %d vertices: %zu it, converged %d, mean r %+.1f%%, %.0f ms\n",
        ps.size(), rr.log.size() - 1, int(rr.converged), 100 * (r1 - r0) / r0, ms);
  }
}

int main(int argc, char** argv) {
  std::vector<std::string> what;
  bool tune_memory = true;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--plain-malloc") == 0) {
      tune_memory = false;  // what an untuned host process pays in page faults
      continue;
    }
    if (std::strcmp(argv[i], "threads=2") == 0) {
      g_two_threads = true;
      continue;
    }
    if (std::strncmp(argv[i], "reps=", 5) == 0) {
      g_reps = g_scale_reps = std::max(1, std::atoi(argv[i] + 5));
      continue;
    }
    what.emplace_back(argv[i]);
  }
  // What the CLI does at start-up (engine/process_memory.hpp): malloc keeps freed memory, so
  // the solvers' temporaries reuse it instead of faulting fresh pages in (Fig. 10 at 682
  // vertices: 17 -> 12 ms).
  if (tune_memory) vaultgraph::configureProcessMemory();
  auto want = [&](const char* k) {
    // default: everything but scale and the subsets of fig6
    if (what.empty())
      return std::strcmp(k, "scale") != 0 && std::strcmp(k, "qpslider") != 0 &&
             std::strcmp(k, "qpnode") != 0 && std::strcmp(k, "qpjump") != 0 &&
             std::strcmp(k, "qpcold") != 0 && std::strcmp(k, "qpdrag") != 0 &&
             std::strcmp(k, "fig6b") != 0 && std::strcmp(k, "fig6c") != 0;
    for (const auto& w : what)
      if (w == k) return true;
    return false;
  };
  if (want("fig5")) fig5();
  if (want("fig6")) fig6();
  if (want("fig6b")) fig6("analytic");
  if (want("fig6c")) fig6("butterfly");
  if (want("qp")) qp();
  if (want("qprand")) qprand();
  if (want("qpslider")) qpcase(QpCase::slider);
  if (want("qpnode")) qpcase(QpCase::node);
  if (want("qpcold")) qpcold();
  if (want("qpjump")) qpcase(QpCase::jump);
  if (want("qpdrag")) qpdrag();
  if (want("qpmatrix")) qpmatrix();
  if (want("fig10")) fig10();
  if (want("fig11")) fig11();
  if (want("fig7")) fig7();
  if (want("fig8")) fig8();
  if (want("fig1")) fig1();
  if (want("fit")) fit();
  if (want("scale")) scale();
  return 0;
}
