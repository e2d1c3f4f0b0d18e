// LDL^T triangular solves with interleaved partial sums, serial or on the split elimination
// tree (see ldlt_solve.hpp, ldlt_split.hpp).
#include "geometry/equilibrium/ldlt_solve.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "geometry/core/parallel.hpp"

namespace vaultgraph::geometry {

namespace {

/// x'_j = v_j - sum_k L_kj x'_k for column j, in four interleaved partial sums (entries
/// p = 0, 1, 2, 3 mod 4 from the column's start, added in that order)
inline void backward_column(const int* Lp, const int* Li, const double* Lx, double* y, int j) {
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

/// body(b) for the parts b = 0 .. K-1, one task each (taken by whichever thread is free)
template <class Body>
void parts_in_parallel(int K, const Body& body) {
  tbb::parallel_for(tbb::blocked_range<int>(0, K, 1), [&](const tbb::blocked_range<int>& r) {
    for (int b = r.begin(); b != r.end(); ++b)
      body(b);
  });
}

}  // namespace

void ldlt_solve_in_place(const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>& factor,
                         const Eigen::VectorXd& diagonal, Eigen::VectorXd& x,
                         Eigen::VectorXd& work) {
  static const LdltSplit serial;
  ldlt_solve_in_place(factor, diagonal, serial, x, work);
}

void ldlt_solve_in_place(const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>& factor,
                         const Eigen::VectorXd& diagonal, const LdltSplit& split,
                         Eigen::VectorXd& x, Eigen::VectorXd& work) {
  const auto& L = factor.matrixL().nestedExpression();
  const int n = int(L.cols());
  const int* Lp = L.outerIndexPtr();
  const int* Li = L.innerIndexPtr();
  const double* Lx = L.valuePtr();
  const double* D = diagonal.data();
  const int* perm = factor.permutationP().indices().data();
  const int K = int(split.part.size());
  work.resize(Eigen::Index(n) * (1 + K));  // y; with a split, the parts' top-row buffers
  double* y = work.data();
  double* xs = x.data();
  if (split.empty()) {
    for (int i = 0; i < n; ++i)  // y = P b
      y[perm[i]] = xs[i];
    for (int j = 0; j < n; ++j) {  // L w = y: column j scattered below
      const double wj = y[j];
      for (int p = Lp[j]; p < Lp[j + 1]; ++p)
        y[Li[p]] -= Lx[p] * wj;
    }
    for (int j = 0; j < n; ++j)  // v = D^-1 w
      y[j] /= D[j];
    for (int j = n - 1; j >= 0; --j)  // L^T x' = v
      backward_column(Lp, Li, Lx, y, j);
    for (int i = 0; i < n; ++i)  // x = P^T x'
      xs[i] = y[perm[i]];
    return;
  }
  parallel_chunks(n, kParallelChunk, [&](int i0, int i1) {  // y = P b
    for (int i = i0; i < i1; ++i)
      y[perm[i]] = xs[i];
  });
  // L w = y: the parts' columns scattered into their own rows and their own top-row buffer,
  // in parallel; then the top's columns, ascending, each first taking its two buffers
  for (int b = 0; b < K; ++b)
    for (int j : split.top)
      y[std::size_t(b + 1) * n + j] = 0;
  const auto forward_part = [&](int b) {
    double* a = y + std::size_t(b + 1) * n;
    for (int j : split.part[b]) {
      const double wj = y[j];
      const int own = split.own_end[j], end = Lp[j + 1];
      for (int p = Lp[j]; p < own; ++p)
        y[Li[p]] -= Lx[p] * wj;
      for (int p = own; p < end; ++p)
        a[Li[p]] += Lx[p] * wj;
    }
  };
  parts_in_parallel(K, forward_part);
  for (int j : split.top) {
    for (int b = 0; b < K; ++b)  // the parts' buffers in part order
      y[j] -= y[std::size_t(b + 1) * n + j];
    const double wj = y[j];
    for (int p = Lp[j]; p < Lp[j + 1]; ++p)
      y[Li[p]] -= Lx[p] * wj;
  }
  parallel_chunks(n, kParallelChunk, [&](int j0, int j1) {  // v = D^-1 w
    for (int j = j0; j < j1; ++j)
      y[j] /= D[j];
  });
  // L^T x' = v: the top's columns, descending, then the parts' in parallel
  for (auto it = split.top.rbegin(); it != split.top.rend(); ++it)
    backward_column(Lp, Li, Lx, y, *it);
  parts_in_parallel(K, [&](int b) {
    for (auto it = split.part[b].rbegin(); it != split.part[b].rend(); ++it)
      backward_column(Lp, Li, Lx, y, *it);
  });
  parallel_chunks(n, kParallelChunk, [&](int i0, int i1) {  // x = P^T x'
    for (int i = i0; i < i1; ++i)
      xs[i] = y[perm[i]];
  });
}

}  // namespace vaultgraph::geometry
