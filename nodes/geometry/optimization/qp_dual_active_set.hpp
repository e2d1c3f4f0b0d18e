// The dual active-set method of Goldfarb & Idnani (1983, "A numerically stable dual method
// for solving strictly convex quadratic programs") for
//
//   min_x 1/2 x^T P x + q^T x   s.t.  l <= A x <= u      (P SPD; l_i = u_i: equality)
//
// It starts at the unconstrained minimum -P^-1 q, adds the equalities, then repeatedly the most
// violated inequality, dropping active rows whose multiplier would turn negative. Every full
// step raises the dual objective strictly, so it cannot cycle on a strictly convex QP (the
// QPEdit Hessian is 2I), and it ends after finitely many steps either optimal (primal feasible,
// multipliers of the right sign, active normals linearly independent) or with a violated row
// whose normal is a nonpositive combination of the active normals: a Farkas certificate of
// infeasibility, returned and checked.
//
// Dense: J = L^-T Q (n x n, P = L L^T) and the upper triangular R of the active normals are
// updated by one Householder reflection per added row and Givens rotations per dropped row,
// O(n^2) per step; memory 2 n^2 doubles. The fallback of QpSolver when its primal-dual
// active-set iteration cycles.
//
// Multiplier sign as in QpSolver: P x + q + A^T y = 0; y_i <= 0 on an active lower bound,
// >= 0 on an upper. Farkas certificate f (status infeasible): A^T f = 0 and
// sum_{f_i > 0} f_i u_i + sum_{f_i < 0} f_i l_i < 0 (the margin, reported negated: > 0).
#pragma once

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <optional>
#include <vector>

#include "geometry/optimization/qp_solver.hpp"

namespace vaultgraph::geometry {

struct DualActiveSetOptions {
  double feasibility = 1e-12;  ///< a row is violated beyond feasibility * max(1, |bound|)
  double dependence = 1e-11;   ///< a new normal is dependent when |d2| <= dependence * |d|
  int max_steps = 0;           ///< 0: 10 (m + n)
};

struct DualActiveSetResult {
  QpStatus status = QpStatus::not_converged;
  Eigen::VectorXd x, y;
  std::vector<signed char> active;  ///< as QpSolution::active
  Eigen::VectorXd farkas;           ///< status infeasible: the certificate (size m), else empty
  double farkas_margin = 0;         ///< -(u^T f+ + l^T f-) > 0 for a valid certificate
  double farkas_residual = 0;       ///< |A^T f|_inf / |f|_inf
  int steps = 0;                    ///< added + dropped rows
  int drops = 0;
};

/// The start of the method for a Hessian P: J0 = L^-T (P = L L^T; diagonal P: no
/// factorization) and the means to apply P^-1. O(n^3) for a general P; keep it to re-solve
/// with other q, l, u. Throws GeometryError when P is not positive definite.
struct DualActiveSetFactor {
  Eigen::MatrixXd J0;
  /// general P: its factorization; empty for a diagonal P (an LLT that was never computed
  /// holds an uninitialised status, which moving the factor would read)
  std::optional<Eigen::LLT<Eigen::MatrixXd>> llt;
  Eigen::VectorXd diagonal;                               ///< diagonal P: its diagonal, else empty
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;  ///< P^-1 b
};
DualActiveSetFactor dual_active_set_factor(const Eigen::SparseMatrix<double>& P);

/// Solves the QP above (q: n, l, u: m). Throws GeometryError on size mismatch or when P is
/// not positive definite.
DualActiveSetResult dual_active_set_qp(const DualActiveSetFactor& factor,
                                       const Eigen::SparseMatrix<double>& A,
                                       const Eigen::VectorXd& q, const Eigen::VectorXd& l,
                                       const Eigen::VectorXd& u,
                                       const DualActiveSetOptions& options = {});
DualActiveSetResult dual_active_set_qp(const Eigen::SparseMatrix<double>& P,
                                       const Eigen::SparseMatrix<double>& A,
                                       const Eigen::VectorXd& q, const Eigen::VectorXd& l,
                                       const Eigen::VectorXd& u,
                                       const DualActiveSetOptions& options = {});

}  // namespace vaultgraph::geometry
