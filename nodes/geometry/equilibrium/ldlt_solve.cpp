// LDL^T triangular solves with interleaved partial sums (see ldlt_solve.hpp).
#include "geometry/equilibrium/ldlt_solve.hpp"

namespace vaultgraph::geometry {

void ldlt_solve_in_place(const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>& factor,
                         const Eigen::VectorXd& diagonal, Eigen::VectorXd& x,
                         Eigen::VectorXd& work) {
  const auto& L = factor.matrixL().nestedExpression();
  const int n = int(L.cols());
  const int* Lp = L.outerIndexPtr();
  const int* Li = L.innerIndexPtr();
  const double* Lx = L.valuePtr();
  const double* D = diagonal.data();
  const int* perm = factor.permutationP().indices().data();
  work.resize(n);
  double* y = work.data();
  for (int i = 0; i < n; ++i)  // y = P b
    y[perm[i]] = x[i];
  for (int j = 0; j < n; ++j) {  // L w = y: column j scattered below
    const double wj = y[j];
    for (int p = Lp[j]; p < Lp[j + 1]; ++p)
      y[Li[p]] -= Lx[p] * wj;
  }
  for (int j = 0; j < n; ++j)  // v = D^-1 w
    y[j] /= D[j];
  for (int j = n - 1; j >= 0; --j) {  // L^T x' = v: x'_j = v_j - sum_k L_kj x'_k
    double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
    int p = Lp[j];
    const int end = Lp[j + 1];
    for (; p + 3 < end; p += 4) {
      s0 += Lx[p] * y[Li[p]];
      s1 += Lx[p + 1] * y[Li[p + 1]];
      s2 += Lx[p + 2] * y[Li[p + 2]];
      s3 += Lx[p + 3] * y[Li[p + 3]];
    }
    for (; p < end; ++p)
      s0 += Lx[p] * y[Li[p]];
    y[j] -= (s0 + s1) + (s2 + s3);
  }
  for (int i = 0; i < n; ++i)  // x = P^T x'
    x[i] = y[perm[i]];
}

}  // namespace vaultgraph::geometry
