// QPEdit (Eq. 15) against Ipopt (an interior-point solver, independent of ours), at the size
// of the paper's Sec. 5 inset (~758 vertices). Built only when Ipopt is found
// (Debian: coinor-libipopt-dev).
#include <IpStdCInterface.h>

#include <catch2/catch.hpp>
#include <cmath>

#include "geometry/hodge_star_linear.hpp"
#include "geometry/qp_edit.hpp"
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

}  // namespace

TEST_CASE("qp: QPEdit agrees with Ipopt to 1e-6 at 756 vertices", "[qp][ipopt]") {
  const PointSet ps = [] {
    LayoutParams lp;
    lp.layout = Layout::jittered_grid;
    lp.nx = 27;
    lp.ny = 28;
    lp.seed = 5;
    return make_point_set(Domain::rectangle(0, 0, 1, 1), lp);
  }();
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

  const HodgeStarLinear hs = hodge_star_linear(t.points, d.topology);
  const Eigen::SparseMatrix<double, Eigen::RowMajor> A = hs.A;
  const int n = int(w_hat.size()), m = int(A.rows());
  std::vector<double> xL(n, -2e19), xU(n, 2e19), gL(m), gU(m, 2e19);
  for (int r = 0; r < m; ++r)
    gL[r] = eps - hs.c0[r];
  IpoptProblem p =
      CreateIpoptProblem(n, xL.data(), xU.data(), m, gL.data(), gU.data(), int(A.nonZeros()), n, 0,
                         eval_f, eval_g, eval_grad_f, eval_jac_g, eval_h);
  AddIpoptNumOption(p, const_cast<char*>("tol"), 1e-12);
  AddIpoptIntOption(p, const_cast<char*>("print_level"), 0);
  AddIpoptStrOption(p, const_cast<char*>("hessian_constant"), const_cast<char*>("yes"));
  AddIpoptStrOption(p, const_cast<char*>("jac_d_constant"), const_cast<char*>("yes"));
  AddIpoptStrOption(p, const_cast<char*>("sb"), const_cast<char*>("yes"));
  std::vector<double> x = t.weights;
  Data data{&A, &w_hat};
  double obj = 0;
  const auto status = IpoptSolve(p, x.data(), nullptr, &obj, nullptr, nullptr, nullptr, &data);
  FreeIpoptProblem(p);
  REQUIRE(status == Solve_Succeeded);
  double worst = 0;
  for (int i = 0; i < n; ++i)
    worst = std::max(worst, std::abs(x[i] - ours.triangulation.weights[i]));
  INFO("max |w_ours - w_ipopt| = " << worst << " (weights ~ " << 8 * h * h << ")");
  CHECK(worst < 1e-6);
}
