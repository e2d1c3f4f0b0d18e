// The normal matrix of a QP's KKT system on a fixed pattern:
//
//   M(d) = P + shift I + sum_i d_i a_i a_i^T      (a_i the rows of A, d_i >= 0)
//
// Eliminating the multipliers of a KKT system whose row block is regularized,
// [P A^T; A -diag(1/d)], gives exactly M(d); so one SPD matrix of size n serves both the
// primal-dual active-set method (d_i = 1/delta on active rows, 0 elsewhere: the regularized
// equality-constrained QP) and the interior-point method (d_i = z/t on inequality rows,
// 1/delta on equalities). Its pattern, P's plus a_i a_i^T's for every row, is fixed: the AMD
// ordering and the symbolic factorization are computed once, each factorize() fills the
// values from precomputed slots (no search, no allocation) and runs one numeric supernodal
// LDL^T.
// An (n + m) augmented KKT matrix would cost ~4x more per factorization on QPEdit's
// problems (m ~ 3n rows, 4 nonzeros each). A dense row of A would make M dense: the normal
// form suits sparse rows only (QPEdit's and FitWeights' are).
#pragma once

#include <Eigen/Sparse>
#include <memory>

namespace vaultgraph::geometry {

class QpNormalMatrix {
 public:
  /// P symmetric, stored in full or as its lower triangle (the upper one is not read).
  /// Throws GeometryError when the factor would be too large to index (a dense row of A).
  /// two_threads: factorize() splits the supernodal tree between the calling thread and one
  /// TBB task where the split saves >= 10 % (independent subtrees; the same bits as on one
  /// thread). It pays only where a second core is idle.
  QpNormalMatrix(const Eigen::SparseMatrix<double>& P, const Eigen::SparseMatrix<double>& A,
                 bool two_threads = false);
  ~QpNormalMatrix();

  /// Factorizes M(d) (d: size m). False when a pivot is not positive (M not SPD).
  bool factorize(const Eigen::VectorXd& d, double shift);
  /// M^-1 b for the last factorize(); may run concurrently with other solves.
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;

  /// The factor's shape: supernodes, the widest one's columns, descendant updates per
  /// factorization, stored entries (explicit zeros of merged supernodes included)
  struct Shape {
    int supernodes = 0, widest = 0, updates = 0;
    long long entries = 0;
    long long factor_entries = 0;   ///< nnz of L below its diagonal (no explicit zeros)
    double flops = 0;               ///< sum over L's columns of count^2: multiply-adds
    int threads = 1;                ///< 2: factorize() runs independent subtrees in parallel
    double work = 0, top_work = 0;  ///< factorize()'s multiply-adds, those after the split
  };
  Shape shape() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vaultgraph::geometry
