// GMRES without restart (see gmres.hpp).
#include "geometry/equilibrium/gmres.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <vector>

namespace vaultgraph::geometry {

GmresResult gmres(const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& A,
                  const Eigen::VectorXd& b, double tolerance, int max_iterations) {
  GmresResult out;
  out.x = Eigen::VectorXd::Zero(b.size());
  const double beta = b.norm();
  if (beta == 0 || max_iterations <= 0) return out;
  const int m = max_iterations;
  std::vector<Eigen::VectorXd> V{b / beta};
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(m + 1, m);
  Eigen::VectorXd cs = Eigen::VectorXd::Zero(m), sn = Eigen::VectorXd::Zero(m);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(m + 1);  // beta e_1, rotated
  g[0] = beta;
  int k = 0;
  out.residual = 1;
  while (k < m) {
    Eigen::VectorXd w = A(V[k]);
    for (int i = 0; i <= k; ++i) {  // Arnoldi: A V_k = V_{k+1} H_k
      H(i, k) = w.dot(V[i]);
      w -= H(i, k) * V[i];
    }
    H(k + 1, k) = w.norm();
    for (int i = 0; i < k; ++i) {  // the previous rotations on the new column
      const double t = cs[i] * H(i, k) + sn[i] * H(i + 1, k);
      H(i + 1, k) = -sn[i] * H(i, k) + cs[i] * H(i + 1, k);
      H(i, k) = t;
    }
    const double r = std::hypot(H(k, k), H(k + 1, k));  // zero H(k+1, k)
    cs[k] = r > 0 ? H(k, k) / r : 1;
    sn[k] = r > 0 ? H(k + 1, k) / r : 0;
    H(k, k) = r;
    H(k + 1, k) = 0;
    g[k + 1] = -sn[k] * g[k];
    g[k] = cs[k] * g[k];
    const double h = w.norm();
    ++k;
    out.residual = std::fabs(g[k]) / beta;
    if (out.residual <= tolerance || h == 0) break;  // h = 0: the Krylov space is invariant
    V.push_back(w / h);
  }
  // y = H_k^-1 g (upper triangular), x = V_k y
  const Eigen::VectorXd y = H.topLeftCorner(k, k).triangularView<Eigen::Upper>().solve(g.head(k));
  for (int i = 0; i < k; ++i)
    out.x += y[i] * V[i];
  out.iterations = k;
  return out;
}

}  // namespace vaultgraph::geometry
