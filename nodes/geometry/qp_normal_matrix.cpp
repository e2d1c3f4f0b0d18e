// P + shift I + sum_i d_i a_i a_i^T on a fixed pattern (see qp_normal_matrix.hpp).
#include "geometry/qp_normal_matrix.hpp"

#include <Eigen/SparseCholesky>
#include <algorithm>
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
  Eigen::SimplicialLDLT<SpMat, Eigen::Lower, Eigen::AMDOrdering<int>> ldlt;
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
  I.ldlt.analyzePattern(I.M);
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
  I.ldlt.factorize(I.M);
  return I.ldlt.info() == Eigen::Success && (I.ldlt.vectorD().array() > 0).all();
}

Eigen::VectorXd QpNormalMatrix::solve(const Eigen::VectorXd& b) const {
  return impl_->ldlt.solve(b);
}

}  // namespace vaultgraph::geometry
