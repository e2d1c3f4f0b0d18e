// The two triangular solves of an LDL^T factorization (Eigen's SimplicialLDLT), as the height
// solver does them many times on one factor (a self-weight fixed point: 10-25 per move).
//
//   A = P^T L D L^T P:   y = P b,   L w = y,   v = D^-1 w,   L^T x' = v,   x = P^T x'
//
// L is unit lower triangular, its strictly lower part stored by columns (Eigen's layout).
// The forward solve scatters column j times w_j into the rows below (independent updates);
// the backward one is a dot product per column, x'_j = v_j - sum_k L_kj x'_k, summed here in
// four interleaved partial sums (entries p = 0, 1, 2, 3 mod 4, added in that order) instead of
// one chain, so the additions do not wait for each other (Eigen's own solve is one chain: 4
// cycles of latency per entry). Fixed order, so the result is the same bytes every time; it
// differs from Eigen's in the last bits (round-off of the other summation order).
//
// With a split of L's elimination tree (ldlt_split.hpp) the two solves run on two cores: the
// two parts' columns in parallel, the top's serially. Fixed order: the same bytes on any
// number of threads; they differ from the serial solve's in the last bits (the top rows'
// updates summed per part).
#pragma once

#include <Eigen/SparseCholesky>

#include "geometry/equilibrium/ldlt_split.hpp"

namespace vaultgraph::geometry {

/// Solves A x = b in place (x holds b on entry, the solution on return) with A's factor and
/// its D (`factor.vectorD()`, which Eigen returns as a copy: kept by the caller once per
/// factorization); `work` is scratch of A's size (resized when needed).
void ldlt_solve_in_place(const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>& factor,
                         const Eigen::VectorXd& D, Eigen::VectorXd& x, Eigen::VectorXd& work);
/// The same on the split of the factor's L (`split_elimination_tree`; empty: the serial
/// solve above); `work` is then 3 n (y and the parts' top-row buffers).
void ldlt_solve_in_place(const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>& factor,
                         const Eigen::VectorXd& D, const LdltSplit& split, Eigen::VectorXd& x,
                         Eigen::VectorXd& work);

}  // namespace vaultgraph::geometry
