// A sparse LDL^T factorization by rows of L ("up-looking"; Davis 2005, "Algorithm 849: a
// concise sparse Cholesky factorization package") for the QP solver's small SPD systems in
// the space of the active rows (G_S = A_S P^-1 A_S^T of qp_schur_active_set.hpp). The matrix comes
// already permuted (a fill-reducing order chosen by the caller), as its upper triangle by columns.
// Two passes:
//   - the elimination tree and L's column counts: row k of L holds the columns on the tree
//     paths from each i < k with C(i, k) != 0 up to k (Liu 1986);
//   - row k of L from the sparse triangular solve L_{0:k,0:k} D (l_k) = C_{0:k,k} along those
//     paths, d_k = C_kk - sum_i l_ki^2 d_i.
// L's columns are stored below the diagonal with their rows increasing (the first one is the
// column's parent in the tree), as the triangular solves on sparse right-hand sides need them.
#pragma once

#include <algorithm>
#include <vector>

namespace vaultgraph::geometry {

struct UpLookingLdlt {
  int n = 0;
  std::vector<int> Lp, Li, parent;  // L's columns below its unit diagonal; elimination tree
  std::vector<double> Lx, D;

  /// C (n x n, SPD) given by its upper triangle by columns: column k's rows (<= k, any order)
  /// Ci[Cp[k] .. Cp[k + 1]), values Cx. False when a pivot d_k is not above
  /// max(tiny, relative_tiny x C_kk) (C singular or nearly so in this order).
  bool factorize(int size, const std::vector<int>& Cp, const std::vector<int>& Ci,
                 const std::vector<double>& Cx, double tiny, double relative_tiny = 0) {
    n = size;
    parent.assign(n, -1);
    flag_.assign(n, -1);
    count_.assign(n, 0);
    for (int k = 0; k < n; ++k) {
      flag_[k] = k;
      for (int p = Cp[k]; p < Cp[k + 1]; ++p)
        for (int i = Ci[p]; flag_[i] != k; i = parent[i]) {
          if (parent[i] < 0) parent[i] = k;
          ++count_[i];
          flag_[i] = k;
        }
    }
    Lp.assign(n + 1, 0);
    for (int k = 0; k < n; ++k)
      Lp[k + 1] = Lp[k] + count_[k];
    Li.assign(Lp[n], 0);
    Lx.assign(Lp[n], 0.0);
    D.assign(n, 0.0);
    y_.assign(n, 0.0);
    pattern_.assign(n, 0);
    std::fill(flag_.begin(), flag_.end(), -1);
    std::fill(count_.begin(), count_.end(), 0);
    for (int k = 0; k < n; ++k) {
      int top = n;
      flag_[k] = k;
      double ckk = 0;
      for (int p = Cp[k]; p < Cp[k + 1]; ++p) {
        int i = Ci[p];
        y_[i] += Cx[p];
        if (i == k) ckk += Cx[p];
        int len = 0;
        for (; flag_[i] != k; i = parent[i]) {
          pattern_[len++] = i;
          flag_[i] = k;
        }
        while (len > 0)
          pattern_[--top] = pattern_[--len];
      }
      double d = y_[k];
      y_[k] = 0;
      for (; top < n; ++top) {
        const int i = pattern_[top];
        const double yi = y_[i];
        y_[i] = 0;
        const int end = Lp[i] + count_[i];
        for (int p = Lp[i]; p < end; ++p)
          y_[Li[p]] -= Lx[p] * yi;
        const double lki = yi / D[i];
        d -= lki * yi;
        Li[end] = k;
        Lx[end] = lki;
        ++count_[i];
      }
      D[k] = d;
      if (!(d > std::max(tiny, relative_tiny * ckk))) return false;
    }
    return true;
  }

  /// C^-1 b in place (b dense, in C's order)
  void solve(double* b) const {
    forward(b);
    backward(b);
  }
  /// L^-1 b in place
  void forward(double* b) const {
    for (int j = 0; j < n; ++j) {
      const double bj = b[j];
      if (bj != 0)
        for (int p = Lp[j]; p < Lp[j + 1]; ++p)
          b[Li[p]] -= Lx[p] * bj;
    }
  }
  /// L^-T D^-1 b in place
  void backward(double* b) const {
    for (int j = 0; j < n; ++j)
      b[j] /= D[j];
    for (int j = n - 1; j >= 0; --j) {
      double s = b[j];
      for (int p = Lp[j]; p < Lp[j + 1]; ++p)
        s -= Lx[p] * b[Li[p]];
      b[j] = s;
    }
  }

 private:
  std::vector<int> flag_, count_, pattern_;
  std::vector<double> y_;
};

}  // namespace vaultgraph::geometry
