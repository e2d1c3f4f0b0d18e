// Smoothed-aggregation AMG + PCG (see multigrid.hpp). Every kernel that touches a whole
// level runs on all cores through parallel.hpp's fixed-size chunks, so results do not depend
// on the thread count.
#include "geometry/equilibrium/multigrid.hpp"

#include <tbb/enumerable_thread_specific.h>

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <vector>

#include "geometry/core/parallel.hpp"
#include "geometry/core/types.hpp"

namespace vaultgraph::geometry {

using SpMat = Eigen::SparseMatrix<double>;
using Vec = Eigen::VectorXd;
constexpr int kMaxLevels = 25;

namespace {

// Eigen 3.4's SparseMatrix has no move constructor: std::move copies. Levels live in a
// reserved vector (never reallocated) and matrices are handed over with swap().
struct Level {
  SpMat A;  // this level's operator (symmetric, column-major: column j == row j)
  // transfer from the next finer level, both orientations so that both directions are
  // gathers (parallel without write conflicts):
  SpMat R;  // P^T (n x n_finer), column i = fine unknown i: prolongation x_f += R^T x
  SpMat P;  // n_finer x n, column J = coarse unknown J: restriction b_c = P^T r_f
  Vec inv_diag;
  std::vector<int> diag;  // per column: position of the first entry with row >= column
  // rows with an entry outside their smoother block, and their off-block sums (smoother)
  std::vector<int> block_boundary;
  std::vector<char> on_rim;  // per row: listed in block_boundary
  mutable Vec off_block;
  // work vectors of the V-cycle, allocated once (no allocation per cycle)
  mutable Vec r, b, x;
};

// The smoother is Gauss-Seidel inside blocks of kSmootherBlock consecutive unknowns and
// Jacobi between blocks ("hybrid" Gauss-Seidel, as in hypre): blocks run in parallel. The
// block size is fixed (not the thread count), so the iteration is the same on any machine.
// Forward sweeps before and backward sweeps after the coarse correction make the V-cycle
// symmetric (M_backward = M_forward^T), and for these M-matrices M + M^T - A = D + |A_offblock|
// is positive definite, so the smoother converges and CG may use the cycle. Numbered as the
// vertices are (grids and CGAL's outputs are spatially coherent), a block is a compact
// region and only its rim couples to other blocks (~5% of the rows at 1e6 unknowns).
constexpr int kSmootherBlock = 16384;
inline int block_begin(int i) {
  return i - i % kSmootherBlock;
}
inline int block_end(int i, int n) {
  return std::min(n, block_begin(i) + kSmootherBlock);
}

// y = A x (A symmetric: row i == column i), rows in parallel.
void multiply(const SpMat& A, const Vec& x, Vec& y) {
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  const double* val = A.valuePtr();
  parallel_chunks(static_cast<int>(A.rows()), kParallelChunk, [&](int i0, int i1) {
    for (int i = i0; i < i1; ++i) {
      double s = 0;
      for (int p = outer[i]; p < outer[i + 1]; ++p)
        s += val[p] * x(inner[p]);
      y(i) = s;
    }
  });
}

// y = M^T x for a column-major M (column j of M gives y_j): a gather, columns in parallel.
void multiply_transpose(const SpMat& M, const Vec& x, Vec& y, bool accumulate) {
  const int* outer = M.outerIndexPtr();
  const int* inner = M.innerIndexPtr();
  const double* val = M.valuePtr();
  parallel_chunks(static_cast<int>(M.cols()), kParallelChunk, [&](int j0, int j1) {
    for (int j = j0; j < j1; ++j) {
      double s = 0;
      for (int p = outer[j]; p < outer[j + 1]; ++p)
        s += val[p] * x(inner[p]);
      y(j) = accumulate ? y(j) + s : s;
    }
  });
}

double dot(const Vec& a, const Vec& b) {
  return parallel_sum(static_cast<int>(a.size()), [&](int i0, int i1) {
    return a.segment(i0, i1 - i0).dot(b.segment(i0, i1 - i0));
  });
}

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

// Upper bound of rho(D^-1 A): its infinity norm max_i sum_j |a_ij| / a_ii (2 for a weighted
// Laplacian). Power iteration would give rho itself, but costs 8 products with A for an omega
// that changes the convergence by nothing measurable (18 CG iterations both ways at 1e6).
double spectral_radius_bound(const SpMat& A, const Vec& inv_diag) {
  const int* outer = A.outerIndexPtr();
  const double* val = A.valuePtr();
  return parallel_max(static_cast<int>(A.rows()), [&](int i0, int i1) {
    double m = 0;
    for (int i = i0; i < i1; ++i) {
      double s = 0;
      for (int p = outer[i]; p < outer[i + 1]; ++p)
        s += std::abs(val[p]);
      m = std::max(m, s * std::abs(inv_diag(i)));
    }
    return m;
  });
}

// Backward hybrid Gauss-Seidel sweep x <- x + (D + U_block)^-1 (b - A x): the off-block
// terms use x from before the sweep (summed first, for the rim rows only), then every block
// sweeps backward on its own rows, blocks in parallel.
void gauss_seidel_backward(const Level& L, const Vec& b, Vec& x) {
  const SpMat& A = L.A;
  const int n = static_cast<int>(A.rows());
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  const double* val = A.valuePtr();
  const int rim = static_cast<int>(L.block_boundary.size());
  parallel_chunks(rim, kParallelChunk, [&](int k0, int k1) {
    for (int k = k0; k < k1; ++k) {
      const int i = L.block_boundary[k];
      const int lo = block_begin(i), hi = block_end(i, n);
      double s = 0;
      for (int p = outer[i]; p < outer[i + 1]; ++p)
        if (inner[p] < lo || inner[p] >= hi) s += val[p] * x(inner[p]);
      L.off_block(i) = s;
    }
  });
  parallel_chunks(n, kSmootherBlock, [&](int lo, int hi) {
    for (int i = hi - 1; i >= lo; --i) {
      const int d = L.diag[i];
      double s = b(i);
      if (L.on_rim[i]) {  // skip the off-block entries (their sum is in off_block)
        s -= L.off_block(i);
        for (int p = outer[i]; p < outer[i + 1]; ++p) {
          const int j = inner[p];
          if (j != i && j >= lo && j < hi) s -= val[p] * x(j);
        }
      } else {  // every entry in the block: two branch-free runs around the diagonal
        for (int p = outer[i]; p < d; ++p)
          s -= val[p] * x(inner[p]);
        // upper part backwards: x_{i+1}, updated just before, comes last, so only one
        // multiply-add per row waits for the previous row (a chain, not a stall per entry)
        for (int p = outer[i + 1] - 1; p > d; --p)
          s -= val[p] * x(inner[p]);
      }
      x(i) = s * L.inv_diag(i);
    }
  });
}

// R = P^T (nc x n, column-major: column i of R is row i of P) of the smoothed prolongator
// P = (I - omega D^-1 A) P0, P0 the aggregate indicator:
//   P(i, J) = [agg_i == J] - omega / a_ii * sum_{j: agg_j == J} a_ij,
// built row by row of P from column i of A (== row i, symmetric): O(nnz(A)), no global sort.
// Two parallel passes over the rows: the first counts each row's entries, the second writes
// them at their final place in R (so nothing but R itself is ever allocated or touched).
SpMat restriction(const SpMat& A, const Vec& inv_diag, const std::vector<int>& agg, int nc,
                  double omega) {
  const int n = static_cast<int>(A.rows());
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  const double* val = A.valuePtr();
  // row i of P into (js, vs), sorted by aggregate, exact zeros dropped; returns its length.
  // A row has at most one entry per entry of column i of A, plus its own aggregate.
  auto row = [&](int i, int* js, double* vs) {
    int end = 0;
    const double s = -omega * inv_diag(i);
    auto add = [&](int J, double v) {
      for (int q = 0; q < end; ++q)
        if (js[q] == J) {
          vs[q] += v;
          return;
        }
      int q = end++;  // insertion keeps the row sorted (rows hold a handful of aggregates)
      for (; q > 0 && js[q - 1] > J; --q) {
        js[q] = js[q - 1];
        vs[q] = vs[q - 1];
      }
      js[q] = J;
      vs[q] = v;
    };
    add(agg[i], 1.0);
    for (int p = outer[i]; p < outer[i + 1]; ++p)
      add(agg[inner[p]], s * val[p]);
    // drop exact zeros (e.g. an isolated node's 1 - omega a_ii / a_ii when omega == 1)
    int w = 0;
    for (int q = 0; q < end; ++q)
      if (vs[q] != 0.0) js[w] = js[q], vs[w] = vs[q], ++w;
    return w;
  };
  int widest = 0;
  for (int i = 0; i < n; ++i)
    widest = std::max(widest, outer[i + 1] - outer[i] + 1);
  struct Scratch {
    std::vector<int> js;
    std::vector<double> vs;
  };
  // per-thread row buffers, sized on first use (a thread may join in either pass only)
  tbb::enumerable_thread_specific<Scratch> scratch([widest] {
    return Scratch{std::vector<int>(widest), std::vector<double>(widest)};
  });
  SpMat R(nc, n);
  int* r_outer = R.outerIndexPtr();
  std::vector<int> count(n);
  parallel_chunks(n, kParallelChunk, [&](int i0, int i1) {
    Scratch& sc = scratch.local();
    for (int i = i0; i < i1; ++i)
      count[i] = row(i, sc.js.data(), sc.vs.data());
  });
  r_outer[0] = 0;
  for (int i = 0; i < n; ++i)
    r_outer[i + 1] = r_outer[i] + count[i];
  R.resizeNonZeros(r_outer[n]);
  int* r_inner = R.innerIndexPtr();
  double* r_val = R.valuePtr();
  parallel_chunks(n, kParallelChunk, [&](int i0, int i1) {
    Scratch& sc = scratch.local();   // built in scratch: before dropping zeros a row may be
    for (int i = i0; i < i1; ++i) {  // longer than its final slot
      const int m = row(i, sc.js.data(), sc.vs.data());
      std::copy(sc.js.begin(), sc.js.begin() + m, r_inner + r_outer[i]);
      std::copy(sc.vs.begin(), sc.vs.begin() + m, r_val + r_outer[i]);
    }
  });
  return R;
}

// Galerkin operator A_c = R A P, column J = R (A P(:, J)), fused: a dense accumulator with a
// marker over the fine rows for A P(:, J), then one over the coarse rows for R (.). O(nnz(P)
// * nnz per column of A + nnz(A P) * nnz per row of P); no intermediate matrix, no sort of A P.
// Blocks of coarse columns in parallel, each thread with its own accumulators; the blocks'
// columns are concatenated in order.
SpMat galerkin(const SpMat& A, const SpMat& P, const SpMat& R) {
  const int n = static_cast<int>(A.rows()), nc = static_cast<int>(P.cols());
  const int *a_outer = A.outerIndexPtr(), *a_inner = A.innerIndexPtr();
  const double* a_val = A.valuePtr();
  const int *p_outer = P.outerIndexPtr(), *p_inner = P.innerIndexPtr();
  const double* p_val = P.valuePtr();
  const int *r_outer = R.outerIndexPtr(), *r_inner = R.innerIndexPtr();
  const double* r_val = R.valuePtr();
  struct Work {
    std::vector<int> mark_f, mark_c, rows_f, rows_c;
    std::vector<double> acc_f, acc_c;
  };
  tbb::enumerable_thread_specific<Work> work;
  constexpr int kColumns = 1024;
  const int blocks = (nc + kColumns - 1) / kColumns;
  struct Block {
    std::vector<int> inner, count;
    std::vector<double> val;
  };
  std::vector<Block> out(blocks);
  parallel_chunks(blocks, 1, [&](int b0, int b1) {
    Work& w = work.local();
    if (w.mark_f.empty()) {
      w.mark_f.assign(n, -1);
      w.acc_f.resize(n);
      w.rows_f.resize(n);
      w.mark_c.assign(nc, -1);
      w.acc_c.resize(nc);
      w.rows_c.resize(nc);
    }
    // raw pointers: the compiler cannot keep vector members in registers across the stores
    int* mark_f = w.mark_f.data();
    int* mark_c = w.mark_c.data();
    int* rows_f = w.rows_f.data();
    int* rows_c = w.rows_c.data();
    double* acc_f = w.acc_f.data();
    double* acc_c = w.acc_c.data();
    for (int blk = b0; blk < b1; ++blk) {
      Block& o = out[blk];
      const int J0 = blk * kColumns, J1 = std::min(nc, J0 + kColumns);
      o.count.resize(J1 - J0);
      o.inner.reserve(static_cast<std::size_t>(J1 - J0) * 20);
      o.val.reserve(o.inner.capacity());
      for (int J = J0; J < J1; ++J) {
        int nf = 0;
        for (int q = p_outer[J]; q < p_outer[J + 1]; ++q) {
          const int k = p_inner[q];
          const double pk = p_val[q];
          for (int t = a_outer[k]; t < a_outer[k + 1]; ++t) {
            const int i = a_inner[t];
            if (mark_f[i] != J) {
              mark_f[i] = J;
              acc_f[i] = a_val[t] * pk;
              rows_f[nf++] = i;
            } else {
              acc_f[i] += a_val[t] * pk;
            }
          }
        }
        int ncr = 0;
        for (int f = 0; f < nf; ++f) {
          const int i = rows_f[f];
          const double v = acc_f[i];
          for (int t = r_outer[i]; t < r_outer[i + 1]; ++t) {
            const int I = r_inner[t];
            if (mark_c[I] != J) {
              mark_c[I] = J;
              acc_c[I] = r_val[t] * v;
              rows_c[ncr++] = I;
            } else {
              acc_c[I] += r_val[t] * v;
            }
          }
        }
        std::sort(rows_c, rows_c + ncr);
        for (int k = 0; k < ncr; ++k) {
          o.inner.push_back(rows_c[k]);
          o.val.push_back(acc_c[rows_c[k]]);
        }
        o.count[J - J0] = ncr;
      }
    }
  });
  std::size_t total = 0;
  for (const Block& o : out)
    total += o.inner.size();
  SpMat Ac(nc, nc);
  Ac.resizeNonZeros(static_cast<Eigen::Index>(total));
  int* c_outer = Ac.outerIndexPtr();
  c_outer[0] = 0;
  std::size_t at = 0;
  for (int blk = 0; blk < blocks; ++blk) {
    const Block& o = out[blk];
    std::copy(o.inner.begin(), o.inner.end(), Ac.innerIndexPtr() + at);
    std::copy(o.val.begin(), o.val.end(), Ac.valuePtr() + at);
    for (std::size_t k = 0; k < o.count.size(); ++k)
      c_outer[blk * kColumns + k + 1] = c_outer[blk * kColumns + k] + o.count[k];
    at += o.inner.size();
  }
  return Ac;
}

// Pre-smoothing from x = 0 (forward hybrid Gauss-Seidel, x = (D + L_block)^-1 b) and its
// residual, one pass over A instead of two. Forward Gauss-Seidel from zero reads only the
// in-block lower triangle (x_j = 0 for later j and, at the start, in other blocks); after it
// row i satisfies b_i - sum_{j in block, j <= i} a_ij x_j = 0, so r = b - A x is
// r_i = -sum_{j > i or j outside i's block} a_ij x_j.
void presmooth_residual(const Level& L, const Vec& b, Vec& x, Vec& r) {
  const SpMat& A = L.A;
  const int n = static_cast<int>(A.rows());
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  const double* val = A.valuePtr();
  parallel_chunks(n, kSmootherBlock, [&](int lo, int hi) {
    for (int i = lo; i < hi; ++i) {
      double s = b(i);
      if (L.on_rim[i]) {
        for (int p = outer[i]; p < L.diag[i]; ++p)
          if (inner[p] >= lo) s -= val[p] * x(inner[p]);
      } else {
        for (int p = outer[i]; p < L.diag[i]; ++p)
          s -= val[p] * x(inner[p]);
      }
      x(i) = s * L.inv_diag(i);
    }
  });
  parallel_chunks(n, kParallelChunk, [&](int i0, int i1) {
    for (int i = i0; i < i1; ++i) {
      double s = 0;
      if (L.on_rim[i]) {
        const int lo = block_begin(i);
        for (int p = outer[i]; p < outer[i + 1]; ++p)
          if (inner[p] > i || inner[p] < lo) s -= val[p] * x(inner[p]);
      } else {
        for (int p = L.diag[i] + 1; p < outer[i + 1]; ++p)
          s -= val[p] * x(inner[p]);
      }
      r(i) = s;
    }
  });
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
    presmooth_residual(L, b, x, L.r);          // x = GS(0), r = b - A x
    multiply_transpose(C.P, L.r, C.b, false);  // b_c = P^T r
    vcycle(l + 1, C.b, C.x);
    multiply_transpose(C.R, C.x, x, true);  // x += P x_c (P = R^T)
    gauss_seidel_backward(L, b, x);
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
    const double omega = 4.0 / (3.0 * spectral_radius_bound(L.A, L.inv_diag));
    levels.emplace_back();  // reserved: L stays valid
    Level& C = levels.back();
    {
      SpMat R = restriction(L.A, L.inv_diag, agg, nc, omega);
      SpMat P = R.transpose();
      SpMat Ac = galerkin(L.A, P, R);
      C.A.swap(Ac);
      C.R.swap(R);
      C.P.swap(P);
    }
  }
  for (auto& L : levels) {
    const int n = static_cast<int>(L.A.rows());
    L.diag.resize(n);
    const int* outer = L.A.outerIndexPtr();
    const int* inner = L.A.innerIndexPtr();
    for (int j = 0; j < n; ++j)  // rows are sorted within each column
      L.diag[j] =
          static_cast<int>(std::lower_bound(inner + outer[j], inner + outer[j + 1], j) - inner);
    L.block_boundary.clear();
    L.on_rim.assign(n, 0);
    // rim rows take the smoother's careful path: entries outside the block, or (never for an
    // SPD matrix, but then nothing is assumed) no stored diagonal
    for (int i = 0; i < n; ++i)
      if (outer[i + 1] == outer[i] || inner[outer[i]] < block_begin(i) ||
          inner[outer[i + 1] - 1] >= block_end(i, n) || L.diag[i] == outer[i + 1] ||
          inner[L.diag[i]] != i)
        L.block_boundary.push_back(i), L.on_rim[i] = 1;
    L.off_block = Vec::Zero(n);
    L.r.resize(L.A.rows());
    L.b.resize(L.A.rows());
    L.x.resize(L.A.rows());
  }
  coarse.compute(levels.back().A);
  if (coarse.info() != Eigen::Success)
    throw GeometryError("multigrid: coarsest system could not be factorized");
}

Vec AmgSolver::solve(const Vec& b, const Vec* x0, double height_tolerance) const {
  const Impl& m = *impl_;
  const double htol = std::max(m.opt.height_tolerance, height_tolerance);
  if (m.levels.empty()) throw GeometryError("multigrid: solve() before compute()");
  const SpMat& A = m.levels.front().A;
  const int n = static_cast<int>(b.size());
  Vec x = x0 ? *x0 : Vec::Zero(n);
  Vec r(n), Ap(n);
  multiply(A, x, Ap);
  parallel_chunks(n, kParallelChunk, [&](int i0, int i1) {
    r.segment(i0, i1 - i0) = b.segment(i0, i1 - i0) - Ap.segment(i0, i1 - i0);
  });
  const double bnorm = std::sqrt(dot(b, b));
  m.height_error = 0;
  if (bnorm == 0) {
    m.iterations = 0;
    m.residual = 0;
    return Vec::Zero(n);
  }
  Vec z(n);
  m.vcycle(0, r, z);
  Vec p = z;
  double rz = dot(r, z);
  // height-error estimate: e_k = x* - x_k = sum_{j>k} alpha_j p_j; the steps shrink
  // geometrically with the contraction q of the preconditioned iteration, so
  // |e_k|_inf <= |alpha_k p_k|_inf q / (1 - q), q estimated as the larger of the last two
  // ratios of successive step sizes (kept in [0.1, 0.95]; 0.95 disables the test).
  double step_prev = 0, ratio_prev = 0.95;
  for (int k = 1; k <= m.opt.max_iterations; ++k) {
    multiply(A, p, Ap);
    const double alpha = rz / dot(p, Ap);
    // x += alpha p, r -= alpha Ap, and |r|^2, |p|_inf, |x|_inf in the same pass
    struct Norms {
      double rr = 0, p_inf = 0, x_inf = 0;
    };
    Norms norms;
    for (const Norms& c : chunk_partials(n, [&](int i0, int i1) {
           const int len = i1 - i0;
           x.segment(i0, len) += alpha * p.segment(i0, len);
           r.segment(i0, len) -= alpha * Ap.segment(i0, len);
           return Norms{r.segment(i0, len).squaredNorm(),
                        p.segment(i0, len).lpNorm<Eigen::Infinity>(),
                        x.segment(i0, len).lpNorm<Eigen::Infinity>()};
         })) {
      norms.rr += c.rr;
      norms.p_inf = std::max(norms.p_inf, c.p_inf);
      norms.x_inf = std::max(norms.x_inf, c.x_inf);
    }
    m.iterations = k;
    m.residual = std::sqrt(norms.rr) / bnorm;
    const double step = std::abs(alpha) * norms.p_inf;
    const double ratio = step_prev > 0 ? step / step_prev : 0.95;
    const double q = std::clamp(std::max(ratio, ratio_prev), 0.1, 0.95);
    m.height_error = step * q / (1 - q);
    step_prev = step;
    ratio_prev = ratio;
    if (m.residual <= m.opt.tolerance) return x;
    if (htol > 0 && k >= 3 && q < 0.95 && m.height_error <= htol * norms.x_inf) return x;
    m.vcycle(0, r, z);
    const double rz_new = dot(r, z);
    const double beta = rz_new / rz;
    parallel_chunks(n, kParallelChunk, [&](int i0, int i1) {
      p.segment(i0, i1 - i0) = z.segment(i0, i1 - i0) + beta * p.segment(i0, i1 - i0);
    });
    rz = rz_new;
  }
  throw GeometryError("multigrid CG did not converge in " + std::to_string(m.opt.max_iterations) +
                      " iterations (relative residual " + std::to_string(m.residual) + ")");
}

std::size_t AmgSolver::approx_bytes() const {
  auto matrix = [](const SpMat& M) {
    return static_cast<std::size_t>(M.nonZeros()) * (sizeof(double) + sizeof(int)) +
           static_cast<std::size_t>(M.outerSize() + 1) * sizeof(int);
  };
  std::size_t bytes = 0;
  for (const Level& L : impl_->levels)
    bytes += matrix(L.A) + matrix(L.R) + matrix(L.P) +
             static_cast<std::size_t>(L.A.rows()) * (6 * sizeof(double) + sizeof(int) + 1) +
             L.block_boundary.size() * sizeof(int);
  return bytes;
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
