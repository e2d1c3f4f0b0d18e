// QPEdit (paper Sec. 5, Eq. 15) and the QP solver, against CGAL's exact QP solver (small n),
// the KKT conditions (any n), and Eq. 4 (the affine Hodge star rows).
#include <CGAL/Gmpzf.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>

#include <tbb/task_arena.h>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <optional>
#include <random>

#include "geometry/equilibrium/hodge_star_linear.hpp"
#include "geometry/optimization/qp_dual_active_set.hpp"
#include "geometry/optimization/qp_interior_point.hpp"
#include "geometry/optimization/qp_normal_matrix.hpp"
#include "geometry/optimization/qp_schur_active_set.hpp"
#include "geometry/optimization/qp_solver.hpp"
#include "geometry/processing/qp_edit.hpp"
#include "setups.hpp"

using namespace vaultgraph::geometry;

namespace {

struct Edit {
  PointSet ps;
  Triangulation t;
  VertexData<double> w_hat;
};

// A jittered n x n grid on [0,1]^2 with small random weights; the desired weights add a
// Gaussian bump big enough to break regularity around it (Sec. 5 inset).
Edit make_edit(int n, double dw, std::uint64_t seed) {
  Edit e;
  e.ps = setups::grid(n, 1.0, seed);
  const double h = 1.0 / (n - 1);
  e.t = regular_triangulation(e.ps, setups::rough_weights(e.ps, h, 0.05, seed + 1));
  e.w_hat = gaussian_bump(e.ps.points, e.t.weights, Point2(0.5, 0.5), dw * h * h, 0.02);
  return e;
}

Eigen::VectorXd cgal_reference(const PowerDiagram& d, const VertexData<double>& w_hat, double eps) {
  const HodgeStarLinear hs = hodge_star_linear(d.triangulation.points, d.topology);
  const int n = int(w_hat.size());
  CGAL::Quadratic_program<double> qp(CGAL::LARGER, false, 0, false, 0);
  for (int j = 0; j < hs.A.outerSize(); ++j)
    for (Eigen::SparseMatrix<double>::InnerIterator it(hs.A, j); it; ++it)
      qp.set_a(j, int(it.row()), it.value());
  for (int r = 0; r < hs.A.rows(); ++r)
    qp.set_b(r, eps - hs.c0[r]);
  for (int j = 0; j < n; ++j) {
    qp.set_d(j, j, 2.0);  // 2 D with D = I: objective w^T w - 2 w^.w
    qp.set_c(j, -2 * w_hat[j]);
  }
  const auto s = CGAL::solve_quadratic_program(qp, CGAL::Gmpzf());
  REQUIRE(s.is_optimal());
  Eigen::VectorXd x(n);
  int j = 0;
  for (auto it = s.variable_values_begin(); it != s.variable_values_end(); ++it)
    x[j++] = CGAL::to_double(*it);
  return x;
}

using SpMat = Eigen::SparseMatrix<double>;
using Vec = Eigen::VectorXd;
constexpr double kInf = std::numeric_limits<double>::infinity();

// A QP min 1/2 x^T P x + q^T x s.t. l <= A x <= u.
struct Qp {
  SpMat P, A;
  Vec q, l, u;
};

// Eq. 15 written out here, independently of qp_edit.cpp: variables (w, h_k); *1_e >= eps
// (rows of Eq. 5), the segment planes -w_v/2 - h_k = a_k x_v + b_k y_v - |p_v|^2/2 through
// the targets (a_k, b_k), fixed weights w_i = w^_i; objective |w - w^|^2 + |h - h^|^2.
Qp eq15(const PowerDiagram& d, const VertexData<double>& w_hat, const QpEditOptions& o) {
  const auto& p = d.triangulation.points;
  const int n = int(p.size()), K = int(d.segments.size());
  const HodgeStarLinear hs = hodge_star_linear(p, d.topology);
  std::vector<Eigen::Triplet<double>> t;
  std::vector<double> l, u;
  for (int j = 0; j < hs.A.outerSize(); ++j)
    for (SpMat::InnerIterator it(hs.A, j); it; ++it)
      t.emplace_back(int(it.row()), j, it.value());
  for (int r = 0; r < hs.A.rows(); ++r) {
    l.push_back(o.epsilon - hs.c0[r]);
    u.push_back(kInf);
  }
  for (int k = 0; k < K; ++k) {
    double a = d.segments[k].a, b = d.segments[k].b;
    for (const SegmentTarget& st : o.segments)
      if (st.segment == k) a = st.a, b = st.b;
    for (int v : d.segments[k].vertices) {
      const int row = int(l.size());
      t.emplace_back(row, v, -0.5);
      t.emplace_back(row, n + k, -1.0);
      const double rhs = a * p[v].x() + b * p[v].y() - 0.5 * p[v].squaredNorm();
      l.push_back(rhs);
      u.push_back(rhs);
    }
  }
  for (int i = 0; i < int(o.fixed.size()); ++i)
    if (o.fixed[i]) {
      t.emplace_back(int(l.size()), i, 1.0);
      l.push_back(w_hat[i]);
      u.push_back(w_hat[i]);
    }
  Qp qp;
  qp.A.resize(Eigen::Index(l.size()), n + K);
  qp.A.setFromTriplets(t.begin(), t.end());
  qp.l = Eigen::Map<Vec>(l.data(), Eigen::Index(l.size()));
  qp.u = Eigen::Map<Vec>(u.data(), Eigen::Index(u.size()));
  qp.P.resize(n + K, n + K);
  qp.P.setIdentity();
  qp.P *= 2.0;
  qp.q.resize(n + K);
  for (int i = 0; i < n; ++i)
    qp.q[i] = -2 * w_hat[i];
  for (int k = 0; k < K; ++k)
    qp.q[n + k] = -2 * d.segments[k].h;
  return qp;
}

// CGAL's exact solver (Gmpzf arithmetic) on a Qp; nullopt when it proves infeasibility.
std::optional<Vec> cgal_solve(const Qp& p) {
  CGAL::Quadratic_program<double> qp(CGAL::EQUAL, false, 0, false, 0);
  const Eigen::SparseMatrix<double, Eigen::RowMajor> A = p.A;
  int row = 0;
  auto add = [&](int i, double b, CGAL::Comparison_result r) {
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(A, i); it; ++it)
      qp.set_a(int(it.col()), row, it.value());
    qp.set_b(row, b);
    qp.set_r(row, r);
    ++row;
  };
  for (int i = 0; i < A.rows(); ++i) {
    if (p.l[i] == p.u[i]) {
      add(i, p.l[i], CGAL::EQUAL);
      continue;
    }
    if (std::isfinite(p.l[i])) add(i, p.l[i], CGAL::LARGER);
    if (std::isfinite(p.u[i])) add(i, p.u[i], CGAL::SMALLER);
  }
  for (int j = 0; j < p.P.outerSize(); ++j)
    for (SpMat::InnerIterator it(p.P, j); it; ++it)
      if (it.row() >= j) qp.set_d(int(it.row()), j, it.value());  // 2D = P
  for (int j = 0; j < p.q.size(); ++j)
    qp.set_c(j, p.q[j]);
  const auto s = CGAL::solve_quadratic_program(qp, CGAL::Gmpzf());
  if (s.is_infeasible()) return std::nullopt;
  REQUIRE(s.is_optimal());
  Vec x(p.q.size());
  int j = 0;
  for (auto it = s.variable_values_begin(); it != s.variable_values_end(); ++it)
    x[j++] = CGAL::to_double(*it);
  return x;
}

// A Farkas certificate f of l <= A x <= u: A^T f = 0 and -(u^T f+ + l^T f-) > 0.
void check_farkas(const Qp& p, const Vec& f) {
  REQUIRE(f.size() == p.A.rows());
  const double fn = f.lpNorm<Eigen::Infinity>();
  REQUIRE(fn > 0);
  double margin = 0;
  for (int i = 0; i < f.size(); ++i) {
    if (f[i] > 0) margin -= f[i] * p.u[i];
    if (f[i] < 0) margin -= f[i] * p.l[i];
  }
  const double res = (SpMat(p.A.transpose()) * f).lpNorm<Eigen::Infinity>();
  INFO("certificate margin " << margin << ", |A^T f| " << res << ", |f| " << fn);
  CHECK(std::isfinite(margin));
  CHECK(margin > 1e-6 * fn);
  CHECK(res <= 1e-9 * fn);
}

}  // namespace

TEST_CASE("qp: the affine Hodge star rows equal Eq. 4 for random weights", "[qp]") {
  const PointSet ps = setups::grid(9, 1.0, 3);
  const Triangulation t = regular_triangulation(ps, setups::rough_weights(ps, 0.125, 0.3, 4));
  const PowerDiagram d = power_dual(t);
  const HodgeStarLinear hs = hodge_star_linear(t.points, d.topology);
  const Eigen::VectorXd star = hs.evaluate(t.weights);
  const EdgeData<double> r = hodge_star(d);
  REQUIRE(hs.edges.size() > 100);
  for (std::size_t k = 0; k < hs.edges.size(); ++k)
    CHECK(star[Eigen::Index(k)] == Approx(r[hs.edges[k]]).margin(1e-9));
}

TEST_CASE("qp: QPEdit agrees with CGAL's exact QP solver", "[qp]") {
  for (double eps : {0.0, 0.05}) {
    const Edit e = make_edit(7, 3.0, 21);
    const PowerDiagram d = power_dual(e.t);
    QpEditOptions o;
    o.epsilon = eps;
    const QpEditResult r = qp_edit(d, e.w_hat, o);
    const Eigen::VectorXd ref = cgal_reference(d, e.w_hat, eps);
    CHECK_FALSE(r.as_asked);
    CHECK_FALSE(r.active_edges.empty());
    for (int i = 0; i < int(ref.size()); ++i)
      CHECK(r.triangulation.weights[i] == Approx(ref[i]).margin(1e-6 * 0.03));
  }
}

TEST_CASE("qp: QPEdit keeps connectivity and *1 >= eps, and satisfies KKT at 758 vertices",
          "[qp]") {
  const Edit e = make_edit(27, 4.0, 5);
  REQUIRE(e.ps.size() >= 700);
  const PowerDiagram d = power_dual(e.t);
  QpEditOptions o;
  o.epsilon = 1e-3;
  const QpEditResult r = qp_edit(d, e.w_hat, o);
  CHECK(r.triangulation.faces == e.t.faces);
  CHECK(r.min_star >= o.epsilon - 1e-9);
  CHECK(r.qp.kkt_residual < 1e-8);
  CHECK(r.qp.max_violation < 1e-9);
  // dual signs: every active edge row has a multiplier <= 0 (lower bound)
  for (std::size_t k = 0; k < r.qp.active.size(); ++k)
    if (r.qp.active[k] == -1) CHECK(r.qp.y[Eigen::Index(k)] <= 1e-12);
  // the result is the regular triangulation of its weights (flip check via CGAL)
  const Triangulation again = regular_triangulation(e.ps, r.triangulation.weights);
  CHECK(again.faces == e.t.faces);
}

TEST_CASE("qp: an edit that is already feasible comes back as asked", "[qp]") {
  const Edit e = make_edit(9, 0.0, 8);
  VertexData<double> w_hat = e.t.weights;
  w_hat[40] += 1e-5;  // tiny: stays regular
  const QpEditResult r = qp_edit(power_dual(e.t), w_hat);
  CHECK(r.as_asked);
  CHECK(r.active_edges.empty());
  CHECK(r.max_change < 1e-12);
}

TEST_CASE("qp: warm-started re-solve after a small edit", "[qp]") {
  const Edit e = make_edit(15, 4.0, 9);
  const PowerDiagram d = power_dual(e.t);
  QpEditor editor(d);
  const QpEditResult a = editor.solve(e.w_hat);
  VertexData<double> w2 = e.w_hat;
  for (double& w : w2)
    w *= 1.0001;
  const QpEditResult b = editor.solve(w2);
  const QpEditResult cold = qp_edit(d, w2);
  CHECK(b.qp.active_set_iterations <= a.qp.active_set_iterations);
  for (std::size_t i = 0; i < w2.size(); ++i)
    CHECK(b.triangulation.weights[i] == Approx(cold.triangulation.weights[i]).margin(1e-10));
}

TEST_CASE("qp: an infeasible edit is a clear error", "[qp]") {
  const Edit e = make_edit(7, 6.0, 2);
  const PowerDiagram d = power_dual(e.t);
  QpEditOptions o;
  o.fixed.assign(e.ps.size(), true);  // every weight held at the non-regular desired value
  CHECK_THROWS_WITH(qp_edit(d, e.w_hat, o), Catch::Contains("infeasible"));
  CHECK_THROWS_WITH(qp_edit(d, VertexData<double>(3, 0.0)),
                    Catch::Contains("3 desired weights for 49 vertices"));
}

TEST_CASE(
    "qp: a Fig. 10 edit on which the primal-dual iteration cycles agrees with CGAL (interior "
    "point + active set, and the dual active set)",
    "[qp]") {
  const setups::Fig10 f = setups::fig10(7);
  const PowerDiagram d = power_dual(f.t);
  REQUIRE(d.segments.size() == 1);
  REQUIRE(f.t.hidden.empty());
  const int n = f.ps.size();
  for (bool interior_point : {true, false}) {
    const std::string fallback = interior_point ? "interior-point+active-set" : "dual-active-set";
    int hard = 0;
    for (double b : {1.4, 1.0})
      for (double eps : {0.0, 1e-3}) {
        QpEditOptions o;
        o.epsilon = eps;
        o.segments = {{0, 0.0, b}};
        o.qp.interior_point = interior_point;
        const QpEditResult r = qp_edit(d, f.t.weights, o);
        INFO("b = " << b << ", eps = " << eps << ": " << r.qp.method << ", "
                    << r.active_edges.size() << " active, " << r.qp.dual_steps << " dual steps, "
                    << r.qp.interior_point_iterations << " interior-point iterations");
        hard += r.qp.method == fallback;
        CHECK(r.triangulation.faces == f.t.faces);
        CHECK(r.min_star >= eps - 1e-9);
        CHECK(r.qp.max_violation < 1e-9);
        CHECK(r.qp.kkt_residual < 1e-9);
        const auto ref = cgal_solve(eq15(d, f.t.weights, o));
        REQUIRE(ref);
        for (int i = 0; i < n; ++i)
          CHECK(r.triangulation.weights[i] == Approx((*ref)[i]).margin(1e-9));
        CHECK(r.h[0] == Approx((*ref)[n]).margin(1e-9));
      }
    CHECK(hard >= 2);  // the cycling cases this test is about
  }
}

TEST_CASE("qp: an infeasible feature edit on an exact grid is proved infeasible (CGAL agrees)",
          "[qp]") {
  // Fig. 11 on an exact 7 x 7 grid of [-1, 1]^2: +-0.01 held at the four vertices
  // (+-1/3, +-1/3) (+ on the diagonal x = y); the cocircular squares leave no room.
  LayoutParams lp;
  lp.nx = lp.ny = 7;
  const PointSet ps = make_point_set(Domain::rectangle(-1, -1, 1, 1), lp);
  const Triangulation t = regular_triangulation(ps, VertexData<double>(ps.size(), 0.0));
  const PowerDiagram d = power_dual(t);
  VertexData<double> w_hat(ps.size(), 0.0);
  QpEditOptions o;
  o.fixed.assign(ps.size(), false);
  for (int i = 0; i < ps.size(); ++i) {
    const Point2 p = ps.points[i];
    if (std::abs(std::abs(p.x()) - 1.0 / 3) < 1e-9 && std::abs(std::abs(p.y()) - 1.0 / 3) < 1e-9) {
      o.fixed[i] = true;
      w_hat[i] = p.x() * p.y() > 0 ? 0.01 : -0.01;
    }
  }
  CHECK_THROWS_WITH(qp_edit(d, w_hat, o), Catch::Contains("infeasible") &&
                                              Catch::Contains("Farkas certificate") &&
                                              Catch::Contains("fixed weights"));
  const Qp qp = eq15(d, w_hat, o);
  CHECK_FALSE(cgal_solve(qp));
  QpSolver solver(qp.P, qp.A);
  const QpSolution s = solver.solve(qp.q, qp.l, qp.u);
  REQUIRE(s.status == QpStatus::infeasible);
  check_farkas(qp, s.farkas);
  // the same edit with one of the four weights free is feasible, and optimal as CGAL says
  o.fixed[std::size_t(std::find(o.fixed.begin(), o.fixed.end(), true) - o.fixed.begin())] = false;
  const QpEditResult r = qp_edit(d, w_hat, o);
  const auto ref = cgal_solve(eq15(d, w_hat, o));
  REQUIRE(ref);
  for (int i = 0; i < ps.size(); ++i)
    CHECK(r.triangulation.weights[i] == Approx((*ref)[i]).margin(1e-9));
}

TEST_CASE("qp: the dual active-set and interior-point methods agree with CGAL on random dense QPs",
          "[qp]") {
  // general SPD P, equalities, two-sided and one-sided rows, a duplicated and a dependent
  // row (degenerate), and an infeasible variant with a checked certificate
  std::mt19937 rng(11);
  std::normal_distribution<double> N(0, 1);
  std::uniform_real_distribution<double> U(0.1, 1);
  for (int trial = 0; trial < 12; ++trial) {
    const int n = 5 + trial % 4, m = 3 * n;
    Eigen::MatrixXd B(n, n), Ad = Eigen::MatrixXd::Zero(m, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        B(i, j) = N(rng);
    Qp p;
    p.P = (B * B.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n)).sparseView();
    for (int i = 0; i < m - 2; ++i)
      for (int j = 0; j < n; ++j)
        if (U(rng) < 0.5) Ad(i, j) = N(rng);
    Ad.row(m - 2) = Ad.row(3);                  // duplicate
    Ad.row(m - 1) = Ad.row(4) + 2 * Ad.row(5);  // dependent
    Vec x0(n), q(n);
    for (int j = 0; j < n; ++j) {
      x0[j] = std::round(8 * N(rng)) / 8;
      q[j] = 5 * N(rng);
    }
    const Vec ax = Ad * x0;
    p.l.resize(m);
    p.u.resize(m);
    for (int i = 0; i < m; ++i) {
      p.l[i] = i < 2 ? ax[i] : ax[i] - U(rng);
      p.u[i] = i < 2 ? ax[i] : i % 3 == 0 ? kInf : ax[i] + U(rng);
    }
    p.A = Ad.sparseView();
    p.q = q;
    INFO("trial " << trial);
    const DualActiveSetResult g = dual_active_set_qp(p.P, p.A, p.q, p.l, p.u);
    REQUIRE(g.status == QpStatus::solved);
    const auto ref = cgal_solve(p);
    REQUIRE(ref);
    for (int j = 0; j < n; ++j)
      CHECK(g.x[j] == Approx((*ref)[j]).margin(1e-8));
    CHECK((p.P * g.x + p.q + SpMat(p.A.transpose()) * g.y).lpNorm<Eigen::Infinity>() < 1e-9);
    const Vec Ax = p.A * g.x;
    for (int i = 0; i < m; ++i) {
      CHECK(Ax[i] >= p.l[i] - 1e-9);
      CHECK(Ax[i] <= p.u[i] + 1e-9);
      if (p.l[i] < p.u[i] && g.y[i] < -1e-12) CHECK(Ax[i] == Approx(p.l[i]).margin(1e-9));
      if (p.l[i] < p.u[i] && g.y[i] > 1e-12) CHECK(Ax[i] == Approx(p.u[i]).margin(1e-9));
    }
    // the interior-point method on the same problem (equality rows 0, 1): the same optimum
    std::vector<bool> eq(m, false);
    eq[0] = eq[1] = true;
    const auto interior_point = [&](const SpMat& A, const Vec& l, const Vec& u, const Vec& x_ref,
                                    const char* what) {
      InteriorPointQp ipm(p.P, A, eq);
      const InteriorPointResult r = ipm.solve(p.q, l, u);
      INFO(what << ": " << r.iterations << " iterations, error " << r.error);
      REQUIRE(r.status == QpStatus::solved);
      for (int j = 0; j < n; ++j)
        CHECK(r.x[j] == Approx(x_ref[j]).margin(1e-7));
      return r.active;
    };
    const auto active = interior_point(p.A, p.l, p.u, *ref, "interior point");
    // every row negated, -u <= -A x <= -l: the one-sided rows become upper-bounded only (the
    // interior point's loops over upper bounds), the same optimum and active bounds swapped
    const auto negated = interior_point(-p.A, -p.u, -p.l, *ref, "negated rows");
    for (int i = 2; i < m; ++i)
      CHECK(negated[i] == -active[i]);
    // lower bounds only (equalities kept): the loops without upper bounds, against CGAL
    Qp lo = p;
    for (int i = 2; i < m; ++i)
      lo.u[i] = kInf;
    const auto ref_lo = cgal_solve(lo);
    REQUIRE(ref_lo);
    interior_point(lo.A, lo.l, lo.u, *ref_lo, "lower bounds only");
    // infeasible: row 3 also bounded above below its lower bound (through the duplicate)
    Qp bad = p;
    bad.l[m - 2] = -kInf;
    bad.u[m - 2] = p.l[3] - 0.5;
    const DualActiveSetResult h = dual_active_set_qp(bad.P, bad.A, bad.q, bad.l, bad.u);
    CHECK_FALSE(cgal_solve(bad));
    REQUIRE(h.status == QpStatus::infeasible);
    check_farkas(bad, h.farkas);
    // the interior point cannot meet its tolerance on it (no certificate: QpSolver then
    // falls back to the dual method)
    InteriorPointQp ipm(p.P, p.A, eq);
    const InteriorPointResult rb = ipm.solve(bad.q, bad.l, bad.u);
    INFO("infeasible: " << rb.iterations << " iterations, error " << rb.error << ", a x "
                        << (bad.A * rb.x)[3] << " l3 " << bad.l[3] << " u(m-2) " << bad.u[m - 2]);
    CHECK(rb.status == QpStatus::not_converged);
  }
}

namespace {

// A random sparse QP with a diagonal P: `per_row` random entries in each of 3n rows, the
// first `equalities` rows equalities, every third row two-sided, the others one-sided, all
// met by a random x0
Qp random_diagonal_qp(std::mt19937& rng, int n, int per_row, int equalities) {
  std::normal_distribution<double> N(0, 1);
  std::uniform_real_distribution<double> U(0.1, 1);
  const int m = 3 * n;
  Qp p;
  Vec pd(n);
  for (int j = 0; j < n; ++j)
    pd[j] = 0.5 + U(rng);
  p.P = SpMat(pd.asDiagonal());
  std::vector<Eigen::Triplet<double>> tr;
  for (int i = 0; i < m; ++i)
    for (int k = 0; k < per_row; ++k)
      tr.emplace_back(i, int(rng() % n), N(rng));
  p.A.resize(m, n);
  p.A.setFromTriplets(tr.begin(), tr.end());
  Vec x0(n);
  p.q.resize(n);
  for (int j = 0; j < n; ++j) {
    x0[j] = N(rng);
    p.q[j] = 4 * N(rng);
  }
  const Vec ax = p.A * x0;  // x0 is feasible
  p.l.resize(m);
  p.u.resize(m);
  for (int i = 0; i < m; ++i) {
    p.l[i] = i < equalities ? ax[i] : ax[i] - U(rng);
    p.u[i] = i < equalities ? ax[i] : i % 3 == 0 ? ax[i] + U(rng) : kInf;
  }
  return p;
}

// The optimum's active rows from CGAL's x (random data: strictly complementary): equality
// rows 2, rows at a bound to 1e-9 -1 / +1, the rest 0
std::vector<signed char> optimum_rows(const Qp& p, const Vec& x) {
  const Vec ax = p.A * x;
  std::vector<signed char> rows(std::size_t(ax.size()), 0);
  for (int i = 0; i < int(ax.size()); ++i)
    rows[i] = p.l[i] == p.u[i]                  ? 2
              : std::abs(ax[i] - p.l[i]) < 1e-9 ? -1
              : std::abs(ax[i] - p.u[i]) < 1e-9 ? 1
                                                : 0;
  return rows;
}

}  // namespace

TEST_CASE(
    "qp: warm starts by the Schur-complement active-set method agree with CGAL on random sparse "
    "QPs with a diagonal P, from active sets far from and close to the answer",
    "[qp][schur]") {
  // diagonal P, sparse rows (one-sided, two-sided, equalities); warm starts: the optimum's
  // active set with k rows flipped, and the empty set (all rows to bring in)
  std::mt19937 rng(23);
  int schur = 0, starts = 0;
  for (int trial = 0; trial < 8; ++trial) {
    const int n = 12 + 4 * trial, m = 3 * n;
    const Qp p = random_diagonal_qp(rng, n, 3, 1);
    INFO("trial " << trial << ": n " << n << ", m " << m);
    const auto ref = cgal_solve(p);
    REQUIRE(ref);
    QpSolver solver(p.P, p.A);
    const QpSolution cold = solver.solve(p.q, p.l, p.u);
    REQUIRE(cold.status == QpStatus::solved);
    for (int flips : {0, 2, 6, m}) {
      std::vector<signed char> warm = cold.active;
      if (flips == m) {
        std::fill(warm.begin(), warm.end(), 0);
      } else {
        for (int k = 0; k < flips; ++k) {
          const int i = 1 + int(rng() % (m - 1));
          warm[i] = warm[i] ? 0 : p.u[i] < kInf && rng() % 2 ? 1 : -1;
        }
      }
      const QpSolution s = solver.solve(p.q, p.l, p.u, &warm);
      INFO(flips << " rows flipped: " << s.method << ", " << s.schur_steps << " Schur steps");
      REQUIRE(s.status == QpStatus::solved);
      ++starts;
      schur += s.method == "schur-active-set";
      for (int j = 0; j < n; ++j)
        CHECK(s.x[j] == Approx((*ref)[j]).margin(1e-8));
      CHECK(s.kkt_residual < 1e-9);
      CHECK(s.max_violation < 1e-9);
      // the answer's bits do not depend on the start
      CHECK(s.active == cold.active);
      CHECK(s.x == cold.x);
    }
  }
  // the warm starts ran the Schur-complement method, not the fallbacks (every one of them
  // when it works; a broken method would fall back and still be right)
  CHECK(schur == starts);
}

TEST_CASE(
    "qp: the Schur-complement method refactorizing at every batch's set finds CGAL's active "
    "set along the same iterates as bordering every row",
    "[qp][schur]") {
  // max_batch_border only chooses how a batch's set is factorized (G_S0 anew, or the border of
  // the kept one): from the empty set both must take the same steps to the optimum's rows
  std::mt19937 rng(41);
  int refactored_batches = 0;
  for (int trial = 0; trial < 6; ++trial) {
    const int n = 16 + 6 * trial, m = 3 * n;
    const Qp p = random_diagonal_qp(rng, n, 3, 1);
    INFO("trial " << trial << ": n " << n << ", m " << m);
    const auto ref = cgal_solve(p);
    REQUIRE(ref);
    const std::vector<signed char> truth = optimum_rows(p, *ref);
    const Vec pd = p.P.diagonal();
    std::vector<signed char> act[2];
    SchurActiveSetStats st[2];
    for (int k = 0; k < 2; ++k) {
      SchurActiveSetOptions o;
      o.max_batch_iterations = 12;
      o.max_batch_border = k == 0 ? 0 : m;
      SchurActiveSet schur(p.A, pd, o);
      act[k].assign(std::size_t(m), 0);
      act[k][0] = 2;  // the equality row
      REQUIRE(schur.solve(p.q, p.l, p.u, 1e-9, act[k], st[k]));
      CHECK(act[k] == truth);
    }
    CHECK(st[0].batch_iterations == st[1].batch_iterations);
    CHECK(st[0].dual_steps == st[1].dual_steps);
    CHECK(st[0].refactorizations >= st[1].refactorizations);
    refactored_batches += st[0].refactorizations - st[1].refactorizations;
  }
  CHECK(refactored_batches > 0);  // the refactorizing path ran
}

TEST_CASE(
    "qp: the Schur-complement method's block dual steps find CGAL's active set in fewer steps "
    "than single Goldfarb-Idnani steps",
    "[qp][schur]") {
  // no primal-dual batch: from the empty set every row comes in by dual steps, all violated
  // rows at once (block_dual_steps) or one at a time; both must end at the optimum's rows
  std::mt19937 rng(43);
  int steps[2] = {0, 0}, fewer = 0;
  for (int trial = 0; trial < 8; ++trial) {
    const int n = 20 + 8 * trial, m = 3 * n;
    const Qp p = random_diagonal_qp(rng, n, 3, 1);
    INFO("trial " << trial << ": n " << n << ", m " << m);
    const auto ref = cgal_solve(p);
    REQUIRE(ref);
    const std::vector<signed char> truth = optimum_rows(p, *ref);
    SchurActiveSetStats st[2];
    for (int k = 0; k < 2; ++k) {
      SchurActiveSetOptions o;
      o.max_batch_iterations = 0;
      o.block_dual_steps = k == 0;
      SchurActiveSet schur(p.A, p.P.diagonal(), o);
      std::vector<signed char> act(std::size_t(m), 0);
      act[0] = 2;  // the equality row
      REQUIRE(schur.solve(p.q, p.l, p.u, 1e-9, act, st[k]));
      CHECK(act == truth);
      steps[k] += st[k].dual_steps;
    }
    fewer += st[0].dual_steps < st[1].dual_steps;
  }
  INFO("dual steps: block " << steps[0] << ", single " << steps[1]);
  CHECK(steps[0] < steps[1]);
  CHECK(fewer >= 4);
}

TEST_CASE(
    "qp: the interior point stopped at its identified active set (Tapia indicators) names the "
    "optimum's rows as CGAL's exact solution has them, in fewer iterations",
    "[qp]") {
  // random sparse QPs with a diagonal P: one-sided, two-sided and equality rows
  std::mt19937 rng(31);
  int identified = 0, saved = 0;
  const int trials = 10;
  for (int trial = 0; trial < trials; ++trial) {
    const int n = 12 + 3 * trial, m = 3 * n;
    const Qp p = random_diagonal_qp(rng, n, 4, 2);
    std::vector<bool> eq(m, false);
    eq[0] = eq[1] = true;
    const auto ref = cgal_solve(p);
    REQUIRE(ref);
    // the optimum's active set from the exact solution (random data: strictly complementary)
    const Vec ar = p.A * *ref;
    std::vector<signed char> exact(m, 0);
    for (int i = 0; i < m; ++i)
      exact[i] = eq[i]                             ? 2
                 : std::abs(ar[i] - p.l[i]) < 1e-9 ? -1
                 : std::abs(ar[i] - p.u[i]) < 1e-9 ? 1
                                                   : 0;
    InteriorPointQp ipm(p.P, p.A, eq);
    const InteriorPointResult full = ipm.solve(p.q, p.l, p.u);
    const InteriorPointResult early = ipm.solve(p.q, p.l, p.u, 80, 1e-8, 1e-6, 1e-5);
    INFO("trial " << trial << " (n " << n << "): " << full.iterations << " iterations to 1e-8, "
                  << early.iterations << " to the identified set (error " << early.error << ")");
    REQUIRE(full.status == QpStatus::solved);
    REQUIRE(early.status == QpStatus::solved);
    CHECK(full.active == exact);
    CHECK(early.active == exact);
    CHECK(early.iterations <= full.iterations);
    if (early.identified) {
      ++identified;
      CHECK(early.error <= 1e-5);
      saved += full.iterations - early.iterations;
    }
    // offered to a caller that declines it (its polish failed): offered once, then the run
    // to the tolerance, as without it
    int offers = 0;
    const InteriorPointResult declined =
        ipm.solve(p.q, p.l, p.u, 80, 1e-8, 1e-6, 1e-5, [&](const std::vector<signed char>& a) {
          ++offers;
          CHECK(a == exact);
          return false;
        });
    CHECK(offers == int(early.identified));
    CHECK_FALSE(declined.identified);
    CHECK(declined.iterations == full.iterations);
    CHECK(declined.x == full.x);
  }
  // stopped early on most problems (the others met 1e-8 first), saving iterations
  CHECK(identified >= trials / 2);
  CHECK(saved >= identified);
}

TEST_CASE(
    "qp: QPEdit's cold solve from the interior point's identified active set gives the bits of "
    "the interior point run to its tolerance, in fewer iterations",
    "[qp]") {
  // bench_processing qprand's set-up: random edits +-0.004 of a 758-vertex zero-weight grid
  const PointSet ps = setups::sec5_grid();
  const Triangulation t = regular_triangulation(ps, VertexData<double>(ps.size(), 0.0));
  const PowerDiagram d = power_dual(t);
  QpEditOptions o;
  o.epsilon = 1e-3;
  QpEditOptions full = o;
  full.qp.interior_point_identify = 0;
  for (std::uint64_t seed : {1, 2, 3}) {
    const VertexData<double> w_hat = random_weights(ps.size(), -0.004, 0.004, seed);
    const QpEditResult a = qp_edit(d, w_hat, o), b = qp_edit(d, w_hat, full);
    INFO("seed " << seed << ": interior-point iterations " << a.qp.interior_point_iterations
                 << " (identified) vs " << b.qp.interior_point_iterations << "; active-set "
                 << a.qp.active_set_iterations << " vs " << b.qp.active_set_iterations);
    CHECK(a.qp.method == "interior-point+active-set");
    CHECK(a.triangulation.weights == b.triangulation.weights);
    CHECK(a.active_edges == b.active_edges);
    CHECK(a.qp.interior_point_iterations < b.qp.interior_point_iterations);
    CHECK(a.qp.factorizations < b.qp.factorizations);
  }
}

TEST_CASE("qp: the interior point on degenerate shapes: no rows, free rows, only equalities",
          "[qp]") {
  // P = diag(1, 2, 4), q = (-1, -2, 4): unconstrained minimum x = (1, 1, -1)
  SpMat P(3, 3);
  P.insert(0, 0) = 1;
  P.insert(1, 1) = 2;
  P.insert(2, 2) = 4;
  const Vec q = (Vec(3) << -1, -2, 4).finished();
  {  // m = 0
    SpMat A(0, 3);
    InteriorPointQp ipm(P, A, {});
    const InteriorPointResult r = ipm.solve(q, Vec(0), Vec(0));
    REQUIRE(r.status == QpStatus::solved);
    CHECK((r.x - Vec::Constant(3, 1.0).cwiseProduct((Vec(3) << 1, 1, -1).finished())).norm() <
          1e-9);
  }
  {  // a free row, an equality x0 + x1 = 1 and a bound x2 >= 0
    SpMat A(3, 3);
    A.insert(0, 0) = 1;
    A.insert(0, 2) = 1;  // free: -inf <= x0 + x2 <= inf
    A.insert(1, 0) = 1;
    A.insert(1, 1) = 1;
    A.insert(2, 2) = 1;
    const Vec l = (Vec(3) << -kInf, 1, 0).finished(), u = (Vec(3) << kInf, 1, kInf).finished();
    InteriorPointQp ipm(P, A, {false, true, false});
    const InteriorPointResult r = ipm.solve(q, l, u);
    REQUIRE(r.status == QpStatus::solved);
    // by hand: x2 = 0 (bound active), min (x0-1)^2/2 + (x1-1)^2 s.t. x0 + x1 = 1 -> x0 = 1/3,
    // x1 = 2/3
    CHECK(r.x[0] == Approx(1.0 / 3).margin(1e-8));
    CHECK(r.x[1] == Approx(2.0 / 3).margin(1e-8));
    CHECK(r.x[2] == Approx(0.0).margin(1e-8));
    CHECK(r.active[0] == 0);
    CHECK(r.active[1] == 2);
    CHECK(r.active[2] == -1);
    // a declared equality with l != u is a clear error
    CHECK_THROWS_WITH(ipm.solve(q, l, (Vec(3) << kInf, 2, kInf).finished()),
                      Catch::Contains("declared an equality"));
  }
  {  // only equalities: x0 = 2, x1 - x2 = 0
    SpMat A(2, 3);
    A.insert(0, 0) = 1;
    A.insert(1, 1) = 1;
    A.insert(1, 2) = -1;
    const Vec b = (Vec(2) << 2, 0).finished();
    InteriorPointQp ipm(P, A, {true, true});
    const InteriorPointResult r = ipm.solve(q, b, b);
    REQUIRE(r.status == QpStatus::solved);
    // x1 = x2 = t minimizing t^2 + 2 t^2 - 2t + 4t -> t = -1/3
    CHECK(r.x[0] == Approx(2.0).margin(1e-8));
    CHECK(r.x[1] == Approx(-1.0 / 3).margin(1e-8));
    CHECK(r.x[2] == Approx(-1.0 / 3).margin(1e-8));
  }
}

// M(d) = P + 1e-3 I + A^T diag(d) A factorized and solved by QpNormalMatrix, against a dense
// LDL^T of it
static void check_normal_solve(QpNormalMatrix& M, const SpMat& P, const SpMat& A, const Vec& d,
                               std::mt19937& rng) {
  std::normal_distribution<double> N(0, 1);
  const int n = int(P.rows());
  REQUIRE(M.factorize(d, 1e-3));
  const Eigen::MatrixXd dense =
      Eigen::MatrixXd(P) + 1e-3 * Eigen::MatrixXd::Identity(n, n) +
      Eigen::MatrixXd(A).transpose() * d.asDiagonal() * Eigen::MatrixXd(A);
  Vec b(n);
  for (int j = 0; j < n; ++j)
    b[j] = N(rng);
  const Vec x = M.solve(b), ref = dense.ldlt().solve(b);
  CHECK((dense * x - b).norm() <= 1e-9 * b.norm() * (1 + dense.norm()));
  CHECK((x - ref).norm() <= 1e-6 * ref.norm());
}

// the same for a new QpNormalMatrix(P, A) and row weights over 8 orders of magnitude, some
// absent; returns the factor's shape
static QpNormalMatrix::Shape check_normal_matrix(const SpMat& P, const SpMat& A,
                                                 std::mt19937& rng) {
  std::uniform_real_distribution<double> U(0, 1);
  QpNormalMatrix M(P, A);
  for (int trial = 0; trial < 2; ++trial) {
    Vec d(A.rows());
    for (int i = 0; i < d.size(); ++i)
      d[i] = i % 6 == 0 ? 0.0 : std::pow(10.0, 8 * U(rng) - 4);
    check_normal_solve(M, P, A, d, rng);
  }
  return M.shape();
}

TEST_CASE("qp: the normal matrix's own LDL^T solves P + shift I + A^T diag(d) A like a dense one",
          "[qp]") {
  std::mt19937 rng(5);
  std::normal_distribution<double> N(0, 1);
  std::uniform_real_distribution<double> U(0, 1);
  const int n = 60, m = 150;
  std::vector<Eigen::Triplet<double>> tp, ta;
  for (int j = 0; j < n; ++j) {
    tp.emplace_back(j, j, 2 + U(rng));
    if (j + 1 < n) {
      const double o = 0.3 * N(rng);
      tp.emplace_back(j + 1, j, o);
      tp.emplace_back(j, j + 1, o);
    }
  }
  for (int i = 0; i < m; ++i)
    for (int k = 0; k < 4; ++k)
      ta.emplace_back(i, int(U(rng) * n) % n, N(rng));
  SpMat P(n, n), A(m, n);
  P.setFromTriplets(tp.begin(), tp.end());
  A.setFromTriplets(ta.begin(), ta.end());
  QpNormalMatrix M(P, A);
  for (int trial = 0; trial < 3; ++trial) {
    Vec d(m);
    for (int i = 0; i < m; ++i)  // zeros, ordinary and huge weights (active rows, 1/delta)
      d[i] = i % 5 == 0 ? 0.0 : i % 7 == 0 ? 1e9 : U(rng);
    check_normal_solve(M, P, A, d, rng);
  }
  // not positive definite: a negative weight larger than P's diagonal
  Vec bad = Vec::Zero(m);
  bad[3] = -1e6;
  CHECK_FALSE(M.factorize(bad, 0.0));
  // and it recovers on the next factorization
  REQUIRE(M.factorize(Vec::Zero(m), 0.0));
  const Vec b = Vec::Ones(n);
  CHECK((Eigen::MatrixXd(P) * M.solve(b) - b).norm() < 1e-12 * n);
}

// QPEdit's shape on a k x k grid of cells: *1 rows couple the vertices of two triangles,
// segment rows a vertex of the first row and the offset variable (the last one, k^2 + 1
// unknowns)
static SpMat grid_with_offset(int k, std::mt19937& rng) {
  const int n = k * k + 1;
  std::vector<Eigen::Triplet<double>> t;
  int row = setups::grid_cell_rows(k, rng, t);
  for (int j = 0; j < k; ++j, ++row) {
    t.emplace_back(row, j, -0.5);
    t.emplace_back(row, n - 1, -1.0);
  }
  SpMat A(row, n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

TEST_CASE("qp: the normal matrix's two-thread factorization gives the one-thread bits", "[qp]") {
  // QPEdit's shape (grid_with_offset) at 30 x 30 and 40 x 40 cells: large enough for the split of
  // the supernodal tree (independent subtrees on two threads, then their ancestors). Every
  // supernode's arithmetic is the serial loop's: the factor and the solves are the same bits
  // on one thread (two_threads off), on two, and with the split run in turn in a one-thread
  // arena (a subtree that read a supernode of the other group would see it unfactorized
  // there); and they solve M like a dense LDL^T.
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> U(0, 1);
  std::normal_distribution<double> N(0, 1);
  const int k = GENERATE(30, 40), n = k * k + 1;
  const SpMat A = grid_with_offset(k, rng);
  SpMat P(n, n);
  P.setIdentity();
  P *= 2.0;
  QpNormalMatrix two(P, A, true), one(P, A);
  const QpNormalMatrix::Shape s2 = two.shape(), s1 = one.shape();
  REQUIRE(s2.threads == 2);
  CHECK(s1.threads == 1);
  CHECK(s2.work == s1.work);
  CHECK(s1.top_work == s1.work);
  CHECK(s2.top_work < 0.9 * s2.work);
  CHECK(s2.entries == s1.entries);
  tbb::task_arena serial(1);
  for (int trial = 0; trial < 3; ++trial) {
    Vec d(A.rows()), b(n);
    for (int i = 0; i < d.size(); ++i)
      d[i] = i % 6 == 0 ? 0.0 : std::pow(10.0, 8 * U(rng) - 4);
    for (int j = 0; j < n; ++j)
      b[j] = N(rng);
    REQUIRE(one.factorize(d, 1e-9));
    const Vec x1 = one.solve(b);
    REQUIRE(two.factorize(d, 1e-9));
    const Vec x2 = two.solve(b);
    CHECK((x2.array() == x1.array()).all());
    bool ok = false;
    serial.execute([&] { ok = two.factorize(d, 1e-9); });
    REQUIRE(ok);
    CHECK((two.solve(b).array() == x1.array()).all());
    if (trial == 0) check_normal_solve(two, P, A, d, rng);
  }
  // and QpSolver's answer (interior point, then the active-set finish) with the option on
  // is the same bytes as with it off
  Vec q(n), l(A.rows()), u = Vec::Constant(A.rows(), std::numeric_limits<double>::infinity());
  for (int j = 0; j < n; ++j)
    q[j] = N(rng);
  for (int i = 0; i < l.size(); ++i)
    l[i] = 0.5 * N(rng);
  QpOptions o1, o2;
  o2.two_thread_factorization = true;
  const QpSolution a = QpSolver(P, A, o1).solve(q, l, u), b = QpSolver(P, A, o2).solve(q, l, u);
  REQUIRE(a.status == QpStatus::solved);
  CHECK(a.factorizations > 2);
  CHECK((a.x.array() == b.x.array()).all());
  CHECK(a.active == b.active);
}

TEST_CASE("qp: the normal matrix's supernodal LDL^T on mesh-shaped, dense and trivial patterns",
          "[qp]") {
  std::mt19937 rng(11);
  std::normal_distribution<double> N(0, 1);
  const auto identity = [](int n) {
    SpMat P(n, n);
    P.setIdentity();
    return SpMat(2.0 * P);
  };
  SECTION("grids: rows on the four corners of each cell, one offset on the boundary") {
    // QPEdit's shape: *1 rows couple the vertices of two triangles, segment rows a vertex and
    // the offset variable (the last one), so L has many small and a few wide supernodes
    const int k = GENERATE(20, 40), n = k * k + 1;
    const QpNormalMatrix::Shape shape =
        check_normal_matrix(identity(n), grid_with_offset(k, rng), rng);
    // what the test is for: descendants updating merged supernodes (at 40 x 40 one wider
    // than 16 columns, the relaxed rule's third threshold)
    CHECK(shape.updates > 2 * shape.supernodes);
    CHECK(shape.widest > (k == 20 ? 4 : 16));
    CHECK(shape.entries > n * 5);
  }
  SECTION("a dense row makes M dense: one supernode") {
    const int n = 70, m = 30;
    std::vector<Eigen::Triplet<double>> t;
    for (int c = 0; c < n; ++c)
      t.emplace_back(0, c, N(rng));
    for (int i = 1; i < m; ++i)
      t.emplace_back(i, (7 * i) % n, N(rng));
    SpMat A(m, n);
    A.setFromTriplets(t.begin(), t.end());
    check_normal_matrix(identity(n), A, rng);
  }
  SECTION("no rows, empty rows, a single unknown, none") {
    check_normal_matrix(identity(25), SpMat(0, 25), rng);
    SpMat E(4, 25);
    E.insert(2, 3) = 1;
    check_normal_matrix(identity(25), E, rng);
    SpMat A(2, 1);
    A.insert(0, 0) = 3;
    A.insert(1, 0) = -1;
    check_normal_matrix(identity(1), A, rng);
    QpNormalMatrix none(SpMat(0, 0), SpMat(3, 0));
    REQUIRE(none.factorize(Vec::Zero(3), 1.0));
    CHECK(none.solve(Vec(0)).size() == 0);
    CHECK_THROWS_AS(none.factorize(Vec::Zero(2), 1.0), GeometryError);
  }
}
