// QPEdit (Eq. 15) against Ipopt (an interior-point solver, independent of ours), at the size
// of the paper's Sec. 5 inset (~758 vertices). Built only when Ipopt is found
// (Debian: coinor-libipopt-dev).
#include <IpStdCInterface.h>

#include <catch2/catch.hpp>
#include <cmath>

#include "geometry/equilibrium/hodge_star_linear.hpp"
#include "geometry/processing/qp_edit.hpp"
#include "geometry/triangulation/point_location.hpp"
#include "setups.hpp"

using namespace vaultgraph::geometry;

namespace {

struct Data {
  const Eigen::SparseMatrix<double, Eigen::RowMajor>* A;
  const VertexData<double>* w_hat;
};

Bool eval_f(Index n, Number* x, Bool, Number* f, UserDataPtr u) {
  const auto& w = *static_cast<Data*>(u)->w_hat;
  double s = 0;
  for (Index i = 0; i < n; ++i)
    s += (x[i] - w[i]) * (x[i] - w[i]);
  *f = s;
  return TRUE;
}
Bool eval_grad_f(Index n, Number* x, Bool, Number* g, UserDataPtr u) {
  const auto& w = *static_cast<Data*>(u)->w_hat;
  for (Index i = 0; i < n; ++i)
    g[i] = 2 * (x[i] - w[i]);
  return TRUE;
}
Bool eval_g(Index n, Number* x, Bool, Index, Number* g, UserDataPtr u) {
  const auto& A = *static_cast<Data*>(u)->A;
  const Eigen::VectorXd y = A * Eigen::Map<const Eigen::VectorXd>(x, n);
  for (Index r = 0; r < y.size(); ++r)
    g[r] = y[r];
  return TRUE;
}
Bool eval_jac_g(Index, Number*, Bool, Index, Index, Index* iRow, Index* jCol, Number* values,
                UserDataPtr u) {
  const auto& A = *static_cast<Data*>(u)->A;
  int k = 0;
  for (int r = 0; r < A.outerSize(); ++r)
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(A, r); it; ++it, ++k) {
      if (values)
        values[k] = it.value();
      else {
        iRow[k] = r;
        jCol[k] = int(it.col());
      }
    }
  return TRUE;
}
Bool eval_h(Index n, Number*, Bool, Number obj_factor, Index, Number*, Bool, Index, Index* iRow,
            Index* jCol, Number* values, UserDataPtr) {
  for (Index i = 0; i < n; ++i) {
    if (values)
      values[i] = 2 * obj_factor;
    else
      iRow[i] = jCol[i] = i;
  }
  return TRUE;
}

// min |x - target|^2 s.t. gL <= A x <= gU (x free) by Ipopt, from x0; Ipopt's status.
ApplicationReturnStatus ipopt_run(const Eigen::SparseMatrix<double, Eigen::RowMajor>& A,
                                  std::vector<double> gL, std::vector<double> gU,
                                  const VertexData<double>& target, std::vector<double>& x) {
  const int n = int(target.size()), m = int(A.rows());
  std::vector<double> xL(n, -2e19), xU(n, 2e19);
  IpoptProblem p =
      CreateIpoptProblem(n, xL.data(), xU.data(), m, gL.data(), gU.data(), int(A.nonZeros()), n, 0,
                         eval_f, eval_g, eval_grad_f, eval_jac_g, eval_h);
  AddIpoptNumOption(p, const_cast<char*>("tol"), 1e-12);
  AddIpoptIntOption(p, const_cast<char*>("print_level"), 0);
  AddIpoptStrOption(p, const_cast<char*>("hessian_constant"), const_cast<char*>("yes"));
  AddIpoptStrOption(p, const_cast<char*>("jac_d_constant"), const_cast<char*>("yes"));
  AddIpoptStrOption(p, const_cast<char*>("sb"), const_cast<char*>("yes"));
  Data data{&A, &target};
  double obj = 0;
  const auto status = IpoptSolve(p, x.data(), nullptr, &obj, nullptr, nullptr, nullptr, &data);
  FreeIpoptProblem(p);
  return status;
}

// The same, required to succeed: its minimizer.
std::vector<double> ipopt_solve(const Eigen::SparseMatrix<double, Eigen::RowMajor>& A,
                                std::vector<double> gL, std::vector<double> gU,
                                const VertexData<double>& target, std::vector<double> x) {
  REQUIRE(ipopt_run(A, std::move(gL), std::move(gU), target, x) == Solve_Succeeded);
  return x;
}

// Eq. 15 without segments, fixed or hidden vertices, for Ipopt: *1_e >= eps (Eq. 5's rows)
struct StarRows {
  Eigen::SparseMatrix<double, Eigen::RowMajor> A;
  std::vector<double> gL, gU;
};
StarRows star_rows(const Triangulation& t, const PowerDiagram& d, double eps) {
  const HodgeStarLinear hs = hodge_star_linear(t.points, d.topology);
  StarRows s{hs.A, std::vector<double>(hs.A.rows()), std::vector<double>(hs.A.rows(), 2e19)};
  for (int r = 0; r < int(hs.A.rows()); ++r)
    s.gL[r] = eps - hs.c0[r];
  return s;
}

// max_i |w_ipopt - w_ours| for the desired weights w_hat
double gap_to_ipopt(const StarRows& rows, const Triangulation& t, const VertexData<double>& w_hat,
                    const QpEditResult& ours) {
  const std::vector<double> x = ipopt_solve(rows.A, rows.gL, rows.gU, w_hat, t.weights);
  double worst = 0;
  for (std::size_t i = 0; i < w_hat.size(); ++i)
    worst = std::max(worst, std::abs(x[i] - ours.triangulation.weights[i]));
  return worst;
}
}  // namespace

TEST_CASE("qp: QPEdit agrees with Ipopt to 1e-6 at 756 vertices", "[qp][ipopt]") {
  const PointSet ps = setups::sec5_grid();
  const double h = 1.0 / 26;
  const Triangulation t = regular_triangulation(ps, setups::rough_weights(ps, h, 0.05, 6));
  const PowerDiagram d = power_dual(t);
  const VertexData<double> w_hat =
      gaussian_bump(ps.points, t.weights, Point2(0.5, 0.5), 8 * h * h, 0.02);
  const double eps = 1e-3;
  QpEditOptions o;
  o.epsilon = eps;
  const QpEditResult ours = qp_edit(d, w_hat, o);
  REQUIRE(ours.active_edges.size() > 10);

  const double worst = gap_to_ipopt(star_rows(t, d, eps), t, w_hat, ours);
  INFO("max |w_ours - w_ipopt| = " << worst << " (weights ~ " << 8 * h * h << ")");
  CHECK(worst < 1e-6);
}

namespace {

// Eq. 15 of the Fig. 10 set-up written out for Ipopt (variables (w, h); rows: *1 >= eps,
// Eq. 5, hidden vertices kept hidden, and the segment plane through (0, b)); the largest
// |x_ours - x_ipopt|
double fig10_gap_to_ipopt(const setups::Fig10& f, const PowerDiagram& d, const QpEditOptions& o,
                          const QpEditResult& ours) {
  const auto& p = f.t.points;
  const int n = int(p.size());
  const double b = o.segments[0].b;
  const HodgeStarLinear hs = hodge_star_linear(p, d.topology);
  std::vector<Eigen::Triplet<double>> tr;
  std::vector<double> gL, gU;
  for (int j = 0; j < hs.A.outerSize(); ++j)
    for (Eigen::SparseMatrix<double>::InnerIterator it(hs.A, j); it; ++it)
      tr.emplace_back(int(it.row()), j, it.value());
  for (int r = 0; r < hs.A.rows(); ++r) {
    gL.push_back(o.epsilon - hs.c0[r]);
    gU.push_back(2e19);
  }
  // hidden vertices stay hidden (Eq. 15's last rows): Phi_v >= the lifted triangle over p_v,
  // Phi = (|p|^2 - w) / 2
  const FaceLocator loc(p, f.t.faces);
  for (int v : f.t.hidden) {
    const auto hit = loc.locate(p[v], true);
    if (hit.face < 0) continue;
    const Face& F = loc.faces()[hit.face];
    double rhs = -0.5 * p[v].squaredNorm();
    tr.emplace_back(int(gL.size()), v, -0.5);
    for (int k = 0; k < 3; ++k) {
      tr.emplace_back(int(gL.size()), F[k], 0.5 * hit.bary[k]);
      rhs += 0.5 * hit.bary[k] * p[F[k]].squaredNorm();
    }
    gL.push_back(rhs);
    gU.push_back(2e19);
  }
  for (int v : d.segments[0].vertices) {
    tr.emplace_back(int(gL.size()), v, -0.5);
    tr.emplace_back(int(gL.size()), n, -1.0);
    gL.push_back(b * p[v].y() - 0.5 * p[v].squaredNorm());
    gU.push_back(gL.back());
  }
  Eigen::SparseMatrix<double, Eigen::RowMajor> A(Eigen::Index(gL.size()), n + 1);
  A.setFromTriplets(tr.begin(), tr.end());
  VertexData<double> target = f.t.weights;
  target.push_back(d.segments[0].h);
  const std::vector<double> x = ipopt_solve(A, gL, gU, target, target);
  double worst = std::abs(x[n] - ours.h[0]);
  for (int i = 0; i < n; ++i)
    worst = std::max(worst, std::abs(x[i] - ours.triangulation.weights[i]));
  return worst;
}

}  // namespace

TEST_CASE(
    "qp: QPEdit agrees with Ipopt to 1e-6 on the Fig. 10 edits (interior point + active set, "
    "and the dual active set)",
    "[qp][ipopt]") {
  const setups::Fig10 f = setups::fig10(17);
  const PowerDiagram d = power_dual(f.t);
  REQUIRE(d.segments.size() == 1);
  for (bool interior_point : {true, false})
    for (double b : {2.2, 1.8, 1.0}) {
      QpEditOptions o;
      o.epsilon = 1e-3;
      o.segments = {{0, 0.0, b}};
      o.qp.interior_point = interior_point;
      const QpEditResult ours = qp_edit(d, f.t.weights, o);
      CHECK(ours.qp.method == (interior_point ? "interior-point+active-set" : "dual-active-set"));
      const double worst = fig10_gap_to_ipopt(f, d, o, ours);
      INFO("b = " << b << ": max |x_ours - x_ipopt| = " << worst << ", " << ours.active_edges.size()
                  << " active rows");
      CHECK(worst < 1e-6);
    }
}

TEST_CASE(
    "qp: a hard Fig. 10 edit above the dense limit (4,608 vertices): the interior point agrees "
    "with Ipopt to 1e-5 and meets *1 >= eps",
    "[qp][ipopt]") {
  // 71 x 71 points, 140 arc chords: the active rows are dependent, the polish fails and the
  // dense dual method is out of reach, so the interior point's own answer is returned
  const setups::Fig10 f = setups::fig10(71, 140);
  const PowerDiagram d = power_dual(f.t);
  REQUIRE(d.segments.size() == 1);
  REQUIRE(f.ps.size() > QpOptions{}.dense_limit);
  QpEditOptions o;
  o.epsilon = 1e-3;
  o.segments = {{0, 0.0, 1.8}};
  const QpEditResult ours = qp_edit(d, f.t.weights, o);  // throws if *1 < eps - 1e-9
  // the interior point's own answer today (the polish fails on the dependent active rows);
  // an exact polish would be as good
  CHECK((ours.qp.method == "interior-point" || ours.qp.method == "interior-point+active-set"));
  CHECK(ours.triangulation.faces == f.t.faces);
  CHECK(ours.min_star >= o.epsilon - 1e-9);
  const double worst = fig10_gap_to_ipopt(f, d, o, ours);
  INFO("max |x_ours - x_ipopt| = " << worst << ", " << ours.active_edges.size() << " active rows");
  // measured 2.2e-6 (weights ~0.1): without the polish the interior point's dual residual
  // floors at ~2e-7 (its multiplier updates divide by slacks ~1e-14 on the active rows)
  CHECK(worst < 1e-5);
}

TEST_CASE(
    "qp: the weight slider's random edits (758 vertices, +-0.004, ~470 active rows) agree with "
    "Ipopt, cold, warm and through a reused editor, and all weights fixed is infeasible for both",
    "[qp][ipopt]") {
  // bench_processing qprand's set-up: the zero-weight triangulation of a jittered 27 x 28 grid
  const PointSet ps = setups::sec5_grid();
  const Triangulation t = regular_triangulation(ps, VertexData<double>(ps.size(), 0.0));
  const PowerDiagram d = power_dual(t);
  const double eps = 1e-3;
  const StarRows rows = star_rows(t, d, eps);
  const int n = int(ps.size()), m = int(rows.A.rows());
  const auto gap = [&](const VertexData<double>& w_hat, const QpEditResult& ours) {
    return gap_to_ipopt(rows, t, w_hat, ours);
  };
  QpEditOptions o;
  o.epsilon = eps;
  QpEditor warm(d, o);
  o.warm_start = false;
  QpEditor reused(d, o);
  for (std::uint64_t seed : {1, 2}) {
    const VertexData<double> w_hat = random_weights(ps.size(), -0.004, 0.004, seed);
    const VertexData<double> w_next = random_weights(ps.size(), -0.004, 0.004, seed + 1000);
    VertexData<double> w2 = w_hat;  // a slider step: 10 % of another edit blended in
    for (int i = 0; i < n; ++i)
      w2[i] = 0.9 * w_hat[i] + 0.1 * w_next[i];
    const QpEditResult cold = qp_edit(d, w_hat, o);
    const QpEditResult a = warm.solve(w_hat), b = warm.solve(w2);
    const QpEditResult c = reused.solve(w2);
    INFO("seed " << seed << ": " << cold.active_edges.size() << " active rows, " << cold.qp.method
                 << " (" << cold.qp.factorizations << " factorizations)");
    REQUIRE(cold.active_edges.size() > 300);  // many active rows
    for (const QpEditResult* r : {&cold, &a, &b, &c}) {
      CHECK(r->min_star >= eps - 1e-9);
      CHECK(r->qp.kkt_residual < 1e-9);
    }
    const double g_cold = gap(w_hat, cold), g_warm = gap(w2, b), g_reused = gap(w2, c);
    INFO("max |w_ours - w_ipopt|: cold " << g_cold << ", warm " << g_warm << ", reused editor "
                                         << g_reused << " (weights ~0.004)");
    // measured 9e-9 to 3.3e-7: Ipopt's own accuracy (tol 1e-12), as in the test above
    CHECK(g_cold < 1e-6);
    CHECK(g_warm < 1e-6);
    CHECK(g_reused < 1e-6);
    // the reused editor solves cold: a fresh editor's bits and statistics; the warm start ends
    // in the same exact active-set answer
    const QpEditResult fresh = qp_edit(d, w2, o);
    double warm_gap = 0;
    for (int i = 0; i < n; ++i)
      warm_gap =
          std::max(warm_gap, std::abs(b.triangulation.weights[i] - fresh.triangulation.weights[i]));
    CHECK(warm_gap < 1e-12);
    CHECK(c.triangulation.weights == fresh.triangulation.weights);
    CHECK(c.qp.factorizations == fresh.qp.factorizations);
    CHECK(c.qp.method == fresh.qp.method);
  }
  // every weight held at a random edit: no weights meet *1 >= eps (Ipopt agrees)
  const VertexData<double> w_hat = random_weights(ps.size(), -0.004, 0.004, 3);
  QpEditOptions all = o;
  all.fixed.assign(ps.size(), true);
  CHECK_THROWS_WITH(qp_edit(d, w_hat, all), Catch::Contains("infeasible"));
  std::vector<double> x = w_hat;
  Eigen::SparseMatrix<double, Eigen::RowMajor> AF(m + n, n);
  std::vector<Eigen::Triplet<double>> tr;
  for (int r = 0; r < m; ++r)
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(rows.A, r); it; ++it)
      tr.emplace_back(r, int(it.col()), it.value());
  std::vector<double> fL = rows.gL, fU = rows.gU;
  for (int i = 0; i < n; ++i) {
    tr.emplace_back(m + i, i, 1.0);
    fL.push_back(w_hat[i]);
    fU.push_back(w_hat[i]);
  }
  AF.setFromTriplets(tr.begin(), tr.end());
  CHECK(ipopt_run(AF, fL, fU, w_hat, x) == Infeasible_Problem_Detected);
}

namespace {

// A random slider edit of a zero-weight triangulation: w^ uniform in [-s, s]
VertexData<double> slider_edit(int n, double s, std::uint64_t seed) {
  return random_weights(n, -s, s, seed);
}

}  // namespace

TEST_CASE(
    "qp: a weight slider's warm chain of 30 steps (Schur-complement active set) agrees with "
    "Ipopt and, bit for bit, with cold solves",
    "[qp][ipopt][schur]") {
  const PointSet ps = setups::sec5_grid();
  const Triangulation t = regular_triangulation(ps, VertexData<double>(ps.size(), 0.0));
  const PowerDiagram d = power_dual(t);
  const double eps = 1e-3;
  const StarRows rows = star_rows(t, d, eps);
  const int n = int(ps.size());
  QpEditOptions o;
  o.epsilon = eps;
  QpEditor slider(d, o);  // warm starts, as QPEdit's kept editor
  VertexData<double> w = slider_edit(n, 0.004, 100);
  int schur = 0;
  for (int step = 0; step < 30; ++step) {
    const VertexData<double> next = slider_edit(n, 0.004, 101 + step);
    for (int i = 0; i < n; ++i)
      w[i] = 0.9 * w[i] + 0.1 * next[i];
    const QpEditResult warm = slider.solve(w);
    const QpEditResult cold = qp_edit(d, w, o);
    INFO("step " << step << ": " << warm.qp.method << " (" << warm.qp.schur_steps
                 << " Schur steps), cold " << cold.qp.method << ", " << cold.active_edges.size()
                 << " active rows");
    schur += step > 0 && warm.qp.method == "schur-active-set";
    CHECK(warm.triangulation.weights == cold.triangulation.weights);
    CHECK(warm.active_edges == cold.active_edges);
    CHECK(warm.qp.kkt_residual == cold.qp.kkt_residual);
    CHECK(warm.min_star >= eps - 1e-9);
    if (step % 10 == 9) CHECK(gap_to_ipopt(rows, t, w, warm) < 1e-6);
  }
  // the steps after the first ran the Schur-complement method (a fallback would be right
  // too, and slow)
  CHECK(schur == 29);
}

TEST_CASE(
    "qp: slider steps of three sizes and with many active rows, warm-started by the "
    "Schur-complement method, agree with Ipopt and with cold solves bit for bit",
    "[qp][ipopt][schur]") {
  struct Case {
    int nx;
    double amplitude;  // of the edit, in h^2
  };
  for (const Case c : {Case{15, 2.7}, Case{21, 2.7}, Case{35, 2.7}, Case{27, 10.0}}) {
    const PointSet ps = setups::grid(c.nx, 1.0, 40 + c.nx);
    const int n = int(ps.size());
    const double h = 1.0 / (c.nx - 1), s = c.amplitude * h * h, eps = 1e-3;
    const Triangulation t = regular_triangulation(ps, VertexData<double>(n, 0.0));
    const PowerDiagram d = power_dual(t);
    const StarRows rows = star_rows(t, d, eps);
    QpEditOptions o;
    o.epsilon = eps;
    QpEditor slider(d, o);
    for (std::uint64_t seed : {1, 2, 3}) {
      const VertexData<double> w_hat = slider_edit(n, s, seed), next = slider_edit(n, s, seed + 50);
      VertexData<double> w2 = w_hat;
      for (int i = 0; i < n; ++i)
        w2[i] = 0.9 * w_hat[i] + 0.1 * next[i];
      slider.solve(w_hat);
      const QpEditResult warm = slider.solve(w2);
      const QpEditResult cold = qp_edit(d, w2, o);
      INFO(c.nx << " x " << c.nx << ", amplitude " << c.amplitude << " h^2, seed " << seed << ": "
                << warm.qp.method << " (" << warm.qp.schur_steps << " Schur steps), "
                << warm.active_edges.size() << " of " << rows.A.rows() << " rows active");
      CHECK(warm.qp.method == "schur-active-set");
      CHECK(warm.triangulation.weights == cold.triangulation.weights);
      CHECK(warm.min_star >= eps - 1e-9);
      if (seed == 1) {
        if (c.amplitude > 5) CHECK(warm.active_edges.size() > 550);  // 470 at 2.7 h^2
        const double g = gap_to_ipopt(rows, t, w2, warm);
        INFO("max |w_ours - w_ipopt| = " << g);
        CHECK(g < 1e-6);
      }
    }
  }
}

TEST_CASE(
    "qp: an infeasible slider step (four fixed weights that make one edge's *1 < eps) is the "
    "same clear error warm as cold",
    "[qp][schur]") {
  const PointSet ps = setups::sec5_grid();
  const int n = int(ps.size());
  const Triangulation t = regular_triangulation(ps, VertexData<double>(n, 0.0));
  const PowerDiagram d = power_dual(t);
  const double eps = 1e-3;
  const HodgeStarLinear hs = hodge_star_linear(t.points, d.topology);
  // row r's stencil (its edge's ends and opposite vertices) fixed: *1_r depends on them only
  const int r = int(hs.A.rows()) / 2;
  std::vector<int> stencil;
  std::vector<double> a;
  for (int j = 0; j < hs.A.outerSize(); ++j)
    for (Eigen::SparseMatrix<double>::InnerIterator it(hs.A, j); it; ++it)
      if (it.row() == r) stencil.push_back(j), a.push_back(it.value());
  REQUIRE(stencil.size() == 4);
  double a2 = 0;
  for (double v : a)
    a2 += v * v;
  // w^ with *1_r(w^) = target on the stencil: moved along a_r from w
  const auto with_star = [&](VertexData<double> w, double target) {
    double star = hs.c0[r];
    for (std::size_t k = 0; k < stencil.size(); ++k)
      star += a[k] * w[stencil[k]];
    for (std::size_t k = 0; k < stencil.size(); ++k)
      w[stencil[k]] += (target - star) * a[k] / a2;
    return w;
  };
  QpEditOptions o;
  o.epsilon = eps;
  o.fixed.assign(n, false);
  for (int v : stencil)
    o.fixed[v] = true;
  QpEditor slider(d, o);
  const VertexData<double> w1 = with_star(random_weights(n, -0.004, 0.004, 7), eps + 0.05);
  const VertexData<double> w2 = with_star(random_weights(n, -0.004, 0.004, 8), eps - 0.05);
  const QpEditResult ok = slider.solve(w1);  // feasible: the editor now has a warm start
  CHECK(ok.min_star >= eps - 1e-9);
  std::string warm_error, cold_error;
  try {
    slider.solve(w2);
  } catch (const GeometryError& e) {
    warm_error = e.what();
  }
  try {
    qp_edit(d, w2, o);
  } catch (const GeometryError& e) {
    cold_error = e.what();
  }
  INFO("warm: " << warm_error << "\ncold: " << cold_error);
  CHECK_THAT(warm_error, Catch::Contains("infeasible") && Catch::Contains("fixed weights"));
  CHECK(warm_error == cold_error);
}
