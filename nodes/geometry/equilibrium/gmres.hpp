// GMRES (Saad & Schultz 1986) for a nonsymmetric operator given as a product: the Newton
// systems of the self-weight fixed point (load_fixed_point.hpp), whose operator costs one
// height solve per product. No restart: at most `max_iterations` Krylov vectors are kept.
#pragma once

#include <Eigen/Core>
#include <functional>

namespace vaultgraph::geometry {

struct GmresResult {
  Eigen::VectorXd x;    ///< the approximate solution (x0 = 0)
  int iterations = 0;   ///< operator products
  double residual = 0;  ///< |b - A x| / |b| (from the Hessenberg least-squares problem)
};

/// Solves A x = b from x0 = 0 until |b - A x| <= tolerance |b| or max_iterations products:
/// x_k minimises |b - A x| over the Krylov space span{b, A b, ..., A^{k-1} b} (Arnoldi with
/// modified Gram-Schmidt, Givens rotations on the Hessenberg matrix H_k: |b - A x_k| =
/// |beta e_1 - H_k y_k|).
GmresResult gmres(const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& A,
                  const Eigen::VectorXd& b, double tolerance, int max_iterations);

}  // namespace vaultgraph::geometry
