// Smoothed-aggregation AMG + PCG (see multigrid.hpp).
#include "geometry/multigrid.hpp"

#include <Eigen/SparseCholesky>
#include <cmath>
#include <vector>

#include "geometry/types.hpp"

namespace vaultgraph::geometry {

using SpMat = Eigen::SparseMatrix<double>;
using Vec = Eigen::VectorXd;

namespace {

struct Level {
  SpMat A;  // this level's operator (symmetric, column-major: column j == row j)
  SpMat P;  // prolongation to this level from the next coarser one (n x n_coarse)
  SpMat R;  // P^T
  Vec inv_diag;
  // work vectors of the V-cycle, allocated once (no allocation per cycle)
  mutable Vec r, b, x;
};

// Greedy aggregation over strong connections; returns aggregate index per node.
std::vector<int> aggregate(const SpMat& A, double theta, int& count) {
  const int n = static_cast<int>(A.rows());
  std::vector<double> maxoff(n, 0.0);
  for (int j = 0; j < n; ++j)
    for (SpMat::InnerIterator it(A, j); it; ++it)
      if (it.row() != j) maxoff[j] = std::max(maxoff[j], std::abs(it.value()));
  auto strong = [&](int i, int j, double v) { return i != j && std::abs(v) >= theta * maxoff[j]; };
  std::vector<int> agg(n, -1);
  count = 0;
  // pass 1: a node with no aggregated strong neighbour seeds an aggregate with them
  for (int i = 0; i < n; ++i) {
    if (agg[i] >= 0) continue;
    bool free = true;
    for (SpMat::InnerIterator it(A, i); it && free; ++it)
      if (strong(static_cast<int>(it.row()), i, it.value()) && agg[it.row()] >= 0) free = false;
    if (!free) continue;
    agg[i] = count;
    for (SpMat::InnerIterator it(A, i); it; ++it)
      if (strong(static_cast<int>(it.row()), i, it.value())) agg[it.row()] = count;
    ++count;
  }
  // pass 2: leftovers join the aggregate of their strongest aggregated neighbour
  for (int i = 0; i < n; ++i) {
    if (agg[i] >= 0) continue;
    double best = -1;
    int a = -1;
    for (SpMat::InnerIterator it(A, i); it; ++it)
      if (it.row() != i && agg[it.row()] >= 0 && std::abs(it.value()) > best)
        best = std::abs(it.value()), a = agg[it.row()];
    agg[i] = a >= 0 ? a : count++;  // isolated node: its own aggregate
  }
  return agg;
}

// rho(D^-1 A) by a few power iterations (deterministic start vector).
double spectral_radius(const SpMat& A, const Vec& inv_diag) {
  Vec x = Vec::LinSpaced(A.rows(), 1.0, 2.0);
  double rho = 1.0;
  for (int k = 0; k < 8; ++k) {  // 8 steps: rho to a few %, enough for omega
    Vec y = inv_diag.cwiseProduct(A * x);
    rho = y.norm() / x.norm();
    x = y / y.norm();
  }
  return rho;
}

// Symmetric matrix, column j holds row j: one Gauss-Seidel sweep, forward or backward.
void gauss_seidel(const SpMat& A, const Vec& inv_diag, const Vec& b, Vec& x, bool forward) {
  const int n = static_cast<int>(A.rows());
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  const double* val = A.valuePtr();
  for (int k = 0; k < n; ++k) {
    const int i = forward ? k : n - 1 - k;
    double s = b(i);
    for (int p = outer[i]; p < outer[i + 1]; ++p)
      if (inner[p] != i) s -= val[p] * x(inner[p]);
    x(i) = s * inv_diag(i);
  }
}

}  // namespace

struct AmgSolver::Impl {
  Options opt;
  std::vector<Level> levels;
  Eigen::SimplicialLDLT<SpMat> coarse;
  mutable int iterations = 0;
  mutable double residual = 0;

  // x = V-cycle(b) on level l, starting from x = 0 (x is overwritten)
  void vcycle(std::size_t l, const Vec& b, Vec& x) const {
    if (l + 1 == levels.size()) {
      x = coarse.solve(b);
      return;
    }
    const Level& L = levels[l];
    const Level& C = levels[l + 1];
    x.setZero();
    gauss_seidel(L.A, L.inv_diag, b, x, true);
    L.r.noalias() = L.A * x;
    L.r = b - L.r;
    C.b.noalias() = C.R * L.r;
    vcycle(l + 1, C.b, C.x);
    x.noalias() += C.P * C.x;
    gauss_seidel(L.A, L.inv_diag, b, x, false);
  }
};

AmgSolver::AmgSolver() : AmgSolver(Options{}) {}
AmgSolver::AmgSolver(const Options& o) : impl_(std::make_unique<Impl>()) {
  impl_->opt = o;
}
AmgSolver::~AmgSolver() = default;
AmgSolver::AmgSolver(AmgSolver&&) noexcept = default;
AmgSolver& AmgSolver::operator=(AmgSolver&&) noexcept = default;

void AmgSolver::compute(const SpMat& A0) {
  Impl& m = *impl_;
  m.levels.clear();
  m.levels.emplace_back();
  m.levels.back().A = A0;
  for (;;) {
    Level& L = m.levels.back();
    L.A.makeCompressed();
    L.inv_diag = L.A.diagonal().cwiseInverse();
    const int n = static_cast<int>(L.A.rows());
    if (n <= m.opt.coarse_size || m.levels.size() >= 25) break;
    int nc = 0;
    const std::vector<int> agg = aggregate(L.A, m.opt.strength, nc);
    if (nc >= n * 0.9) break;  // coarsening stalled
    const double omega = 4.0 / (3.0 * spectral_radius(L.A, L.inv_diag));
    // P = (I - omega D^-1 A) P0:  P(i, agg[j]) = [agg[i] == agg[j]] - omega a_ij / a_ii,
    // assembled directly from the entries of A (column j of A is row j: symmetric)
    // Column J of P gathers the columns of A over the members of aggregate J (counting
    // sort by aggregate, dense accumulator with a marker): O(nnz), no triplet sort.
    SpMat P(n, nc);
    {
      std::vector<int> first(nc + 1, 0), members(n);
      for (int i = 0; i < n; ++i)
        ++first[agg[i] + 1];
      for (int J = 0; J < nc; ++J)
        first[J + 1] += first[J];
      {
        std::vector<int> fill(first.begin(), first.end() - 1);
        for (int i = 0; i < n; ++i)
          members[fill[agg[i]]++] = i;
      }
      std::vector<int> outer(nc + 1, 0), inner, mark(n, -1), rows;
      std::vector<double> values, acc(n, 0.0);
      inner.reserve(static_cast<std::size_t>(L.A.nonZeros()) + n);
      values.reserve(inner.capacity());
      for (int J = 0; J < nc; ++J) {
        rows.clear();
        auto add = [&](int i, double v) {
          if (mark[i] != J) mark[i] = J, acc[i] = 0.0, rows.push_back(i);
          acc[i] += v;
        };
        for (int k = first[J]; k < first[J + 1]; ++k) {
          const int j = members[k];
          add(j, 1.0);
          for (SpMat::InnerIterator it(L.A, j); it; ++it) {
            const int i = static_cast<int>(it.row());
            add(i, -omega * it.value() * L.inv_diag(i));
          }
        }
        std::sort(rows.begin(), rows.end());
        for (int i : rows) {
          if (acc[i] == 0.0) continue;
          inner.push_back(i);
          values.push_back(acc[i]);
        }
        outer[J + 1] = static_cast<int>(inner.size());
      }
      P.resizeNonZeros(static_cast<Eigen::Index>(inner.size()));
      std::copy(outer.begin(), outer.end(), P.outerIndexPtr());
      std::copy(inner.begin(), inner.end(), P.innerIndexPtr());
      std::copy(values.begin(), values.end(), P.valuePtr());
    }
    Level next;
    next.R = P.transpose();
    const SpMat AP = L.A * P;
    next.A = next.R * AP;
    next.P = std::move(P);
    m.levels.push_back(std::move(next));
  }
  for (auto& L : m.levels) {
    L.r.resize(L.A.rows());
    L.b.resize(L.A.rows());
    L.x.resize(L.A.rows());
  }
  m.coarse.compute(m.levels.back().A);
  if (m.coarse.info() != Eigen::Success)
    throw GeometryError("multigrid: coarsest system could not be factorized");
}

Vec AmgSolver::solve(const Vec& b, const Vec* x0) const {
  const Impl& m = *impl_;
  const SpMat& A = m.levels.front().A;
  Vec x = x0 ? *x0 : Vec::Zero(b.size());
  Vec r = b - A * x;
  const double bnorm = b.norm();
  if (bnorm == 0) {
    m.iterations = 0;
    m.residual = 0;
    return Vec::Zero(b.size());
  }
  Vec z(b.size()), Ap(b.size());
  m.vcycle(0, r, z);
  Vec p = z;
  double rz = r.dot(z);
  for (int k = 1; k <= m.opt.max_iterations; ++k) {
    Ap.noalias() = A * p;
    const double alpha = rz / p.dot(Ap);
    x += alpha * p;
    r -= alpha * Ap;
    m.iterations = k;
    m.residual = r.norm() / bnorm;
    if (m.residual <= m.opt.tolerance) return x;
    m.vcycle(0, r, z);
    const double rz_new = r.dot(z);
    p = z + (rz_new / rz) * p;
    rz = rz_new;
  }
  throw GeometryError("multigrid CG did not converge in " + std::to_string(m.opt.max_iterations) +
                      " iterations (relative residual " + std::to_string(m.residual) + ")");
}

int AmgSolver::levels() const {
  return static_cast<int>(impl_->levels.size());
}
int AmgSolver::iterations() const {
  return impl_->iterations;
}
double AmgSolver::relative_residual() const {
  return impl_->residual;
}

}  // namespace vaultgraph::geometry
