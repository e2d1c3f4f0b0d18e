// A primal-dual interior-point method (Mehrotra's predictor-corrector; Wright 1997, Ch. 10,
// Gertz & Wright 2003 for the two-sided form) for the QPs of QpSolver:
//
//   min_x 1/2 x^T P x + q^T x   s.t.  l <= A x <= u   (rows with l_i = u_i: equalities)
//
// Every finite bound of an inequality row gets a slack and a multiplier, t_l = A_i x - l_i
// >= 0 with z_l >= 0 and t_u = u_i - A_i x >= 0 with z_u >= 0, the row's multiplier is
// y_i = z_u - z_l (QpSolver's sign: P x + q + A^T y = 0), and each Newton step of the
// perturbed KKT conditions (t z = sigma mu) reduces, after eliminating t, z and y of the
// inequality rows, to one symmetric quasi-definite system
//
//   [ P + A_I^T D A_I + dI   A_E^T ] [dx  ]   [ -r_d - A_I^T g ]     D = z_l/t_l + z_u/t_u
//   [ A_E                    -dI   ] [dy_E] = [ -r_E           ]
//
// (I: inequality rows, E: equalities, g from the residuals; see the .cpp), solved in normal
// form (dy_E = (A_E dx + r_E) / delta, QpNormalMatrix: P's pattern plus a_i a_i^T's, fixed, so
// the AMD ordering and the symbolic factorization are computed once) by one numeric LDL^T
// per iteration and two solves
// (predictor, corrector). Unlike an active-set method it cannot cycle and its iteration count
// hardly depends on how many constraints end active: ~15-35 iterations to 1e-8. QpSolver
// uses it when the primal-dual active-set method stalls and polishes its answer there.
#pragma once

#include <Eigen/Sparse>
#include <functional>
#include <memory>
#include <vector>

#include "geometry/optimization/qp_normal_matrix.hpp"
#include "geometry/optimization/qp_solver.hpp"

namespace vaultgraph::geometry {

struct InteriorPointResult {
  QpStatus status = QpStatus::not_converged;  ///< solved, or not_converged (no certificate)
  Eigen::VectorXd x, y;
  /// per row: -1 / +1 when its lower / upper bound ends active (z > t), 2 equality, else 0
  std::vector<signed char> active;
  int iterations = 0;
  double mu = 0;     ///< final mean complementarity t z
  double error = 0;  ///< max of the relative primal, dual and complementarity residuals
  /// solve(..., identify_error) stopped early: `active` is the Tapia indicators' guess and
  /// x, y are only as accurate as `error`
  bool identified = false;
};

class InteriorPointQp {
 public:
  /// P (n x n, SPD), A (m x n); rows with `equality` set are A_i x = l_i (= u_i). `normal`:
  /// the normal matrix of (P, A) to share (its symbolic factorization), else one is built.
  InteriorPointQp(const Eigen::SparseMatrix<double>& P, const Eigen::SparseMatrix<double>& A,
                  const std::vector<bool>& equality,
                  std::shared_ptr<QpNormalMatrix> normal = nullptr);
  ~InteriorPointQp();

  const std::vector<bool>& equality() const;
  /// Stops when the primal and dual residuals and mu are below tolerance (relative to the
  /// data's scale), when they stop improving (the round-off floor of the reduced system as
  /// t -> 0 on active rows) or after max_iterations; returns the best iterate, `solved`
  /// when its error is within `accept`.
  /// `identify_error` > 0: for a caller that makes the answer exact from the active set
  /// alone (QpSolver's final active-set solve), the active set as soon as it looks
  /// identified: the error is within identify_error and the Tapia indicators (El-Bakry,
  /// Tapia & Zhang 1996; see the .cpp) name the same rows in two consecutive iterations.
  /// Without `on_identified` the solve stops there (`identified`); with it, that guess is
  /// offered once to on_identified, and the solve stops when it returns true (the caller
  /// took it; the result then holds the guess) or goes on to its tolerance.
  InteriorPointResult solve(
      const Eigen::VectorXd& q, const Eigen::VectorXd& l, const Eigen::VectorXd& u,
      int max_iterations = 80, double tolerance = 1e-8, double accept = 1e-6,
      double identify_error = 0,
      const std::function<bool(const std::vector<signed char>&)>& on_identified = nullptr);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vaultgraph::geometry
