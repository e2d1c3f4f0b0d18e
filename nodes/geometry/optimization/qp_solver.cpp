// Primal-dual active-set QP solver with dual active-set and ADMM fallbacks (see qp_solver.hpp).
#include "geometry/optimization/qp_solver.hpp"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "geometry/core/sparse_slot.hpp"
#include "geometry/core/types.hpp"
#include "geometry/optimization/qp_dual_active_set.hpp"
#include "geometry/optimization/qp_interior_point.hpp"
#include "geometry/optimization/qp_normal_matrix.hpp"
#include "geometry/optimization/qp_schur_active_set.hpp"

namespace vaultgraph::geometry {

using SpMat = Eigen::SparseMatrix<double>;
using Vec = Eigen::VectorXd;
using LDLT = Eigen::SimplicialLDLT<SpMat, Eigen::Lower, Eigen::AMDOrdering<int>>;

struct QpSolver::Impl {
  QpOptions opt;
  int n = 0, m = 0;
  SpMat P, A, At, A_orig, At_orig;
  SpMat K;                   // lower triangle of the KKT matrix
  std::vector<int> a_index;  // K value index of each A nonzero (A's col-major order)
  std::vector<int> a_row;    // row of each A nonzero
  std::vector<double> a_val;
  std::vector<int> diag_index;  // K value index of (n+i, n+i)
  std::vector<int> pdiag_index;
  Vec pdiag;
  bool p_diagonal = false;  // P has no off-diagonal entries
  double delta = 1e-7;
  Vec row_scale_;  // A_i scaled to unit inf-norm: A' = S A, l' = S l, u' = S u, y = S y'
  std::shared_ptr<QpNormalMatrix> normal;     // P + delta I + sum d_i a_i a_i^T, pattern fixed
  std::unique_ptr<DualActiveSetFactor> dual;  // the dual fallback's start, kept for re-solves
  std::unique_ptr<InteriorPointQp> ipm;       // its reduced KKT pattern, kept for re-solves
  std::unique_ptr<SchurActiveSet> schur;      // warm starts: its factorization kept between them

  static int find(const SpMat& M, int r, int c) { return sparse_slot(M, r, c, "QpSolver"); }

  // P's diagonal and the regularization delta
  void init_scales() {
    pdiag = P.diagonal();
    p_diagonal = true;
    for (int j = 0; j < n; ++j)
      for (SpMat::InnerIterator it(P, j); it; ++it)
        p_diagonal = p_diagonal && (it.row() == j || it.value() == 0);
    for (int j = 0; j < n; ++j)
      p_diagonal = p_diagonal && pdiag[j] > 0;
    double scale = 0;
    for (int j = 0; j < n; ++j)
      scale = std::max(scale, std::abs(pdiag[j]));
    delta = 1e-7 * std::max(1.0, scale);
  }

  // The (n + m) augmented KKT pattern, for the ADMM fallback only (built when it first runs).
  void build_augmented() {
    std::vector<Eigen::Triplet<double>> t;
    for (int j = 0; j < n; ++j) {
      t.emplace_back(j, j, 0.0);
      for (SpMat::InnerIterator it(P, j); it; ++it)
        if (it.row() >= j) t.emplace_back(int(it.row()), j, it.value());
    }
    for (int j = 0; j < n; ++j)
      for (SpMat::InnerIterator it(A, j); it; ++it)
        t.emplace_back(n + int(it.row()), j, 0.0);
    for (int i = 0; i < m; ++i)
      t.emplace_back(n + i, n + i, 0.0);
    K.resize(n + m, n + m);
    K.setFromTriplets(t.begin(), t.end());
    K.makeCompressed();
    pdiag_index.resize(n);
    for (int j = 0; j < n; ++j)
      pdiag_index[j] = find(K, j, j);
    for (int j = 0; j < n; ++j)
      for (SpMat::InnerIterator it(A, j); it; ++it) {
        a_index.push_back(find(K, n + int(it.row()), j));
        a_row.push_back(int(it.row()));
        a_val.push_back(it.value());
      }
    diag_index.resize(m);
    for (int i = 0; i < m; ++i)
      diag_index[i] = find(K, n + i, n + i);
  }

  // The regularized KKT system of active set `act` (0 = inactive),
  //   [P + delta I   A_W^T      ] [x]   [f]    rows not in act: -y_i = g_i,
  //   [A_W           -delta I   ] [y] = [g]    so y_i = -g_i,
  // in normal form: x = M^-1 (f + A_W^T g_W / delta), y_W = (A_W x - g_W) / delta with
  // M = P + delta I + A_W^T A_W / delta (QpNormalMatrix, n x n; the pattern is fixed).
  void factorize_active(const std::vector<signed char>& act) {
    Vec d(m);
    for (int i = 0; i < m; ++i)
      d[i] = act[i] ? 1 / delta : 0.0;
    if (!normal->factorize(d, delta)) throw GeometryError("QpSolver: KKT factorization failed");
  }
  Vec regularized_solve(const std::vector<signed char>& act, const Vec& rhs) const {
    Vec gw = Vec::Zero(m);
    for (int i = 0; i < m; ++i)
      if (act[i]) gw[i] = rhs[n + i] / delta;
    Vec s(n + m);
    s.head(n) = normal->solve(rhs.head(n) + At * gw);
    const Vec Ax = A * s.head(n);
    for (int i = 0; i < m; ++i)
      s[n + i] = act[i] ? (Ax[i] - rhs[n + i]) / delta : -rhs[n + i];
    return s;
  }

  // Unregularized KKT product for active set act; Ax = A x on the way.
  Vec kkt_mul(const std::vector<signed char>& act, const Vec& s, Vec& Ax) const {
    const Vec x = s.head(n), y = s.tail(m);
    Vec ya = y, out(n + m);
    for (int i = 0; i < m; ++i)
      if (!act[i]) ya[i] = 0;
    out.head(n) = P * x + At * ya;
    Ax = A * x;
    for (int i = 0; i < m; ++i)
      out[n + i] = act[i] ? Ax[i] : -y[i];
    return out;
  }

  // Equality-constrained solve for active set act; Ax = A x (the refinement's last residual
  // forms it: the same bits as a product of its own).
  void eq_solve(const std::vector<signed char>& act, const Vec& q, const Vec& l, const Vec& u,
                Vec& x, Vec& y, Vec& Ax) {
    factorize_active(act);
    Vec rhs(n + m);
    rhs.head(n) = -q;
    for (int i = 0; i < m; ++i)
      rhs[n + i] = act[i] == -1 ? l[i] : act[i] == 0 ? 0.0 : u[i];
    Vec s = regularized_solve(act, rhs);
    // iterative refinement against the unregularized KKT matrix, until the residual is at
    // 1e-14 or stops halving (its round-off floor, or a nearly singular active set: on the
    // hard Fig. 10 edits 25 refinements used to run for nothing)
    const double rn = std::max(1.0, rhs.lpNorm<Eigen::Infinity>());
    double previous = std::numeric_limits<double>::infinity();
    bool ax_current = false;  // Ax is A times the final x
    for (int k = 0; k < 25; ++k) {
      const Vec res = rhs - kkt_mul(act, s, Ax);
      const double r = res.lpNorm<Eigen::Infinity>();
      if (!(r > 1e-14 * rn) || !(r < 0.5 * previous)) {
        ax_current = true;
        break;
      }
      previous = r;
      s += regularized_solve(act, res);
    }
    if (!s.allFinite()) throw GeometryError("QpSolver: KKT solve is not finite");
    x = s.head(n);
    if (!ax_current) Ax = A * x;
    y = s.tail(m);
    for (int i = 0; i < m; ++i)
      if (!act[i]) y[i] = 0;
  }

  void finish(QpSolution& s, const Vec& q, const Vec& l, const Vec& u) const {
    const Vec Ax = A * s.x;
    s.max_violation = 0;
    for (int i = 0; i < m; ++i)
      s.max_violation = std::max({s.max_violation, l[i] - Ax[i], Ax[i] - u[i]});
    s.kkt_residual = (P * s.x + q + At * s.y).lpNorm<Eigen::Infinity>();
  }

  // max bound violation of x in the caller's (unscaled) rows, relative to max(1, |bounds|)
  double caller_violation(const Vec& x, const Vec& l, const Vec& u) const {
    return caller_violation_ax(A * x, l, u);
  }
  // ... from Ax = A x
  double caller_violation_ax(const Vec& Ax, const Vec& l, const Vec& u) const {
    double v = 0, sc = 1;
    for (int i = 0; i < m; ++i) {
      v = std::max({v, (l[i] - Ax[i]) / row_scale_[i], (Ax[i] - u[i]) / row_scale_[i]});
      if (std::isfinite(l[i])) sc = std::max(sc, std::abs(l[i] / row_scale_[i]));
      if (std::isfinite(u[i])) sc = std::max(sc, std::abs(u[i] / row_scale_[i]));
    }
    return v / sc;
  }

  double row_scale(const Vec& l, const Vec& u) const {
    double sc = 1;
    for (int i = 0; i < m; ++i) {
      if (std::isfinite(l[i])) sc = std::max(sc, std::abs(l[i]));
      if (std::isfinite(u[i])) sc = std::max(sc, std::abs(u[i]));
    }
    return sc;
  }

  // Primal-dual active set iteration from `act`. Returns true when it converged.
  // `first_changes`: give up when the first iteration changes more rows than this (a start
  // that far from the answer costs a factorization per iteration and rarely converges).
  // Ax: A s.x on return.
  bool active_set(std::vector<signed char>& act, const Vec& q, const Vec& l, const Vec& u,
                  QpSolution& s, Vec& Ax, int max_iterations, int patience,
                  int first_changes = std::numeric_limits<int>::max()) {
    const double tol = opt.tolerance * row_scale(l, u);
    std::set<std::vector<signed char>> seen;
    int best = std::numeric_limits<int>::max(), since_best = 0;
    for (int it = 0; it < max_iterations; ++it) {
      ++s.active_set_iterations;
      ++s.factorizations;
      eq_solve(act, q, l, u, s.x, s.y, Ax);
      double ytol = 0;
      for (int i = 0; i < m; ++i)
        ytol = std::max(ytol, std::abs(s.y[i]));
      ytol = 1e-12 * std::max(1.0, ytol);
      std::vector<signed char> next = act;
      for (int i = 0; i < m; ++i) {
        if (act[i] == 2) continue;
        if (act[i] == -1 && s.y[i] > ytol) next[i] = 0;
        if (act[i] == 1 && s.y[i] < -ytol) next[i] = 0;
        if (act[i] == 0) {
          if (Ax[i] < l[i] - tol)
            next[i] = -1;
          else if (Ax[i] > u[i] + tol)
            next[i] = 1;
        }
      }
      if (next == act) return true;
      if (!seen.insert(act).second) return false;  // cycle
      // no progress: the number of rows changing (violated or of the wrong sign) has not
      // reached a new low for `patience` iterations (easy edits shrink it every iteration;
      // on the hard Fig. 10 edits it grows from the first: 208, 346, 523 changes)
      int changes = 0;
      for (int i = 0; i < m; ++i)
        changes += next[i] != act[i];
      if (it == 0 && changes > first_changes) return false;
      if (changes < best)
        best = changes, since_best = 0;
      else if (++since_best >= patience)
        return false;
      act = std::move(next);
    }
    return false;
  }

  // The active-set iteration from `act` to an exact answer: converged (a singular active
  // set counts as not), and feasible in the caller's rows to 1e-10 relative. (Its
  // max_violation and kkt_residual are left to QpSolver::solve, which forms them in the
  // caller's rows for every answer.)
  bool exact_from(std::vector<signed char>& act, const Vec& q, const Vec& l, const Vec& u,
                  QpSolution& s, int max_iterations, int patience,
                  int first_changes = std::numeric_limits<int>::max()) {
    bool ok = false;
    Vec Ax;
    try {
      ok = active_set(act, q, l, u, s, Ax, max_iterations, patience, first_changes);
    } catch (const GeometryError&) {
      return false;  // dependent active rows
    }
    return ok && caller_violation_ax(Ax, l, u) <= 1e-10;
  }

  QpSolution solve_scaled(const Vec& q, const Vec& l, const Vec& u,
                          const std::vector<signed char>* warm);

  // OSQP-style ADMM; returns the status and leaves its iterate in s.
  QpStatus admm(const Vec& q, const Vec& l, const Vec& u, QpSolution& s) {
    const double sigma = 1e-6, alpha = 1.6;
    double pscale = 1;
    for (int j = 0; j < n; ++j)
      pscale = std::max(pscale, std::abs(pdiag[j]));
    const double rho0 = 0.1 * pscale;
    Vec rho(m);
    for (int i = 0; i < m; ++i)
      rho[i] = (l[i] == u[i]) ? 1e3 * rho0 : rho0;
    if (K.nonZeros() == 0) build_augmented();
    SpMat K2 = K;
    double* v = K2.valuePtr();
    for (int j = 0; j < n; ++j)
      v[pdiag_index[j]] = pdiag[j] + sigma;
    for (std::size_t k = 0; k < a_index.size(); ++k)
      v[a_index[k]] = a_val[k];
    for (int i = 0; i < m; ++i)
      v[diag_index[i]] = -1.0 / rho[i];
    LDLT f;
    f.compute(K2);
    ++s.factorizations;
    if (f.info() != Eigen::Success) throw GeometryError("QpSolver: ADMM factorization failed");
    Vec x = Vec::Zero(n), z = Vec::Zero(m), y = Vec::Zero(m), rhs(n + m);
    for (int i = 0; i < m; ++i)
      z[i] = std::clamp(0.0, l[i], u[i]);
    for (int k = 1; k <= opt.max_admm_iterations; ++k) {
      ++s.admm_iterations;
      rhs.head(n) = sigma * x - q;
      rhs.tail(m) = z - y.cwiseQuotient(rho);
      const Vec sol = f.solve(rhs);
      const Vec xt = sol.head(n);
      const Vec zt = z + (sol.tail(m) - y).cwiseQuotient(rho);
      const Vec xn = alpha * xt + (1 - alpha) * x;
      const Vec zr = alpha * zt + (1 - alpha) * z;
      Vec zn = zr + y.cwiseQuotient(rho);
      for (int i = 0; i < m; ++i)
        zn[i] = std::clamp(zn[i], l[i], u[i]);
      const Vec yn = y + rho.cwiseProduct(zr - zn);
      const Vec dy = yn - y;
      x = xn;
      z = zn;
      y = yn;
      if (k % 25) continue;
      const Vec Ax = A * x;
      const double rp = (Ax - z).lpNorm<Eigen::Infinity>();
      const Vec grad = P * x + q + At * y;
      const double rd = grad.lpNorm<Eigen::Infinity>();
      const double ep =
          opt.admm_eps * (1 + std::max(Ax.lpNorm<Eigen::Infinity>(), z.lpNorm<Eigen::Infinity>()));
      const double ed = opt.admm_eps * (1 + std::max({(P * x).lpNorm<Eigen::Infinity>(),
                                                      (At * y).lpNorm<Eigen::Infinity>(),
                                                      q.lpNorm<Eigen::Infinity>()}));
      s.x = x;
      s.y = y;
      if (rp <= ep && rd <= ed) return QpStatus::solved;
      // primal infeasibility certificate
      const double ndy = dy.lpNorm<Eigen::Infinity>();
      if (ndy > 0 && (At * dy).lpNorm<Eigen::Infinity>() <= 1e-7 * ndy) {
        double supp = 0;
        for (int i = 0; i < m; ++i) {
          if (dy[i] > 0) supp += std::isfinite(u[i]) ? u[i] * dy[i] : 1e300;
          if (dy[i] < 0) supp += std::isfinite(l[i]) ? l[i] * dy[i] : 1e300;
        }
        if (supp < -1e-7 * ndy) return QpStatus::infeasible;
      }
    }
    return QpStatus::not_converged;
  }
};

QpSolver::QpSolver(const SpMat& P, const SpMat& A, const QpOptions& options)
    : impl_(std::make_unique<Impl>()) {
  if (P.rows() != P.cols() || A.cols() != P.rows())
    throw GeometryError("QpSolver: P is " + std::to_string(P.rows()) + "x" +
                        std::to_string(P.cols()) + ", A is " + std::to_string(A.rows()) + "x" +
                        std::to_string(A.cols()));
  impl_->opt = options;
  impl_->n = int(P.rows());
  impl_->m = int(A.rows());
  impl_->P = P;
  // row equilibration: every row of A to unit inf-norm
  impl_->row_scale_ = Vec::Zero(A.rows());
  for (int j = 0; j < A.outerSize(); ++j)
    for (SpMat::InnerIterator it(A, j); it; ++it)
      impl_->row_scale_[it.row()] = std::max(impl_->row_scale_[it.row()], std::abs(it.value()));
  for (int i = 0; i < A.rows(); ++i)
    impl_->row_scale_[i] = impl_->row_scale_[i] > 0 ? 1.0 / impl_->row_scale_[i] : 1.0;
  impl_->A = impl_->row_scale_.asDiagonal() * A;
  impl_->A_orig = A;
  impl_->At_orig = A.transpose();
  impl_->At = impl_->A.transpose();
  impl_->init_scales();
  impl_->normal =
      std::make_shared<QpNormalMatrix>(impl_->P, impl_->A, options.two_thread_factorization);
}
QpSolver::~QpSolver() = default;
QpSolver::QpSolver(QpSolver&&) noexcept = default;
QpSolver& QpSolver::operator=(QpSolver&&) noexcept = default;
int QpSolver::rows() const {
  return impl_->m;
}
int QpSolver::cols() const {
  return impl_->n;
}

QpSolution QpSolver::solve(const Vec& q, const Vec& l0, const Vec& u0,
                           const std::vector<signed char>* warm) {
  Impl& I = *impl_;
  if (l0.size() != I.m || u0.size() != I.m)
    throw GeometryError("QpSolver::solve: sizes l " + std::to_string(l0.size()) + ", u " +
                        std::to_string(u0.size()) + " for m = " + std::to_string(I.m));
  const Vec l = I.row_scale_.cwiseProduct(l0), u = I.row_scale_.cwiseProduct(u0);
  QpSolution s = I.solve_scaled(q, l, u, warm);
  // back to the caller's rows: y = S y', violations of the unscaled rows
  s.y = I.row_scale_.cwiseProduct(s.y);
  if (s.farkas.size()) s.farkas = I.row_scale_.cwiseProduct(s.farkas);
  const Vec Ax = I.A_orig * s.x;
  s.max_violation = 0;
  for (int i = 0; i < I.m; ++i)
    s.max_violation = std::max({s.max_violation, l0[i] - Ax[i], Ax[i] - u0[i]});
  s.kkt_residual = (I.P * s.x + q + I.At_orig * s.y).lpNorm<Eigen::Infinity>();
  return s;
}

QpSolution QpSolver::Impl::solve_scaled(const Vec& q, const Vec& l, const Vec& u,
                                        const std::vector<signed char>* warm) {
  Impl& I = *this;
  if (q.size() != I.n || l.size() != I.m || u.size() != I.m)
    throw GeometryError("QpSolver::solve: sizes q " + std::to_string(q.size()) + ", l " +
                        std::to_string(l.size()) + ", u " + std::to_string(u.size()) +
                        " for n = " + std::to_string(I.n) + ", m = " + std::to_string(I.m));
  for (int i = 0; i < I.m; ++i)
    if (l[i] > u[i]) throw GeometryError("QpSolver: row " + std::to_string(i) + " has l > u");
  QpSolution s;
  std::vector<signed char> act(I.m, 0);
  // the active-set start is worth trying when few rows change state from it: at most
  // active_set_start_changes x n
  const int start_changes = std::max(8, int(I.opt.active_set_start_changes * I.n));
  bool try_active_set = true;
  if (warm && int(warm->size()) == I.m) {
    act = *warm;
  } else {
    // unconstrained minimum (equalities active), then its violated rows; with no equality
    // rows and a diagonal P it is x = -q / diag(P), without a factorization
    bool equalities = false;
    for (int i = 0; i < I.m; ++i)
      equalities = equalities || l[i] == u[i];
    Vec x, y, Ax;
    if (!equalities && I.p_diagonal) {
      x = -q.cwiseQuotient(I.pdiag);
    } else {
      for (int i = 0; i < I.m; ++i)
        act[i] = l[i] == u[i] ? 2 : 0;
      I.eq_solve(act, q, l, u, x, y, Ax);
      ++s.factorizations;
    }
    if (Ax.size() != I.m) Ax = I.A * x;
    int violated = 0;
    for (int i = 0; i < I.m; ++i)
      if (act[i] != 2) {
        act[i] = Ax[i] < l[i] ? -1 : Ax[i] > u[i] ? 1 : 0;
        violated += act[i] != 0;
      }
    // that many rows to bring in: the interior point straight away
    try_active_set = violated <= start_changes || !I.opt.interior_point;
  }
  for (int i = 0; i < I.m; ++i)
    if (l[i] == u[i]) act[i] = 2;
  // a warm start with a diagonal P: Schur-complement iterations on the kept factorization
  // find the active set, the same final solve as every other path makes the answer from it
  if (warm && int(warm->size()) == I.m && I.p_diagonal && I.opt.schur_active_set) {
    if (!I.schur) {
      SchurActiveSetOptions so;
      so.max_border = I.opt.schur_max_border;
      I.schur = std::make_unique<SchurActiveSet>(I.A, I.pdiag, so);
    }
    std::vector<signed char> sact = act;
    SchurActiveSetStats st;
    const bool found = I.schur->solve(q, l, u, I.opt.tolerance * I.row_scale(l, u), sact, st);
    s.schur_steps = st.batch_iterations + st.dual_steps;
    QpSolution p = s;
    if (found && I.exact_from(sact, q, l, u, p, I.opt.max_polish_iterations, 5)) {
      p.method = "schur-active-set";
      p.active = std::move(sact);
      p.status = QpStatus::solved;
      return p;
    }
    s.active_set_iterations = p.active_set_iterations;
    s.factorizations = p.factorizations;
  }
  s.method = "active-set";
  // when it stalls, hits a singular active set or ends infeasible, the fallbacks below
  bool ok = try_active_set &&
            I.exact_from(act, q, l, u, s, I.opt.max_active_set_iterations, 1,
                         I.opt.interior_point ? start_changes : std::numeric_limits<int>::max());
  if (!ok && I.opt.interior_point) {
    std::vector<bool> equality(I.m);
    for (int i = 0; i < I.m; ++i)
      equality[i] = l[i] == u[i];
    if (!I.ipm || I.ipm->equality() != equality)
      I.ipm = std::make_unique<InteriorPointQp>(I.P, I.A, equality, I.normal);
    // the exact answer: the active-set method from the interior point's active set, first
    // from the set it identifies early (the Tapia indicators, 1-3 iterations before its
    // tolerance; QpOptions::interior_point_identify), else from its final iterate's
    QpSolution early;  // the answer from the early set, when that polish succeeded
    std::vector<signed char> early_act;
    bool early_ok = false;
    int early_iterations = 0, early_factorizations = 0;  // a failed attempt's cost
    const auto polish_identified = [&](const std::vector<signed char>& guess) {
      QpSolution p = s;
      early_act = guess;
      // a short budget: from the right set one iteration, two when a row or two are off (the
      // 4,608-vertex Fig. 10 edit's dependent rows failed after 6 with the full one)
      early_ok = I.exact_from(early_act, q, l, u, p, 3, 1);
      early_iterations = p.active_set_iterations - s.active_set_iterations;
      early_factorizations = p.factorizations - s.factorizations;
      if (early_ok) early = std::move(p);
      return early_ok;
    };
    const InteriorPointResult r =
        I.ipm->solve(q, l, u, 80, 1e-8, 1e-6, I.opt.interior_point_identify, polish_identified);
    if (early_ok) {
      s = std::move(early);
      act = std::move(early_act);
      s.method = "interior-point+active-set";
      ok = true;
    } else {
      s.active_set_iterations += early_iterations;
      s.factorizations += early_factorizations;
    }
    s.interior_point_iterations = r.iterations;
    s.factorizations += r.iterations + 1;
    if (!ok && r.status == QpStatus::solved) {
      QpSolution p = s;
      std::vector<signed char> pact = r.active;
      if (I.exact_from(pact, q, l, u, p, I.opt.max_polish_iterations, 5)) {
        s = std::move(p);
        act = std::move(pact);
        s.method = "interior-point+active-set";
        ok = true;
      } else {
        s.active_set_iterations = p.active_set_iterations;
        s.factorizations = p.factorizations;
        // too large for the exact dual method: the interior point itself is the answer when
        // it is feasible to 1e-9 (optimal to its accepted error, <= 1e-6 relative)
        if (I.n > I.opt.dense_limit) {
          s.x = r.x;
          s.y = r.y;
          act = r.active;
          I.finish(s, q, l, u);
          ok = I.caller_violation(s.x, l, u) <= 1e-9;
          s.method = "interior-point";
        }
      }
    }
  }
  if (!ok && I.n <= I.opt.dense_limit) {
    s.method = "dual-active-set";
    if (!I.dual) I.dual = std::make_unique<DualActiveSetFactor>(dual_active_set_factor(I.P));
    DualActiveSetResult g = dual_active_set_qp(*I.dual, I.A, q, l, u);
    s.dual_steps = g.steps;
    if (g.status == QpStatus::infeasible) {
      s.status = QpStatus::infeasible;
      s.x = g.x;
      s.y = g.y;
      s.active = g.active;
      s.farkas = g.farkas;
      s.farkas_margin = g.farkas_margin;
      I.finish(s, q, l, u);
      return s;
    }
    if (g.status == QpStatus::solved) {
      s.x = g.x;
      s.y = g.y;
      act = g.active;
      I.finish(s, q, l, u);
      ok = s.max_violation <= 1e-7 * I.row_scale(l, u);
      // polish: one refined sparse KKT solve on the final (independent) active set
      QpSolution p = s;
      bool polished = false;
      try {
        Vec Ax;
        I.eq_solve(act, q, l, u, p.x, p.y, Ax);
        ++s.factorizations;
        polished = true;
      } catch (const GeometryError&) {
      }
      if (polished) {
        I.finish(p, q, l, u);
        bool signs = true;
        for (int i = 0; i < I.m; ++i)
          signs = signs && !(act[i] == -1 && p.y[i] > 0) && !(act[i] == 1 && p.y[i] < 0);
        if (signs && p.kkt_residual < s.kkt_residual &&
            p.max_violation <= std::max(s.max_violation, 1e-14 * I.row_scale(l, u))) {
          s.x = p.x;
          s.y = p.y;
          s.kkt_residual = p.kkt_residual;
          s.max_violation = p.max_violation;
        }
      }
    }
  }
  if (!ok) {
    s.method = "admm+active-set";
    const QpStatus st = I.admm(q, l, u, s);
    if (st == QpStatus::infeasible) {
      s.status = QpStatus::infeasible;
      I.finish(s, q, l, u);
      return s;
    }
    const Vec admm_x = s.x, admm_y = s.y;
    for (int i = 0; i < I.m; ++i)
      if (act[i] != 2) act[i] = s.y[i] < 0 ? -1 : s.y[i] > 0 ? 1 : 0;
    try {
      Vec Ax;
      ok = I.active_set(act, q, l, u, s, Ax, I.opt.max_polish_iterations, 5);
    } catch (const GeometryError&) {
      ok = false;  // a singular active set: keep the ADMM iterate's status below
    }
    I.finish(s, q, l, u);
    ok = ok && s.max_violation <= 1e-7 * I.row_scale(l, u);
    if (!ok && st == QpStatus::solved) {
      // the polish failed (degenerate active set): keep ADMM's solution, accurate to admm_eps
      s.x = admm_x;
      s.y = admm_y;
      s.method = "admm";
      I.finish(s, q, l, u);
      ok = s.x.allFinite();
    }
  }
  s.active = act;
  ok = ok && s.x.allFinite() && s.y.allFinite() && std::isfinite(s.max_violation);
  s.status = ok ? QpStatus::solved : QpStatus::not_converged;
  return s;
}

}  // namespace vaultgraph::geometry
