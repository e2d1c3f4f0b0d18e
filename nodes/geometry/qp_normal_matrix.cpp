// P + shift I + sum_i d_i a_i a_i^T on a fixed pattern (see qp_normal_matrix.hpp).
#include "geometry/qp_normal_matrix.hpp"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <array>
#include <vector>

#include "geometry/sparse_slot.hpp"
#include "geometry/types.hpp"

namespace vaultgraph::geometry {

using SpMat = Eigen::SparseMatrix<double>;
using RowMat = Eigen::SparseMatrix<double, Eigen::RowMajor>;

struct QpNormalMatrix::Impl {
  int n = 0, m = 0;
  SpMat M;  // lower triangle
  // value slots: P's lower entries, the diagonal, and per row i the pairs (a >= b) of its
  // nonzeros with a_ia a_ib (CSR by row)
  std::vector<int> p_slot, diag_slot, pair_start, pair_slot;
  std::vector<double> p_val, pair_val;
  // The numeric LDL^T, left-looking on the pattern of L fixed once (from Eigen's symbolic
  // analysis with the AMD ordering): C = P M P^T, L(i, j) = (C(i, j) - sum_{k<j} L(i, k) D(k)
  // L(j, k)) / D(j). No elimination-tree walk and no copy of the permuted matrix per call.
  std::vector<int> perm;                         // new index of old i
  std::vector<int> Lp, Li;                       // strictly lower L, CSC, rows sorted
  std::vector<double> Lx, D, work;               //
  std::vector<int> row_start, row_col, row_pos;  // L by rows: column k and the slot of L(j, k)
  std::vector<int> c_start, c_row, c_slot;       // C's lower columns: row and M value slot
};

QpNormalMatrix::QpNormalMatrix(const SpMat& P, const SpMat& A) : impl_(std::make_unique<Impl>()) {
  Impl& I = *impl_;
  I.n = int(P.rows());
  I.m = int(A.rows());
  if (P.cols() != I.n || A.cols() != I.n)
    throw GeometryError("QpNormalMatrix: P is " + std::to_string(P.rows()) + "x" +
                        std::to_string(P.cols()) + ", A has " + std::to_string(A.cols()) +
                        " columns");
  const RowMat Ar = A;
  std::vector<Eigen::Triplet<double>> t;
  for (int j = 0; j < I.n; ++j) {
    t.emplace_back(j, j, 0.0);
    for (SpMat::InnerIterator it(P, j); it; ++it)
      if (it.row() >= j) t.emplace_back(int(it.row()), j, 0.0);
  }
  for (int i = 0; i < I.m; ++i)
    for (RowMat::InnerIterator a(Ar, i); a; ++a)
      for (RowMat::InnerIterator b(Ar, i); b; ++b)
        if (a.col() >= b.col()) t.emplace_back(int(a.col()), int(b.col()), 0.0);
  I.M.resize(I.n, I.n);
  I.M.setFromTriplets(t.begin(), t.end());
  I.M.makeCompressed();
  const char* who = "QpNormalMatrix";
  for (int j = 0; j < I.n; ++j) {
    I.diag_slot.push_back(sparse_slot(I.M, j, j, who));
    for (SpMat::InnerIterator it(P, j); it; ++it)
      if (it.row() >= j) {
        I.p_slot.push_back(sparse_slot(I.M, int(it.row()), j, who));
        I.p_val.push_back(it.value());
      }
  }
  I.pair_start.assign(I.m + 1, 0);
  for (int i = 0; i < I.m; ++i) {
    for (RowMat::InnerIterator a(Ar, i); a; ++a)
      for (RowMat::InnerIterator b(Ar, i); b; ++b)
        if (a.col() >= b.col()) {
          I.pair_slot.push_back(sparse_slot(I.M, int(a.col()), int(b.col()), who));
          I.pair_val.push_back(a.value() * b.value());
        }
    I.pair_start[i + 1] = int(I.pair_slot.size());
  }
  // the ordering and the pattern of L from Eigen's simplicial LDL^T (structural: any values)
  Eigen::SimplicialLDLT<SpMat, Eigen::Lower, Eigen::AMDOrdering<int>> ldlt;
  {
    SpMat ones = I.M;
    for (int k = 0; k < ones.nonZeros(); ++k)
      ones.valuePtr()[k] = 0;
    for (int j = 0; j < I.n; ++j)
      ones.valuePtr()[I.diag_slot[j]] = 1;
    ldlt.compute(ones);
  }
  const auto& Pidx = ldlt.permutationP().indices();
  I.perm.assign(I.n, 0);
  for (int i = 0; i < I.n; ++i)
    I.perm[i] = Pidx.size() ? Pidx[i] : i;
  const SpMat& L = ldlt.matrixL().nestedExpression();
  I.Lp.assign(L.outerIndexPtr(), L.outerIndexPtr() + I.n + 1);
  I.Li.assign(L.innerIndexPtr(), L.innerIndexPtr() + L.nonZeros());
  for (int j = 0; j < I.n; ++j)
    std::sort(I.Li.begin() + I.Lp[j], I.Li.begin() + I.Lp[j + 1]);
  I.Lx.assign(I.Li.size(), 0.0);
  I.D.assign(I.n, 0.0);
  I.work.assign(I.n, 0.0);
  // L by rows
  I.row_start.assign(I.n + 1, 0);
  for (int i : I.Li)
    ++I.row_start[i + 1];
  for (int j = 0; j < I.n; ++j)
    I.row_start[j + 1] += I.row_start[j];
  I.row_col.resize(I.Li.size());
  I.row_pos.resize(I.Li.size());
  {
    std::vector<int> fill(I.row_start.begin(), I.row_start.end() - 1);
    for (int k = 0; k < I.n; ++k)  // columns in increasing order: rows list columns sorted
      for (int q = I.Lp[k]; q < I.Lp[k + 1]; ++q) {
        const int r = I.Li[q];
        I.row_col[fill[r]] = k;
        I.row_pos[fill[r]++] = q;
      }
  }
  // C = P M P^T, lower part by columns: which M value lands where
  I.c_start.assign(I.n + 1, 0);
  std::vector<std::array<int, 3>> entries;  // (column, row, slot)
  for (int c = 0; c < I.n; ++c)
    for (int k = I.M.outerIndexPtr()[c]; k < I.M.outerIndexPtr()[c + 1]; ++k) {
      const int a = I.perm[I.M.innerIndexPtr()[k]], b = I.perm[c];
      entries.push_back({std::min(a, b), std::max(a, b), k});
    }
  std::sort(entries.begin(), entries.end());
  for (const auto& e : entries) {
    ++I.c_start[e[0] + 1];
    I.c_row.push_back(e[1]);
    I.c_slot.push_back(e[2]);
  }
  for (int j = 0; j < I.n; ++j)
    I.c_start[j + 1] += I.c_start[j];
}

QpNormalMatrix::~QpNormalMatrix() = default;

bool QpNormalMatrix::factorize(const Eigen::VectorXd& d, double shift) {
  Impl& I = *impl_;
  double* v = I.M.valuePtr();
  std::fill(v, v + I.M.nonZeros(), 0.0);
  for (std::size_t k = 0; k < I.p_slot.size(); ++k)
    v[I.p_slot[k]] += I.p_val[k];
  for (int j = 0; j < I.n; ++j)
    v[I.diag_slot[j]] += shift;
  for (int i = 0; i < I.m; ++i)
    if (d[i] != 0)
      for (int k = I.pair_start[i]; k < I.pair_start[i + 1]; ++k)
        v[I.pair_slot[k]] += d[i] * I.pair_val[k];
  // left-looking LDL^T (see Impl)
  double* x = I.work.data();
  for (int j = 0; j < I.n; ++j) {
    for (int e = I.c_start[j]; e < I.c_start[j + 1]; ++e)
      x[I.c_row[e]] += v[I.c_slot[e]];
    for (int r = I.row_start[j]; r < I.row_start[j + 1]; ++r) {
      const int k = I.row_col[r], p = I.row_pos[r];
      const double ljk = I.Lx[p], t = ljk * I.D[k];
      x[j] -= ljk * t;
      for (int q = p + 1; q < I.Lp[k + 1]; ++q)
        x[I.Li[q]] -= I.Lx[q] * t;
    }
    const double dj = x[j];
    x[j] = 0;
    I.D[j] = dj;
    if (!(dj > 0)) {  // not positive definite (or NaN): clean up and report
      std::fill(I.work.begin(), I.work.end(), 0.0);
      return false;
    }
    for (int q = I.Lp[j]; q < I.Lp[j + 1]; ++q) {
      I.Lx[q] = x[I.Li[q]] / dj;
      x[I.Li[q]] = 0;
    }
  }
  return true;
}

Eigen::VectorXd QpNormalMatrix::solve(const Eigen::VectorXd& b) const {
  const Impl& I = *impl_;
  Eigen::VectorXd y(I.n), out(I.n);
  for (int i = 0; i < I.n; ++i)
    y[I.perm[i]] = b[i];
  for (int j = 0; j < I.n; ++j)  // L y = y
    for (int q = I.Lp[j]; q < I.Lp[j + 1]; ++q)
      y[I.Li[q]] -= I.Lx[q] * y[j];
  for (int j = 0; j < I.n; ++j)
    y[j] /= I.D[j];
  for (int j = I.n - 1; j >= 0; --j)  // L^T y = y
    for (int q = I.Lp[j]; q < I.Lp[j + 1]; ++q)
      y[j] -= I.Lx[q] * y[I.Li[q]];
  for (int i = 0; i < I.n; ++i)
    out[i] = y[I.perm[i]];
  return out;
}

}  // namespace vaultgraph::geometry
