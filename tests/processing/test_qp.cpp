// QPEdit (paper Sec. 5, Eq. 15) and the QP solver, against CGAL's exact QP solver (small n),
// the KKT conditions (any n), and Eq. 4 (the affine Hodge star rows).
#include <CGAL/Gmpzf.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>

#include <catch2/catch.hpp>
#include <cmath>

#include "geometry/hodge_star_linear.hpp"
#include "geometry/qp_edit.hpp"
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
