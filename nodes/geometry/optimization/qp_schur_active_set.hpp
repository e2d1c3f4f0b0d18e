// An active-set method for QpSolver's QPs with a diagonal Hessian whose iterations cost
// triangular solves, not factorizations (issue 13: QPEdit under a weight slider):
//
//   min_x 1/2 x^T P x + q^T x   s.t.  l <= A x <= u,    P = diag(p), p > 0.
//
// For an active set S (rows held at a bound b_S) the KKT system with the P block eliminated is
//
//   G_S y_S = A_S x^ - b_S,   x = x^ - P^-1 A_S^T y_S,   G = A P^-1 A^T,  x^ = -P^-1 q    (1)
//
// (SPD when the active rows are independent). One G_S0 is factorized (sparse LDL^T,
// up_looking_ldlt.hpp, kept between solves); for S = (S0 \ R) u N, (1) is the bordered system
//
//   [ G_S0   V    ] [y_0]   [r_0]     V's columns: G_{S0,j} for j in N (added rows), and
//   [ V^T    G_NN ] [ z ] = [r_B]     e_j for j in R (removed rows: forces y_j = 0, frees
//                                     row j's equation; G_NN's entries of R are 0)      (2)
//
// solved through its Schur complement C = G_NN - W^T D^-1 W with W = L^-1 Pi V (G_S0 =
// Pi^T L D L^T Pi): one sparse forward solve per border row, kept while the row stays in
// the border, and a dense factorization of the small k x k C:
//
//   C z = r_B - V^T G_S0^-1 r_0,   y_0 = G_S0^-1 r_0 - Pi^T L^-T D^-1 W z               (3)
//
// (Gill, Murray, Saunders & Wright 1990, "A Schur-complement method for sparse quadratic
// programming"; Bartlett & Biegler 2006, QPSchur). C's dense LDL^T follows the border row by
// row (bordering, and rank-one updates for a deleted row), O(k^2) per change. Throughout, G
// is G + delta I, delta = 1e-9 max_i G_ii,                                                (4)
// because an iterate's active rows may be dependent (QPEdit: the *1 rows of all edges
// around a vertex sum to zero weighted by the edge vectors); the final solve is unregularized.
// G_S0's order is the restriction of one AMD order of all of G (computed once).
// Iterations: the start's multipliers first (more than max_border rows of the wrong sign or
// violated: the start is too far, reported); optionally (max_batch_iterations, 0 by default) the
// primal-dual active-set rule of QpSolver (Hintermueller, Ito & Kunisch 2003) in batches while
// the number of rows changing state falls (then back to the best iterate); then the dual steps
// of Goldfarb & Idnani (1983) on the same factorization: dual feasibility (the rows of the wrong
// sign dropped), then all violated rows at once with a line search along the segment to their
// multipliers (block steps), one row at a time with a ratio test when a block makes no progress
// (the dual objective rises strictly in both: no cycling). G_S0 is refactorized at the current
// set when the border grows past max_border rows or a pivot of C falls below 1e-4 delta, and at
// the new set when a batch, the pass to dual feasibility or a block changes more than
// max_batch_border rows. The result is an active set: QpSolver's final solve from it (the same
// one every path ends with) gives the answer, so its bits do not depend on where the iteration
// started. Failure (dependent active
// rows, an ill-conditioned C, an infeasible problem, the budget) is reported, never hidden: the
// caller falls back to the interior point.
#pragma once

#include <Eigen/Sparse>
#include <memory>
#include <vector>

namespace vaultgraph::geometry {

struct SchurActiveSetOptions {
  int max_border = 150;  ///< refactorize G at the current set beyond this many rows
  /// primal-dual (batch) iterations before the dual steps. 0: the dual steps from the start
  /// (with block steps the batches no longer pay: qpdrag 1.83 / 1.34 ms worst / mean against
  /// 3.50 / 1.83 with 12, qprand's slider step 1.89-2.00 / 1.47 against 2.51 / 1.69)
  int max_batch_iterations = 0;
  /// a batch changing more rows than this factorizes G at its set instead of bordering them
  /// (qpdrag at 758 vertices: 60-90 rows per first batch, ~0.4 ms bordered, ~0.2 ms refactored)
  int max_batch_border = 40;
  int max_dual_steps = 600;  ///< dual steps (single and block segments)
  /// dual steps that add all violated rows at once (a line search along the segment to S u B's
  /// multipliers; qpdrag: 17 steps per move instead of 36); false: one row at a time only
  bool block_dual_steps = true;
};

struct SchurActiveSetStats {
  int batch_iterations = 0;  ///< primal-dual iterations
  int dual_steps = 0;        ///< Goldfarb-Idnani steps (single steps and block segments)
  int refactorizations = 0;  ///< factorizations of G_S0
  int largest_border = 0;    ///< most rows in the border (k)
  const char* failure = "";  ///< why solve() returned false
};

class SchurActiveSet {
 public:
  /// A (m x n, rows scaled as QpSolver scales them) and P's diagonal p (> 0).
  SchurActiveSet(const Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& p,
                 const SchurActiveSetOptions& options = {});
  ~SchurActiveSet();

  /// From the active set `act` (QpSolution::active's convention; rows with l = u must be 2)
  /// to one that is optimal for (q, l, u) to the tolerances of QpSolver's primal-dual rule
  /// (`tolerance`: bound violation). True and `act` updated on success; false on failure
  /// (stats.failure says why; `act` is then unspecified).
  bool solve(const Eigen::VectorXd& q, const Eigen::VectorXd& l, const Eigen::VectorXd& u,
             double tolerance, std::vector<signed char>& act, SchurActiveSetStats& stats);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vaultgraph::geometry
