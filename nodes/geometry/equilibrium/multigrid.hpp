// Smoothed-aggregation algebraic multigrid, used as the preconditioner of a conjugate-gradient
// solve of the height system (Eq. 2) when a direct factorization is too slow (large n).
// For symmetric positive definite M-matrices (weighted graph Laplacians with supports
// eliminated, r >= 0):
//   aggregation: greedy over strong connections |a_ij| >= theta max_k |a_ik|;
//   prolongation: P = (I - omega D^-1 A) P0, P0 the aggregate indicator, omega = 4 / (3 rho),
//                 rho = |D^-1 A|_inf >= spectral radius of D^-1 A (2 for a Laplacian);
//   coarse operator: A_c = P^T A P (Galerkin, one fused pass per coarse column), recursively
//                 down to `coarse_size`, where a SimplicialLDLT factorization solves exactly;
//                 only R = P^T is kept (the prolongation applies R^T);
//   cycle: V(1,1) with hybrid Gauss-Seidel (Gauss-Seidel inside fixed blocks of unknowns,
//          Jacobi between them; forward before, backward after): symmetric, hence a valid
//          CG preconditioner, and parallel (blocks, rows and vector kernels on all cores,
//          with results independent of the thread count);
//   stop: relative residual <= `tolerance`, or estimated max-norm error of x <=
//          `height_tolerance` max |x| (from the size of the last CG step and the observed
//          contraction; see height_solve.hpp for why 1e-9 suffices for heights).
#pragma once

#include <Eigen/Sparse>
#include <memory>

namespace vaultgraph::geometry {

class AmgSolver {
 public:
  struct Options {
    double tolerance = 1e-10;  ///< stop at |b - A x| <= tolerance |b|
    /// also stop when the estimated |x* - x|_inf <= height_tolerance |x|_inf (0: off)
    double height_tolerance = 0;
    int max_iterations = 200;
    int coarse_size = 2000;  ///< direct solve below this many unknowns
    double strength = 0.08;  ///< theta of the strength-of-connection test
  };
  AmgSolver();
  explicit AmgSolver(const Options& options);
  ~AmgSolver();
  AmgSolver(AmgSolver&&) noexcept;
  AmgSolver& operator=(AmgSolver&&) noexcept;

  /// Setup (aggregation, prolongators, Galerkin products, coarse factorization). A must be
  /// symmetric with both triangles stored. Cost: a few sparse products, O(nnz).
  void compute(const Eigen::SparseMatrix<double>& A);
  /// Same, taking A's storage (swapped in, no copy; A is left empty).
  void compute(Eigen::SparseMatrix<double>&& A);
  /// Gives back the finest-level matrix (as passed to compute) and clears the solver; lets a
  /// caller refill the values of a fixed pattern without keeping a second copy.
  Eigen::SparseMatrix<double> release_matrix();
  /// Preconditioned CG from x0 (zero when null). Throws GeometryError when not converged.
  /// `height_tolerance` > the options' one: an inexact solve, stopped at that estimated
  /// |x* - x|_inf <= height_tolerance |x|_inf (a fixed point's early steps need no more).
  Eigen::VectorXd solve(const Eigen::VectorXd& b, const Eigen::VectorXd* x0 = nullptr,
                        double height_tolerance = 0) const;

  int levels() const;
  std::size_t approx_bytes() const;      ///< heap bytes of the hierarchy (matrices and vectors)
  int iterations() const;                ///< of the last solve
  double relative_residual() const;      ///< of the last solve
  double height_error_estimate() const;  ///< estimated |x* - x|_inf of the last solve

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vaultgraph::geometry
