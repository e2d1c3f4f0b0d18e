// Smoothed-aggregation AMG + PCG (see multigrid.hpp).
#include "geometry/multigrid.hpp"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <vector>

#include "geometry/types.hpp"

namespace vaultgraph::geometry {

using SpMat = Eigen::SparseMatrix<double>;
using Vec = Eigen::VectorXd;
constexpr int kMaxLevels = 25;

namespace {

// Eigen 3.4's SparseMatrix has no move constructor: std::move copies. Levels live in a
// reserved vector (never reallocated) and matrices are handed over with swap().
struct Level {
  SpMat A;  // this level's operator (symmetric, column-major: column j == row j)
  SpMat R;  // restriction from the next finer level, P^T (n x n_finer); prolongation = R^T
  Vec inv_diag;
  std::vector<int> diag;  // per column: position of the first entry with row >= column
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
  Vec x = Vec::LinSpaced(A.rows(), 1.0, 2.0), y(A.rows());
  double rho = 1.0;
  for (int k = 0; k < 8; ++k) {  // 8 steps: rho to a few %, enough for omega
    y.noalias() = A * x;
    y.array() *= inv_diag.array();
    rho = y.norm() / x.norm();
    x.swap(y);
    x /= x.norm();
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

// R = P^T (nc x n, column-major: column i of R is row i of P) of the smoothed prolongator
// P = (I - omega D^-1 A) P0, P0 the aggregate indicator:
//   P(i, J) = [agg_i == J] - omega / a_ii * sum_{j: agg_j == J} a_ij,
// built row by row of P from column i of A (== row i, symmetric): O(nnz(A)), no global sort.
SpMat restriction(const SpMat& A, const Vec& inv_diag, const std::vector<int>& agg, int nc,
                  double omega) {
  const int n = static_cast<int>(A.rows());
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  const double* val = A.valuePtr();
  // written straight into R's storage, sized for the bound nnz(A) + n (a row of P has at most
  // one entry per entry of column i of A, plus its own aggregate) and trimmed at the end;
  // pages past the final count are never touched
  SpMat R(nc, n);
  R.resizeNonZeros(A.nonZeros() + n);
  int* r_outer = R.outerIndexPtr();
  int* r_inner = R.innerIndexPtr();
  double* r_val = R.valuePtr();
  int count = 0;
  r_outer[0] = 0;
  for (int i = 0; i < n; ++i) {
    const int row_start = count;
    const double s = -omega * inv_diag(i);
    auto add = [&](int J, double v) {
      for (int q = row_start; q < count; ++q)
        if (r_inner[q] == J) {
          r_val[q] += v;
          return;
        }
      // insertion keeps the row sorted by J (rows hold a handful of aggregates)
      int q = count++;
      for (; q > row_start && r_inner[q - 1] > J; --q) {
        r_inner[q] = r_inner[q - 1];
        r_val[q] = r_val[q - 1];
      }
      r_inner[q] = J;
      r_val[q] = v;
    };
    add(agg[i], 1.0);
    for (int p = outer[i]; p < outer[i + 1]; ++p)
      add(agg[inner[p]], s * val[p]);
    // drop exact zeros (e.g. an isolated node's 1 - omega a_ii / a_ii when omega == 1)
    int w = row_start;
    for (int q = row_start; q < count; ++q)
      if (r_val[q] != 0.0) r_inner[w] = r_inner[q], r_val[w] = r_val[q], ++w;
    count = w;
    r_outer[i + 1] = count;
  }
  R.resizeNonZeros(count);  // shrinks the size only, no reallocation
  return R;
}

// Galerkin operator A_c = R A P, column J = R (A P(:, J)), fused: a dense accumulator with a
// marker over the fine rows for A P(:, J), then one over the coarse rows for R (.). O(nnz(P)
// * nnz per column of A + nnz(A P) * nnz per row of P); no intermediate matrix, no sort of A P.
SpMat galerkin(const SpMat& A, const SpMat& P, const SpMat& R) {
  const int n = static_cast<int>(A.rows()), nc = static_cast<int>(P.cols());
  const int *a_outer = A.outerIndexPtr(), *a_inner = A.innerIndexPtr();
  const double* a_val = A.valuePtr();
  const int *p_outer = P.outerIndexPtr(), *p_inner = P.innerIndexPtr();
  const double* p_val = P.valuePtr();
  const int *r_outer = R.outerIndexPtr(), *r_inner = R.innerIndexPtr();
  const double* r_val = R.valuePtr();
  std::vector<int> mark_f(n, -1), mark_c(nc, -1), rows_f, rows_c;
  std::vector<double> acc_f(n), acc_c(nc);
  std::vector<int> c_outer(nc + 1, 0), c_inner;
  std::vector<double> c_val;
  c_inner.reserve(static_cast<std::size_t>(nc) * 16);
  c_val.reserve(c_inner.capacity());
  for (int J = 0; J < nc; ++J) {
    rows_f.clear();
    for (int q = p_outer[J]; q < p_outer[J + 1]; ++q) {
      const int k = p_inner[q];
      const double pk = p_val[q];
      for (int t = a_outer[k]; t < a_outer[k + 1]; ++t) {
        const int i = a_inner[t];
        if (mark_f[i] != J) {
          mark_f[i] = J;
          acc_f[i] = 0.0;
          rows_f.push_back(i);
        }
        acc_f[i] += a_val[t] * pk;
      }
    }
    rows_c.clear();
    for (int i : rows_f) {
      const double v = acc_f[i];
      for (int t = r_outer[i]; t < r_outer[i + 1]; ++t) {
        const int I = r_inner[t];
        if (mark_c[I] != J) {
          mark_c[I] = J;
          acc_c[I] = 0.0;
          rows_c.push_back(I);
        }
        acc_c[I] += r_val[t] * v;
      }
    }
    std::sort(rows_c.begin(), rows_c.end());
    for (int I : rows_c) {
      c_inner.push_back(I);
      c_val.push_back(acc_c[I]);
    }
    c_outer[J + 1] = static_cast<int>(c_inner.size());
  }
  SpMat Ac(nc, nc);
  Ac.resizeNonZeros(static_cast<Eigen::Index>(c_inner.size()));
  std::copy(c_outer.begin(), c_outer.end(), Ac.outerIndexPtr());
  std::copy(c_inner.begin(), c_inner.end(), Ac.innerIndexPtr());
  std::copy(c_val.begin(), c_val.end(), Ac.valuePtr());
  return Ac;
}

// Pre-smoothing from x = 0 and its residual, one pass over A instead of two. Forward
// Gauss-Seidel from zero reads only the lower triangle (x_j = 0 for j > i when row i is
// updated); afterwards row i satisfies b_i - sum_{j<=i} a_ij x_j = 0 (what the sweep solved),
// so r = b - A x is r_i = -sum_{j>i} a_ij x_j: the upper triangle.
void presmooth_residual(const SpMat& A, const Vec& inv_diag, const std::vector<int>& diag,
                        const Vec& b, Vec& x, Vec& r) {
  const int n = static_cast<int>(A.rows());
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  const double* val = A.valuePtr();
  for (int i = 0; i < n; ++i) {
    double s = b(i);
    for (int p = outer[i]; p < diag[i]; ++p)
      s -= val[p] * x(inner[p]);
    x(i) = s * inv_diag(i);
  }
  for (int i = 0; i < n; ++i) {
    double s = 0;
    for (int p = diag[i]; p < outer[i + 1]; ++p)
      if (inner[p] != i) s -= val[p] * x(inner[p]);
    r(i) = s;
  }
}

}  // namespace

struct AmgSolver::Impl {
  Options opt;
  std::vector<Level> levels;
  Eigen::SimplicialLDLT<SpMat> coarse;
  mutable int iterations = 0;
  mutable double residual = 0;
  mutable double height_error = 0;

  void setup();

  // x = V-cycle(b) on level l, starting from x = 0 (x is overwritten)
  void vcycle(std::size_t l, const Vec& b, Vec& x) const {
    if (l + 1 == levels.size()) {
      x = coarse.solve(b);
      return;
    }
    const Level& L = levels[l];
    const Level& C = levels[l + 1];
    presmooth_residual(L.A, L.inv_diag, L.diag, b, x, L.r);  // x = GS(0), r = b - A x
    C.b.noalias() = C.R * L.r;
    vcycle(l + 1, C.b, C.x);
    x.noalias() += C.R.transpose() * C.x;  // P = R^T: a gather over the columns of R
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

void AmgSolver::compute(const SpMat& A) {
  SpMat copy = A;
  compute(std::move(copy));
}

void AmgSolver::compute(SpMat&& A) {
  Impl& m = *impl_;
  m.levels.clear();
  m.levels.reserve(kMaxLevels + 1);
  m.levels.emplace_back();
  m.levels.back().A.swap(A);
  m.setup();
}

Eigen::SparseMatrix<double> AmgSolver::release_matrix() {
  SpMat out;
  if (!impl_->levels.empty()) out.swap(impl_->levels.front().A);
  impl_->levels.clear();
  return out;
}

void AmgSolver::Impl::setup() {
  for (;;) {
    Level& L = levels.back();
    L.A.makeCompressed();
    L.inv_diag = L.A.diagonal().cwiseInverse();
    const int n = static_cast<int>(L.A.rows());
    if (n <= opt.coarse_size || static_cast<int>(levels.size()) >= kMaxLevels) break;
    int nc = 0;
    const std::vector<int> agg = aggregate(L.A, opt.strength, nc);
    if (nc >= n * 0.9) break;  // coarsening stalled
    const double omega = 4.0 / (3.0 * spectral_radius(L.A, L.inv_diag));
    levels.emplace_back();  // reserved: L stays valid
    Level& C = levels.back();
    {
      SpMat R = restriction(L.A, L.inv_diag, agg, nc, omega);
      const SpMat P = R.transpose();  // only for the Galerkin product, freed right after
      SpMat Ac = galerkin(L.A, P, R);
      C.A.swap(Ac);
      C.R.swap(R);
    }
  }
  for (auto& L : levels) {
    const int n = static_cast<int>(L.A.rows());
    L.diag.resize(n);
    for (int j = 0; j < n; ++j) {  // rows are sorted within each column
      const int* first = L.A.innerIndexPtr() + L.A.outerIndexPtr()[j];
      const int* last = L.A.innerIndexPtr() + L.A.outerIndexPtr()[j + 1];
      L.diag[j] = static_cast<int>(std::lower_bound(first, last, j) - L.A.innerIndexPtr());
    }
    L.r.resize(L.A.rows());
    L.b.resize(L.A.rows());
    L.x.resize(L.A.rows());
  }
  coarse.compute(levels.back().A);
  if (coarse.info() != Eigen::Success)
    throw GeometryError("multigrid: coarsest system could not be factorized");
}

Vec AmgSolver::solve(const Vec& b, const Vec* x0) const {
  const Impl& m = *impl_;
  if (m.levels.empty()) throw GeometryError("multigrid: solve() before compute()");
  const SpMat& A = m.levels.front().A;
  Vec x = x0 ? *x0 : Vec::Zero(b.size());
  Vec r = b - A * x;
  const double bnorm = b.norm();
  m.height_error = 0;
  if (bnorm == 0) {
    m.iterations = 0;
    m.residual = 0;
    return Vec::Zero(b.size());
  }
  Vec z(b.size()), Ap(b.size());
  m.vcycle(0, r, z);
  Vec p = z;
  double rz = r.dot(z);
  // height-error estimate: e_k = x* - x_k = sum_{j>k} alpha_j p_j; the steps shrink
  // geometrically with the contraction q of the preconditioned iteration, so
  // |e_k|_inf <= |alpha_k p_k|_inf q / (1 - q), q estimated as the larger of the last two
  // ratios of successive step sizes (kept in [0.1, 0.95]; 0.95 disables the test).
  double step_prev = 0, ratio_prev = 0.95;
  for (int k = 1; k <= m.opt.max_iterations; ++k) {
    Ap.noalias() = A * p;
    const double alpha = rz / p.dot(Ap);
    x += alpha * p;
    r -= alpha * Ap;
    m.iterations = k;
    m.residual = r.norm() / bnorm;
    const double step = std::abs(alpha) * p.lpNorm<Eigen::Infinity>();
    const double ratio = step_prev > 0 ? step / step_prev : 0.95;
    const double q = std::clamp(std::max(ratio, ratio_prev), 0.1, 0.95);
    m.height_error = step * q / (1 - q);
    step_prev = step;
    ratio_prev = ratio;
    if (m.residual <= m.opt.tolerance) return x;
    if (m.opt.height_tolerance > 0 && k >= 3 && q < 0.95 &&
        m.height_error <= m.opt.height_tolerance * x.lpNorm<Eigen::Infinity>())
      return x;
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
double AmgSolver::height_error_estimate() const {
  return impl_->height_error;
}

}  // namespace vaultgraph::geometry
