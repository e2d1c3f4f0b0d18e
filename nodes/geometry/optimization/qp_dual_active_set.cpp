// Goldfarb-Idnani dual active-set QP method (see qp_dual_active_set.hpp).
#include "geometry/optimization/qp_dual_active_set.hpp"

#include <cmath>
#include <limits>

#include "geometry/core/types.hpp"

namespace vaultgraph::geometry {

using Vec = Eigen::VectorXd;
using Mat = Eigen::MatrixXd;
using SpMat = Eigen::SparseMatrix<double>;
using RowSpMat = Eigen::SparseMatrix<double, Eigen::RowMajor>;

namespace {

// An active constraint c^T x >= b with c = sigma A_i, b = sigma l_i (sigma = +1) or -u_i
// (sigma = -1); equalities are never dropped.
struct Active {
  int row;
  int sigma;
  bool equality;
};

struct State {
  int n = 0, m = 0, q = 0;
  RowSpMat A;
  Vec l, u;
  Mat J, R;                       // J = L^-T Q, R: q x q upper triangular in the top-left corner
  Vec x, mult;                    // mult: multipliers of the active rows (>= 0 for inequalities)
  std::vector<Active> act;        // q entries
  std::vector<signed char> side;  // per row: 0, -1 (lower active), +1 (upper), 2 equality

  double bound(int row, int sigma) const { return sigma > 0 ? l[row] : -u[row]; }
  double slack(int row, int sigma) const { return sigma * A.row(row).dot(x) - bound(row, sigma); }

  // d = J^T c for c = sigma A_row
  Vec project(int row, int sigma) const {
    Vec d = Vec::Zero(n);
    for (RowSpMat::InnerIterator it(A, row); it; ++it)
      d += (sigma * it.value()) * J.row(it.col()).transpose();
    return d;
  }

  // Adds the row with d = J^T c: one Householder reflection of J's last n - q columns.
  void add(const Active& a, double multiplier, const Vec& d) {
    const int k = n - q;
    const double nd = d.tail(k).norm();
    double alpha = d[q];
    if (k > 1) {
      alpha = d[q] > 0 ? -nd : nd;
      Vec v = d.tail(k);
      v[0] -= alpha;
      const double vv = v.squaredNorm();
      if (vv > 0) {
        const Vec w = J.rightCols(k) * v;
        J.rightCols(k).noalias() -= (2.0 / vv) * w * v.transpose();
      }
    }
    R.col(q).head(q) = d.head(q);
    R(q, q) = alpha;
    act.push_back(a);
    mult.conservativeResize(q + 1);
    mult[q] = multiplier;
    side[a.row] = a.equality ? 2 : a.sigma > 0 ? -1 : 1;
    ++q;
  }

  // Drops active entry k: its column leaves R, Givens rotations restore the triangle.
  void drop(int k) {
    side[act[k].row] = 0;
    for (int j = k; j + 1 < q; ++j) {
      R.col(j).head(q) = R.col(j + 1).head(q);
      mult[j] = mult[j + 1];
    }
    act.erase(act.begin() + k);
    --q;
    mult.conservativeResize(q);
    for (int j = k; j < q; ++j) {
      const double a = R(j, j), b = R(j + 1, j);
      const double h = std::hypot(a, b);
      if (h == 0) continue;
      const double c = a / h, s = b / h;
      for (int col = j; col < q; ++col) {
        const double r0 = R(j, col), r1 = R(j + 1, col);
        R(j, col) = c * r0 + s * r1;
        R(j + 1, col) = -s * r0 + c * r1;
      }
      R(j + 1, j) = 0;
      const Vec j0 = J.col(j), j1 = J.col(j + 1);
      J.col(j) = c * j0 + s * j1;
      J.col(j + 1) = -s * j0 + c * j1;
    }
  }
};

}  // namespace

DualActiveSetFactor dual_active_set_factor(const SpMat& P) {
  const int n = int(P.rows());
  if (P.cols() != n) throw GeometryError("dual_active_set_qp: P is not square");
  bool diagonal = true;
  for (int j = 0; j < P.outerSize() && diagonal; ++j)
    for (SpMat::InnerIterator it(P, j); it; ++it)
      if (it.row() != j && it.value() != 0) diagonal = false;
  DualActiveSetFactor f;
  if (diagonal) {
    f.diagonal = Vec(P.diagonal());
    if (!(f.diagonal.minCoeff() > 0))
      throw GeometryError("dual_active_set_qp: P is not positive definite");
    f.J0 = f.diagonal.cwiseSqrt().cwiseInverse().asDiagonal();
  } else {
    f.llt.emplace(Mat(P));
    if (f.llt->info() != Eigen::Success)
      throw GeometryError("dual_active_set_qp: P is not positive definite");
    f.J0 = f.llt->matrixL().solve(Mat::Identity(n, n)).transpose();
  }
  return f;
}

Vec DualActiveSetFactor::solve(const Vec& b) const {
  return diagonal.size() ? Vec(b.cwiseQuotient(diagonal)) : Vec(llt->solve(b));
}

DualActiveSetResult dual_active_set_qp(const SpMat& P, const SpMat& A, const Vec& q, const Vec& l,
                                       const Vec& u, const DualActiveSetOptions& o) {
  return dual_active_set_qp(dual_active_set_factor(P), A, q, l, u, o);
}

DualActiveSetResult dual_active_set_qp(const DualActiveSetFactor& F, const SpMat& A, const Vec& q,
                                       const Vec& l, const Vec& u, const DualActiveSetOptions& o) {
  const int n = int(F.J0.rows()), m = int(A.rows());
  if (A.cols() != n || q.size() != n || l.size() != m || u.size() != m)
    throw GeometryError("dual_active_set_qp: inconsistent sizes (P " + std::to_string(n) + "x" +
                        std::to_string(n) + ", A " + std::to_string(m) + "x" +
                        std::to_string(A.cols()) + ")");
  State S;
  S.n = n;
  S.m = m;
  S.A = A;
  S.l = l;
  S.u = u;
  S.side.assign(m, 0);
  S.R = Mat::Zero(n, n);
  S.J = F.J0;
  S.x = -F.solve(q);

  DualActiveSetResult res;
  const int max_steps = o.max_steps > 0 ? o.max_steps : 10 * (m + n);
  auto tol = [&](int row, int sigma) {
    return o.feasibility * std::max(1.0, std::abs(S.bound(row, sigma)));
  };

  // Brings row p (c = sigma A_p) to its bound by full and partial steps. Returns false when
  // infeasible (res.farkas set) or out of steps.
  auto enter = [&](Active p) -> bool {
    double up = 0;  // multiplier of p
    while (true) {
      if (++res.steps > max_steps) return false;
      const double s = S.slack(p.row, p.sigma);
      if (s >= 0 && up == 0) return true;  // nothing to add
      const Vec d = S.project(p.row, p.sigma);
      const int k = n - S.q;
      const double nd2 = k > 0 ? d.tail(k).norm() : 0.0;
      const bool dependent = nd2 <= o.dependence * d.norm();
      Vec r = Vec::Zero(S.q);
      if (S.q) r = S.R.topLeftCorner(S.q, S.q).triangularView<Eigen::Upper>().solve(d.head(S.q));
      // dual step limit: the first inequality multiplier to reach zero
      double t1 = std::numeric_limits<double>::infinity();
      int drop = -1;
      for (int j = 0; j < S.q; ++j)
        if (!S.act[j].equality && r[j] > 0 && S.mult[j] / r[j] < t1) {
          t1 = S.mult[j] / r[j];
          drop = j;
        }
      if (dependent && drop < 0) {
        // c_p = sum_j r_j c_j with r_j <= 0 on inequalities, and c_p^T x < b_p: Farkas
        res.status = QpStatus::infeasible;
        res.farkas = Vec::Zero(m);
        res.farkas[p.row] -= p.sigma;  // lambda_p = 1, f = -lambda sigma
        for (int j = 0; j < S.q; ++j)
          res.farkas[S.act[j].row] -= -r[j] * S.act[j].sigma;
        return false;
      }
      // primal step to the bound (a rounding-level positive slack: a zero step)
      const double t2 =
          dependent ? std::numeric_limits<double>::infinity() : std::max(0.0, -s / (nd2 * nd2));
      const double t = std::min(t1, t2);
      if (!dependent) S.x += t * (S.J.rightCols(k) * d.tail(k));
      if (S.q) S.mult -= t * r;
      up += t;
      if (t2 <= t1) {
        S.add(p, up, d);
        return true;
      }
      S.mult[drop] = 0;
      S.drop(drop);
      ++res.drops;
    }
  };

  bool ok = true;
  // equalities first, each oriented so that it is violated (or skipped when redundant)
  for (int i = 0; i < m && ok; ++i) {
    if (l[i] != u[i]) continue;
    const double ax = S.A.row(i).dot(S.x);
    Active p{i, ax > l[i] ? -1 : 1, true};
    if (std::abs(ax - l[i]) <= tol(i, 1)) {
      // satisfied: add it anyway when its normal is independent (it must stay satisfied)
      const Vec d = S.project(p.row, p.sigma);
      const int k = n - S.q;
      if (k > 0 && d.tail(k).norm() > o.dependence * d.norm()) S.add(p, 0.0, d);
      continue;
    }
    ok = enter(p);
  }
  // then the most violated inequality, until none is
  while (ok) {
    const Vec Ax = S.A * S.x;
    double worst = 0;
    Active p{-1, 1, false};
    for (int i = 0; i < m; ++i) {
      if (S.side[i] != 0) continue;
      const double vl = l[i] - Ax[i], vu = Ax[i] - u[i];
      if (vl > tol(i, 1) && vl / tol(i, 1) > worst) {
        worst = vl / tol(i, 1);
        p = {i, 1, false};
      }
      if (vu > tol(i, -1) && vu / tol(i, -1) > worst) {
        worst = vu / tol(i, -1);
        p = {i, -1, false};
      }
    }
    if (p.row < 0) {
      res.status = QpStatus::solved;
      break;
    }
    ok = enter(p);
  }
  res.x = S.x;
  res.y = Vec::Zero(m);
  for (int j = 0; j < S.q; ++j)
    res.y[S.act[j].row] =
        -S.act[j].sigma * (S.act[j].equality ? S.mult[j] : std::max(0.0, S.mult[j]));
  res.active = S.side;
  if (res.status == QpStatus::infeasible) {
    const Vec& f = res.farkas;
    double margin = 0;
    for (int i = 0; i < m; ++i)
      margin -= f[i] > 0 ? f[i] * u[i] : f[i] < 0 ? f[i] * l[i] : 0.0;
    res.farkas_margin = margin;
    const double fn = f.lpNorm<Eigen::Infinity>();
    res.farkas_residual = fn > 0 ? (A.transpose() * f).lpNorm<Eigen::Infinity>() / fn : 0.0;
    // an unverifiable certificate (rounding) is no proof
    if (!(margin > 0) || !(res.farkas_residual <= 1e-8)) res.status = QpStatus::not_converged;
  }
  return res;
}

}  // namespace vaultgraph::geometry
