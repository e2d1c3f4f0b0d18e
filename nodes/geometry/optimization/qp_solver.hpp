// A small sparse convex QP solver for the paper's QPs (Eq. 15; Sec. 3.4 second procedure):
//
//   min_x 1/2 x^T P x + q^T x   s.t.  l <= A x <= u      (P SPD; l_i = u_i: equality)
//
// Method: a primal-dual active-set method (Hintermueller, Ito & Kunisch 2003). For an active
// set W the equality-constrained QP is the regularized KKT system
//
//   [ P + d I   A_W^T ] [x  ]   [ -q  ]    rows not in W: y_i = 0;  d = 1e-7 x max |P_jj|,
//   [ A_W      -d I   ] [y_W] = [ b_W ]    b_W their active bounds,
//
// solved in normal form, x from M = P + d I + A_W^T A_W / d (QpNormalMatrix: an n x n matrix
// on the fixed pattern of P + A^T A, so the AMD ordering and the symbolic LDL^T are computed
// once in the constructor), with iterative refinement against the unregularized KKT system
// until its residual stops halving. W is updated from the multipliers' signs and the violated
// rows until it repeats (then x is optimal: feasible, signs right). Warm starts pass the
// previous active set; cold ones start from the rows violated at the unconstrained minimum
// (x = -q / diag(P) when P is diagonal and no row is an equality: no factorization). This is
// fast (1-3 factorizations on easy edits) but may cycle (it is only guaranteed to converge
// for M-matrix-like problems), so it runs only from a start close to the answer: when more
// than QpOptions::active_set_start_changes x n rows are violated at the cold start, or change
// in the first iteration of a warm one, the interior point runs at once (a weight slider's
// random edit at 758 unknowns: ~1,000 violated rows, 470 active at the optimum; the
// active-set iterations stalled there after 3 factorizations). When it cycles, exceeds its budget
// (max_active_set_iterations), makes no progress (the number of rows changing state has no
// new low for one iteration), hits a singular active set or ends infeasible by more than
// 1e-10 relative in the caller's rows, a primal-dual interior-point method
// (qp_interior_point.hpp; sparse, on the same matrix, ~20 iterations whatever the number of
// active rows) solves it to ~1e-8 and the active-set method, started from the interior
// point's active set (patience 5, max_polish_iterations), makes the answer exact (1-2
// factorizations when that set is right); the set is offered to it as soon as the interior
// point's Tapia indicators identify it (QpOptions::interior_point_identify; QPEdit's random
// edits at 758 vertices: 12.5 iterations instead of 14.3, the same set). When that fails (a
// degenerate active set; an infeasible problem, where the interior point does not converge), the
// Goldfarb-Idnani dual active-set method (qp_dual_active_set.hpp) solves the problem from scratch:
// it cannot cycle, finishes exactly (active set, multipliers) and proves infeasibility by a checked
// Farkas certificate. Its dense O(n^2) memory limits it to n <= QpOptions::dense_limit; above,
// the interior point's own answer stands (feasible to 1e-9; its optimality only to the
// interior point's accepted error, up to 1e-6 relative: 2.2e-6 from Ipopt's on a 4,608-vertex
// Fig. 10 edit), and only when it failed too an OSQP-style ADMM (Stellato et al. 2020) runs,
// its active set seeding a final primal-dual polish, ADMM's infeasibility certificate being
// dy with A^T dy ~ 0, u^T dy+ + l^T dy- < 0.
//
// Warm starts with a diagonal P (QPEdit under a weight slider) first run the Schur-complement
// active-set method (qp_schur_active_set.hpp) on a factorization kept between solves: its
// iterations cost triangular solves; the active set it finds goes through the same final
// active-set solve as every other path, so the answer's bits do not depend on the start (when
// the optimal active set is unique). When it fails (reported), the path above runs.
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
  /// then the interior point (or the dual active set): easy edits converge in 1-3, hard ones
  /// cycle, and a primal-dual iteration costs ~4 interior-point ones
  int max_active_set_iterations = 3;
  /// ... and only when it starts close to the answer: a cold start whose unconstrained
  /// minimum violates more than this fraction of n rows, or a warm one whose first iteration
  /// changes that many rows, goes to the interior point at once (QPEdit's slider edits:
  /// ~1,000 violated rows cold, 30-60 changes warm, for 758 unknowns; the active-set method
  /// then stalled after 3 factorizations, 0.8-1.1 ms for nothing). At least 8 rows.
  double active_set_start_changes = 1.0 / 32;
  /// primal-dual active-set iterations from the interior point's (or ADMM's) active set
  int max_polish_iterations = 15;
  int max_admm_iterations = 20000;
  double tolerance = 1e-9;  ///< relative primal feasibility / dual sign tolerance
  double admm_eps = 1e-6;
  int dense_limit = 3000;  ///< max #variables for the dense dual active-set fallback
  /// When the active-set method stalls: the interior-point method (qp_interior_point.hpp)
  /// and the active-set method from its active set, before the dual active set.
  bool interior_point = true;
  /// ... whose active set, once it looks identified at this error (the Tapia indicators,
  /// qp_interior_point.hpp), the active-set method makes exact at once; the interior point
  /// goes on to its tolerance only when that fails. 0: always to its tolerance
  double interior_point_identify = 1e-5;
  /// Warm starts with a diagonal P: the Schur-complement active-set method
  /// (qp_schur_active_set.hpp) on a factorization kept between solves, before all else
  bool schur_active_set = true;
  /// ... which refactorizes beyond this many rows in its border
  int schur_max_border = 150;
  /// The normal matrix's factorizations on two threads (QpNormalMatrix: independent subtrees
  /// of its supernodal tree; the same bits). Off: it pays only where a second core is idle
  /// (QPEdit's 758 unknowns: a factorization 0.108 -> 0.083 ms on a quiet host, slower when the
  /// other core is busy; see docs/performance.md)
  bool two_thread_factorization = false;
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
  int dual_steps = 0;        ///< added + dropped rows of the dual active-set fallback
  int interior_point_iterations = 0;
  /// the Schur-complement method's primal-dual iterations + dual steps (warm starts)
  int schur_steps = 0;
  /// "schur-active-set" (a warm start), "active-set", "interior-point+active-set", "interior-point"
  /// (above dense_limit, when the polish fails: accurate to ~1e-8), "dual-active-set",
  /// "admm+active-set", "admm"
  std::string method;
  /// status infeasible: a Farkas certificate f (size m), A^T f ~ 0 and the margin
  /// -(u^T f+ + l^T f-) > 0; empty when the ADMM fallback found the infeasibility
  Eigen::VectorXd farkas;
  double farkas_margin = 0;
};

class QpSolver {
 public:
  /// Keeps P, A and the symbolic factorization of the normal matrix (cost: one AMD ordering).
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
