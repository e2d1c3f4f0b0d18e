// A small sparse convex QP solver for the paper's QPs (Eq. 15; Sec. 3.4 second procedure):
//
//   min_x 1/2 x^T P x + q^T x   s.t.  l <= A x <= u      (P SPD; l_i = u_i: equality)
//
// Method: a primal-dual active-set method (Hintermueller, Ito & Kunisch 2003) on the KKT
// system. For an active set W the equality-constrained QP is one solve with
//
//   K = [ P + d I   A^T ]    rows of A not in W are zeroed and get -1 on the diagonal
//       [ A        -d I ]    (so y_i = 0), rows in W keep A_i and -d (d = 1e-10 scale),
//
// so the *pattern* of K never changes: the AMD ordering and symbolic LDL^T are computed once
// (constructor) and every iteration costs one numeric factorization, plus iterative
// refinement against the unregularized K. W is updated from the multipliers' signs and the
// violated rows until it repeats (then x is optimal: feasible, signs right). Warm starts pass
// the previous active set. When the active-set iteration cycles or exceeds its budget, an
// OSQP-style ADMM (Stellato et al. 2020; one factorization, rho fixed) runs and its active set
// seeds a final active-set polish. ADMM also detects primal infeasibility (certificate
// dy with A^T dy ~ 0, u^T dy+ + l^T dy- < 0): an infeasible problem is reported as such.
//
// Multiplier sign: P x + q + A^T y = 0; y_i <= 0 on an active lower bound, >= 0 on an upper.
#pragma once

#include <Eigen/Sparse>
#include <memory>
#include <string>
#include <vector>

namespace vaultgraph::geometry {

enum class QpStatus { solved, infeasible, not_converged };

struct QpOptions {
  int max_active_set_iterations = 60;
  int max_admm_iterations = 20000;
  double tolerance = 1e-9;  ///< relative primal feasibility / dual sign tolerance
  double admm_eps = 1e-6;
};

struct QpSolution {
  QpStatus status = QpStatus::not_converged;
  Eigen::VectorXd x, y;
  /// per row: 0 inactive, -1 at the lower bound, +1 at the upper bound, 2 equality
  std::vector<signed char> active;
  int active_set_iterations = 0;
  int admm_iterations = 0;
  int factorizations = 0;
  double max_violation = 0;  ///< max_i of the bound violation of A x
  double kkt_residual = 0;   ///< |P x + q + A^T y|_inf
  std::string method;        ///< "active-set", "admm+active-set"
};

class QpSolver {
 public:
  /// Keeps P, A and the symbolic factorization of the KKT pattern (cost: one AMD ordering).
  QpSolver(const Eigen::SparseMatrix<double>& P, const Eigen::SparseMatrix<double>& A,
           const QpOptions& options = {});
  ~QpSolver();
  QpSolver(QpSolver&&) noexcept;
  QpSolver& operator=(QpSolver&&) noexcept;

  /// Solves for q, l, u (sizes n, m, m). `warm`: an active set from a previous solve (same
  /// rows), else the rows violated at the unconstrained minimum start active.
  QpSolution solve(const Eigen::VectorXd& q, const Eigen::VectorXd& l, const Eigen::VectorXd& u,
                   const std::vector<signed char>* warm = nullptr);

  int rows() const;
  int cols() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vaultgraph::geometry
