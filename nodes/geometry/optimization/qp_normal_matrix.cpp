// P + shift I + sum_i d_i a_i a_i^T on a fixed pattern, factorized by a supernodal LDL^T (see
// qp_normal_matrix.hpp).
//
// Symbolic analysis, once (permuted indices, C = Perm M Perm^T):
//   - AMD ordering of M's pattern (Eigen's, as its SimplicialLDLT would compute it);
//   - elimination tree and the pattern of L by row subtrees: row i of L holds every column on
//     the tree paths from the k < i with C(i, k) != 0 up to i (Liu 1986; Davis, "Direct
//     Methods for Sparse Linear Systems", Sec. 4.1);
//   - supernodes: runs of columns j, j+1, ... with parent(j) = j + 1 and
//     struct(L(:, j)) = {j + 1} u struct(L(:, j + 1)), then merged with their parent run
//     while the panel stays dense enough (relaxed supernodes, CHOLMOD's thresholds: explicit
//     zeros buy longer dense loops and fewer updates); one dense column-major panel each (its
//     rows: its own columns, then the rows below its last column);
//   - every value of M (P's entries, the shift, a_ia a_ib of each row) goes straight to its
//     place in a panel.
// Numeric factorization, per supernode J in order (left-looking):
//   L_J <- C_J - sum_{K below J} L_K(R, :) D_K L_K(R_J, :)^T   (R: K's rows from J's first
//   column on; one dense product per descendant, then scattered into J's rows), then a dense
//   LDL^T of J's diagonal block and L_J's rows below it divided by it.
// The dense loops run over contiguous columns where a column-by-column LDL^T scatters one
// entry at a time: on QPEdit's normal matrix at 683 unknowns (15,700 entries in L, 120
// supernodes from 378 by the structure rule) one factorization takes 0.10 ms instead of 0.17 ms;
// with register blocks of 4 x 8 in both dense steps, at 758 unknowns (19,116 entries, 130
// supernodes) 0.131 -> 0.115 ms on a slower host, with the same bits; a solve, 4 columns at a
// time in both passes, 0.034 -> 0.027 ms.
// Optionally (two_threads) independent subtrees of the supernodal tree factorize on two
// threads, their ancestors after (plan_threads); the same bits. Off by default: QPEdit's tree
// has 60 % of its work in the ancestors, and the split pays only with an idle second core.
#include "geometry/optimization/qp_normal_matrix.hpp"

#include <tbb/parallel_invoke.h>
#include <tbb/task_arena.h>
#include <Eigen/OrderingMethods>
#include <algorithm>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "geometry/core/bucket_sort.hpp"
#include "geometry/core/types.hpp"

namespace vaultgraph::geometry {

using SpMat = Eigen::SparseMatrix<double>;
using RowMat = Eigen::SparseMatrix<double, Eigen::RowMajor>;

// The supernodal factor: panels and the symbolic data the numeric steps walk.
struct Panels {
  // supernodes J: columns [col[J], col[J + 1]), rows rows[row[J] .. row[J + 1]) (the first
  // ones its own columns), panel at val[at[J]], column-major
  std::vector<int> col, row, rows, at;
  std::vector<int> upd_start, upd_from, upd_first, upd_end;  // per J: descendants K, rows of K
  std::vector<double> val, D;
  std::vector<int> iwork;  // one update's rows in the supernode it updates
  std::vector<int> where;  // row -> position in the current supernode
  // two threads: supernode ranges [first, end) of independent subtrees per thread (their
  // own scratch in iwork2 / where2), then `top` (their ancestors) on the calling thread;
  // empty: all in order on the calling thread
  std::vector<std::pair<int, int>> group[2], top;
  std::vector<int> iwork2, where2;
  double work = 0, top_work = 0;  // multiply-adds per factorization, those of `top`
  int supernodes() const { return int(col.size()) - 1; }
};

struct QpNormalMatrix::Impl {
  int n = 0, m = 0;
  std::vector<int> perm;  // new index of old i
  // where each value of M goes in `sn.val`: P's lower entries, the diagonal (shift), and per
  // row i of A the pairs (a >= b) of its nonzeros with a_ia a_ib (CSR by row)
  std::vector<int> p_pos, diag_pos, pair_start, pair_pos;
  std::vector<double> p_val, pair_val;
  Panels sn;
  long long factor_entries = 0;
  double flops = 0;
};

// Splits the supernodal tree for two threads. Left-looking, supernode J reads only its
// descendants, so disjoint subtrees factorize independently; J's cost is what it computes:
// the updates it receives (per descendant K: columns x rows x K's width multiply-adds) and
// its own dense step (w^2 rows / 2). A frontier of disjoint subtrees (at first the roots'; the
// costliest one then replaced by its children while that lowers the estimate
// top + max(group), four rounds without a new low at most) goes to two groups, costliest
// first into the lighter one; the supernodes outside the frontier (`top`: ancestors of it)
// run after both, in order. Each supernode's arithmetic is the serial loop's, so the bits do
// not depend on the split or the number of threads. Needs subtrees as contiguous ranges (L's
// columns in a postorder, as AMD's are); factors below 2e5 multiply-adds, and splits that
// would save less than 10 %, stay on one thread. QPEdit's 758 unknowns: 733,000
// multiply-adds, 60 % of them in `top`.
static void plan_threads(Panels& sn, const std::vector<int>& parent, bool two_threads) {
  const int S = sn.supernodes();
  std::vector<int> sparent(S, -1), first(S);
  std::vector<double> cost(S, 0.0);
  std::vector<int> of(sn.col.back());
  for (int J = 0; J < S; ++J)
    for (int c = sn.col[J]; c < sn.col[J + 1]; ++c)
      of[c] = J;
  for (int J = 0; J < S; ++J) {  // left-looking: the updates J receives, its own dense step
    const double w = sn.col[J + 1] - sn.col[J], nr = sn.row[J + 1] - sn.row[J];
    cost[J] = w * w * nr / 2 + 1;
    for (int u = sn.upd_start[J]; u < sn.upd_start[J + 1]; ++u) {
      const int K = sn.upd_from[u];
      const double nc = sn.upd_end[u] - sn.upd_first[u];
      const double nrow = sn.row[K + 1] - sn.row[K] - sn.upd_first[u];
      cost[J] += nc * nrow * (sn.col[K + 1] - sn.col[K]);
    }
    sn.work += cost[J];
  }
  sn.top_work = sn.work;
  if (!two_threads || sn.work < 2e5) return;  // too small to pay for a second thread
  const double total = sn.work;
  for (int J = 0; J < S; ++J) {
    const int p = parent[sn.col[J + 1] - 1];
    sparent[J] = p < 0 ? -1 : of[p];
    first[J] = J;
  }
  std::vector<std::vector<int>> children(S);
  std::vector<int> roots;
  for (int J = 0; J < S; ++J) {  // children before parents
    if (sparent[J] < 0) {
      roots.push_back(J);
    } else {
      if (sparent[J] <= J) return;
      children[sparent[J]].push_back(J);
    }
  }
  std::vector<double> sub(cost);
  for (int J = 0; J < S; ++J)
    if (sparent[J] >= 0) {
      sub[sparent[J]] += sub[J];
      first[sparent[J]] = std::min(first[sparent[J]], first[J]);
    }
  for (int J = 0; J < S; ++J) {  // contiguous: the subtree's size is its range's
    int size = 1;
    for (int c : children[J])
      size += c - first[c] + 1;
    if (J - first[J] + 1 != size) return;
  }
  std::vector<int> frontier = roots, best;
  double best_estimate = total;
  std::vector<int> assign;  // per frontier element: its group
  const auto split = [&](const std::vector<int>& f, std::vector<int>& g) {
    std::vector<int> by(f.size());
    for (std::size_t k = 0; k < f.size(); ++k)
      by[k] = int(k);
    std::stable_sort(by.begin(), by.end(), [&](int a, int b) { return sub[f[a]] > sub[f[b]]; });
    double load[2] = {0, 0}, inside = 0;
    g.assign(f.size(), 0);
    for (int k : by) {
      const int t = load[1] < load[0] ? 1 : 0;
      g[k] = t;
      load[t] += sub[f[k]];
      inside += sub[f[k]];
    }
    return total - inside + std::max(load[0], load[1]);
  };
  std::vector<int> g;
  for (int round = 0, stale = 0; round < 64 && stale < 4 && !frontier.empty(); ++round) {
    const double estimate = split(frontier, g);
    ++stale;
    if (estimate < best_estimate) best_estimate = estimate, best = frontier, assign = g, stale = 0;
    std::size_t big = 0;
    for (std::size_t k = 1; k < frontier.size(); ++k)
      if (sub[frontier[k]] > sub[frontier[big]]) big = k;
    const int J = frontier[big];
    frontier.erase(frontier.begin() + std::ptrdiff_t(big));
    frontier.insert(frontier.end(), children[J].begin(), children[J].end());
  }
  if (best.empty() || best_estimate > 0.9 * total) return;
  std::vector<char> in(S, 0);
  for (std::size_t k = 0; k < best.size(); ++k) {
    const int J = best[k];
    sn.group[assign[k]].emplace_back(first[J], J + 1);
    for (int K = first[J]; K <= J; ++K)
      in[K] = 1;
  }
  for (auto& ranges : sn.group)
    std::sort(ranges.begin(), ranges.end());
  sn.top_work = 0;
  for (int J = 0; J < S; ++J)
    if (!in[J]) {
      sn.top_work += cost[J];
      if (!sn.top.empty() && sn.top.back().second == J)
        ++sn.top.back().second;
      else
        sn.top.emplace_back(J, J + 1);
    }
  sn.iwork2 = sn.iwork;
  sn.where2 = sn.where;
}

QpNormalMatrix::QpNormalMatrix(const SpMat& P, const SpMat& A, bool two_threads)
    : impl_(std::make_unique<Impl>()) {
  Impl& I = *impl_;
  const int n = int(P.rows());
  I.n = n;
  I.m = int(A.rows());
  if (P.cols() != n || A.cols() != n)
    throw GeometryError("QpNormalMatrix: P is " + std::to_string(P.rows()) + "x" +
                        std::to_string(P.cols()) + ", A has " + std::to_string(A.cols()) +
                        " columns");
  RowMat Ar = A;
  Ar.makeCompressed();
  // sizes are int: refuse what would not fit (a dense row of A makes M dense)
  const auto too_large = [](const char* what, long long size) {
    if (size > std::numeric_limits<int>::max())
      throw GeometryError(std::string("QpNormalMatrix: ") + what + " would have " +
                          std::to_string(size) +
                          " entries (more than an int indexes; is a row of A dense?)");
  };
  long long pairs = 0;  // a_ia a_ib, a >= b, over the rows of A
  for (int i = 0; i < I.m; ++i) {
    const long long k = Ar.outerIndexPtr()[i + 1] - Ar.outerIndexPtr()[i];
    pairs += k * (k + 1) / 2;
  }
  too_large("the normal matrix's values", 2LL * n + pairs + P.nonZeros());
  // M's lower pattern, column by column, without listing its values first: column c holds c,
  // P's rows below c and, per row i of A holding c (A's nonzero e), that row's columns from c
  // on (Ar's columns are sorted). Each value of M gets the slot of its distinct entry: the
  // diagonal (diag_slot), P's lower entries (p_slot, in P's order) and the pairs a_ia a_ib of
  // each row, b <= a in the row's order, at pair_start[i] + a (a + 1) / 2 + b (pair_slot).
  const int* a_outer = Ar.outerIndexPtr();
  const int* a_col = Ar.innerIndexPtr();
  const double* a_val = Ar.valuePtr();
  std::vector<int> nz_col(std::size_t(Ar.nonZeros())), nz_ids(nz_col.size()), nz_row(nz_col.size());
  for (int i = 0; i < I.m; ++i)
    for (int e = a_outer[i]; e < a_outer[i + 1]; ++e)
      nz_col[e] = a_col[e], nz_ids[e] = e, nz_row[e] = i;
  std::vector<int> col_start, by_col;  // A's nonzeros by column, rows increasing
  bucket_sort(n, nz_col, nz_ids, col_start, by_col);
  I.pair_start.assign(I.m + 1, 0);
  for (int i = 0; i < I.m; ++i) {
    const int k = a_outer[i + 1] - a_outer[i];
    I.pair_start[i + 1] = I.pair_start[i] + k * (k + 1) / 2;
  }
  I.pair_val.resize(std::size_t(pairs));
  std::vector<int> diag_slot(n), p_slot, pair_slot(static_cast<std::size_t>(pairs));
  std::vector<int> mark(n, -1), slot_of_row(n), slot_row, slot_col;
  std::vector<int> outer(n + 1, 0), inner;
  for (int c = 0; c < n; ++c) {
    const std::size_t first = inner.size();
    const auto slot_of = [&](int r) {  // the slot of M(r, c), a new one on first sight
      if (mark[r] != c) {
        mark[r] = c;
        slot_of_row[r] = int(slot_row.size());
        slot_row.push_back(r);
        slot_col.push_back(c);
        inner.push_back(r);
      }
      return slot_of_row[r];
    };
    diag_slot[c] = slot_of(c);
    for (SpMat::InnerIterator it(P, c); it; ++it)
      if (it.row() >= c) {
        p_slot.push_back(slot_of(int(it.row())));
        I.p_val.push_back(it.value());
      }
    for (int q = col_start[c]; q < col_start[c + 1]; ++q) {
      const int e = by_col[q], i = nz_row[e], b = e - a_outer[i];
      for (int a = b, ea = e; ea < a_outer[i + 1]; ++a, ++ea) {
        const int k = I.pair_start[i] + a * (a + 1) / 2 + b;
        pair_slot[k] = slot_of(a_col[ea]);
        I.pair_val[k] = a_val[ea] * a_val[e];
      }
    }
    std::sort(inner.begin() + first, inner.end());
    outer[c + 1] = int(inner.size());
  }
  // the ordering, as Eigen's SimplicialLDLT computes it
  {
    std::vector<double> zeros(inner.size(), 0.0);
    const Eigen::Map<const SpMat> lower(n, n, Eigen::Index(inner.size()), outer.data(),
                                        inner.data(), zeros.data());
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> pinv;
    Eigen::AMDOrdering<int>()(lower.selfadjointView<Eigen::Lower>(), pinv);
    I.perm.resize(n);
    if (pinv.size() == n) {
      const Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> p = pinv.inverse();
      for (int i = 0; i < n; ++i)
        I.perm[i] = p.indices()[i];
    } else {
      for (int i = 0; i < n; ++i)
        I.perm[i] = i;
    }
  }
  // C's strictly upper entries by column: up[i] = {k < i : C(i, k) != 0}
  const int slots = int(slot_row.size());
  std::vector<int> ci(slots), cj(slots), up_key, up_val, up_start, up;
  for (int s = 0; s < slots; ++s) {
    const int a = I.perm[slot_row[s]], b = I.perm[slot_col[s]];
    ci[s] = std::max(a, b);
    cj[s] = std::min(a, b);
    if (ci[s] > cj[s]) up_key.push_back(ci[s]), up_val.push_back(cj[s]);
  }
  bucket_sort(n, up_key, up_val, up_start, up);
  // elimination tree (with path compression through `ancestor`)
  std::vector<int> parent(n, -1), ancestor(n, -1);
  for (int i = 0; i < n; ++i)
    for (int q = up_start[i]; q < up_start[i + 1]; ++q)
      for (int k = up[q]; k != -1 && k < i;) {
        const int next = ancestor[k];
        ancestor[k] = i;
        if (next == -1) parent[k] = i;
        k = next;
      }
  // L's pattern by row subtrees in one walk: the entries (k, i) in increasing row i, then
  // grouped by column k (stable: rows increasing within each column). Only where L could
  // outgrow an int (n > 65,536) a counting walk comes first.
  std::vector<int> flag(n, -1), l_col, l_row;
  auto row_subtree = [&](auto&& visit) {
    std::fill(flag.begin(), flag.end(), -1);
    for (int i = 0; i < n; ++i) {
      flag[i] = i;
      for (int q = up_start[i]; q < up_start[i + 1]; ++q)
        for (int k = up[q]; flag[k] != i; k = parent[k]) {
          flag[k] = i;
          visit(k, i);
        }
    }
  };
  if (static_cast<long long>(n) * (n - 1) / 2 > std::numeric_limits<int>::max()) {
    long long entries = 0;
    row_subtree([&](int, int) { ++entries; });
    too_large("the factor L", entries);
  }
  row_subtree([&](int k, int i) { l_col.push_back(k), l_row.push_back(i); });
  std::vector<int> Lp, Li;
  bucket_sort(n, l_col, l_row, Lp, Li);
  std::vector<int> count(n);
  for (int j = 0; j < n; ++j) {
    count[j] = Lp[j + 1] - Lp[j];
    I.flops += double(count[j]) * count[j];
  }
  I.factor_entries = static_cast<long long>(Li.size());
  // supernodes by the structure rule (Liu's fundamental ones without the one-child
  // condition: a panel only needs shared rows), then relaxed: a run merges with the next one
  // when that holds its last column's parent and the merged panel stays dense enough
  // (explicit zeros; the thresholds are CHOLMOD's defaults)
  std::vector<int> last;  // last column of each supernode
  for (int j = 0; j < n; ++j)
    if (!(j + 1 < n && parent[j] == j + 1 && count[j] == count[j + 1] + 1)) last.push_back(j);
  {
    std::vector<int> merged;
    double nonzeros = 0;  // of the run being built
    int first = 0;
    for (std::size_t s = 0; s < last.size(); ++s) {
      const int f = s ? last[s - 1] + 1 : 0, l = last[s];
      double nz = 0;
      for (int c = f; c <= l; ++c)
        nz += count[c] + 1;
      if (!merged.empty() && parent[merged.back()] == f) {
        const double w = l + 1 - first, rows = w + count[l];
        const double all = w * rows - w * (w - 1) / 2, zeros = 1 - (nonzeros + nz) / all;
        if (w <= 4 || (w <= 16 && zeros < 0.8) || (w <= 48 && zeros < 0.1) || zeros < 0.05) {
          merged.back() = l;
          nonzeros += nz;
          continue;
        }
      }
      merged.push_back(l);
      first = f;
      nonzeros = nz;
    }
    last = std::move(merged);
  }
  {
    long long panels = 0;
    for (std::size_t s = 0; s < last.size(); ++s) {
      const long long w = last[s] - (s ? last[s - 1] : -1);
      panels += w * (w + count[last[s]]);
    }
    too_large("the factor's panels", panels);
  }
  std::vector<int> sn_of(n);
  I.sn.col.push_back(0);
  I.sn.row.push_back(0);
  I.sn.at.push_back(0);
  for (const int l : last) {
    const int f = I.sn.col.back(), w = l + 1 - f;
    for (int c = f; c <= l; ++c) {
      sn_of[c] = int(I.sn.col.size()) - 1;
      I.sn.rows.push_back(c);
    }
    I.sn.rows.insert(I.sn.rows.end(), Li.begin() + Lp[l], Li.begin() + Lp[l + 1]);
    const int rows = w + count[l];
    I.sn.col.push_back(l + 1);
    I.sn.row.push_back(int(I.sn.rows.size()));
    // + 8 doubles after each panel: the update blocks read 8 rows at a time (subtract_products)
    // and may run past a panel's last column; the padding keeps those discarded lanes inside
    // the panel, so no thread reads a panel that the other thread is writing (factorize)
    I.sn.at.push_back(I.sn.at.back() + rows * w + 8);
  }
  const int S = int(I.sn.col.size()) - 1;
  I.sn.val.assign(std::size_t(I.sn.at.back()), 0.0);
  I.sn.D.assign(n, 0.0);
  I.sn.where.assign(n, 0);
  // position of each slot C(i, j), i >= j, in its supernode's panel: the slots grouped by
  // supernode, whose rows `where` maps to their place
  std::vector<int> slot_sn(slots), slot_ids(slots), sn_start, sn_slots, slot_pos(slots);
  for (int s = 0; s < slots; ++s)
    slot_sn[s] = sn_of[cj[s]], slot_ids[s] = s;
  bucket_sort(S, slot_sn, slot_ids, sn_start, sn_slots);
  for (int J = 0; J < S; ++J) {
    const int f = I.sn.col[J], b = I.sn.row[J], nr = I.sn.row[J + 1] - b;
    for (int r = 0; r < nr; ++r)
      I.sn.where[I.sn.rows[b + r]] = r;
    for (int q = sn_start[J]; q < sn_start[J + 1]; ++q) {
      const int s = sn_slots[q];
      slot_pos[s] = I.sn.at[J] + (cj[s] - f) * nr + I.sn.where[ci[s]];
    }
  }
  // each value's place: the diagonal, P's entries, the pairs
  for (const auto& [slots_of, pos] :
       {std::pair(&diag_slot, &I.diag_pos), std::pair(&p_slot, &I.p_pos),
        std::pair(&pair_slot, &I.pair_pos)}) {
    pos->resize(slots_of->size());
    for (std::size_t k = 0; k < pos->size(); ++k)
      (*pos)[k] = slot_pos[(*slots_of)[k]];
  }
  // updates: descendant K's rows below its own columns, grouped by the supernode J whose
  // columns they hit; K's rows from that group on are all rows of J
  std::vector<int> u_to, u_from, u_first, u_end;
  std::size_t largest = 0;
  for (int K = 0; K < S; ++K) {
    const int w = I.sn.col[K + 1] - I.sn.col[K], b = I.sn.row[K], nr = I.sn.row[K + 1] - b;
    for (int r = w; r < nr;) {
      const int J = sn_of[I.sn.rows[b + r]];
      int r1 = r;
      while (r1 < nr && I.sn.rows[b + r1] < I.sn.col[J + 1])
        ++r1;
      u_to.push_back(J), u_from.push_back(K), u_first.push_back(r), u_end.push_back(r1);
      largest = std::max(largest, std::size_t(nr - r));
      r = r1;
    }
  }
  std::vector<int> uid(u_to.size()), order;
  for (std::size_t k = 0; k < uid.size(); ++k)
    uid[k] = int(k);
  bucket_sort(S, u_to, uid, I.sn.upd_start, order);
  for (int k : order) {
    I.sn.upd_from.push_back(u_from[k]);
    I.sn.upd_first.push_back(u_first[k]);
    I.sn.upd_end.push_back(u_end[k]);
  }
  I.sn.iwork.assign(largest, 0);
  plan_threads(I.sn, parent, two_threads);
}

QpNormalMatrix::~QpNormalMatrix() = default;

QpNormalMatrix::Shape QpNormalMatrix::shape() const {
  const Panels& sn = impl_->sn;
  Shape s;
  s.supernodes = sn.supernodes();
  for (int J = 0; J < s.supernodes; ++J)
    s.widest = std::max(s.widest, sn.col[J + 1] - sn.col[J]);
  s.updates = int(sn.upd_from.size());
  s.entries = sn.at.back() - 8 * s.supernodes;  // without the panels' padding
  s.factor_entries = impl_->factor_entries;
  s.threads = sn.group[0].empty() ? 1 : 2;
  s.work = sn.work;
  s.top_work = sn.top_work;
  s.flops = impl_->flops;
  return s;
}

namespace {

// An AVX2 clone of the dense loops, chosen at load time where the CPU has it (about 1.35x
// faster). It gives the baseline's bits: the loops are element-wise or sum in a fixed order
// (dot), and AVX2 without FMA cannot contract a * b + c (a build with -mfma, e.g.
// -march=native, would round differently). Needs GCC's ifunc support (glibc, x86-64).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__GLIBC__)
#define VAULTGRAPH_SIMD_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define VAULTGRAPH_SIMD_CLONES
#endif

// Four doubles: one AVX2 register (two SSE2 ones in the default clone), loaded unaligned
// through memcpy
typedef double Double4 __attribute__((vector_size(32)));

// acc[cc] (rows r0 .. r0 + 7 of 4 columns, two registers each) -= sum_t col_t[r] (col_t[c +
// cc] d_t) over t = 0 .. count - 1 in order, col_t = L + t stride: the register block of the
// numeric factorization's two dense steps (see factor_panels). Reads 8 rows from r0 and 4
// from c in every column t.
inline void subtract_products(Double4 (&acc)[4][2], const double* L, std::size_t stride,
                              const double* d, int count, int c, int r0) {
  for (int t = 0; t < count; ++t) {
    const double* col = L + std::size_t(t) * stride;
    Double4 lo, hi;
    std::memcpy(&lo, col + r0, sizeof lo);
    std::memcpy(&hi, col + r0 + 4, sizeof hi);
    for (int cc = 0; cc < 4; ++cc) {
      const double coef = col[c + cc] * d[t];
      acc[cc][0] -= lo * coef;
      acc[cc][1] -= hi * coef;
    }
  }
}

// The lower part of a block: put(cc, r, acc[cc][r - r0]) for its first cw columns and the rows
// r0 <= r < r1 on or below the diagonal (r >= c0 + cc)
template <class Put>
inline void take_block(const Double4 (&acc)[4][2], int cw, int c0, int r0, int r1, Put&& put) {
  double block[4][8];
  std::memcpy(block, acc, sizeof block);
  for (int cc = 0; cc < cw; ++cc)
    for (int r = std::max(r0, c0 + cc); r < r1; ++r)
      put(cc, r, block[cc][r - r0]);
}

// Numeric LDL^T of the assembled panels (see the top of the file). False on a pivot <= 0.
// Both dense steps run in register blocks of 4 columns x 8 rows and give the bits of the
// column-by-column loops: every entry receives the same products, each rounded the same way
// (L_K(r, t) (L_K(c, t) D_t)), subtracted in the same order (descendants in turn, columns in
// increasing order). Blocks read up to 7 rows past a panel (the panels' padding).
VAULTGRAPH_SIMD_CLONES bool factor_panels(Panels& sn, const std::pair<int, int>* ranges,
                                          std::size_t nranges, int* where, int* iwork) {
  double* v = sn.val.data();
  for (std::size_t g = 0; g < nranges; ++g)
    for (int J = ranges[g].first; J < ranges[g].second; ++J) {
      const int f = sn.col[J], w = sn.col[J + 1] - f;
      const int* rows = sn.rows.data() + sn.row[J];
      const int nr = sn.row[J + 1] - sn.row[J];
      double* LJ = v + sn.at[J];
      for (int r = 0; r < nr; ++r)
        where[rows[r]] = r;
      // L_J -= L_K(R, :) D_K L_K(R_J, :)^T for each descendant K: each block of the update
      // summed over K's columns, then subtracted from its rows of L_J
      for (int u = sn.upd_start[J]; u < sn.upd_start[J + 1]; ++u) {
        const int K = sn.upd_from[u], fK = sn.col[K], wK = sn.col[K + 1] - fK;
        const int* rowsK = sn.rows.data() + sn.row[K];
        const int nrK = sn.row[K + 1] - sn.row[K];
        const int a0 = sn.upd_first[u], nc = sn.upd_end[u] - a0, nrow = nrK - a0;
        const double* LK = v + sn.at[K] + a0;
        int* at = iwork;  // row r of the update -> its row in L_J
        for (int r = 0; r < nrow; ++r)
          at[r] = where[rowsK[a0 + r]];
        for (int c0 = 0; c0 < nc; c0 += 4) {
          const int cw = std::min(4, nc - c0);
          double* Lc[4];
          for (int cc = 0; cc < cw; ++cc)
            Lc[cc] = LJ + std::size_t(rowsK[a0 + c0 + cc] - f) * nr;
          for (int r0 = c0; r0 < nrow; r0 += 8) {
            Double4 acc[4][2] = {};
            subtract_products(acc, LK, std::size_t(nrK), sn.D.data() + fK, wK, c0, r0);
            // acc holds minus the update
            take_block(acc, cw, c0, r0, std::min(nrow, r0 + 8),
                       [&](int cc, int r, double a) { Lc[cc][at[r]] += a; });
          }
        }
      }
      // dense LDL^T of the diagonal block, the rows below divided by it, 4 columns at a time:
      // first the columns before them (left-looking, in blocks), then within the 4
      for (int c0 = 0; c0 < w; c0 += 4) {
        const int cw = std::min(4, w - c0);
        double* L0 = LJ + std::size_t(c0) * nr;
        for (int r0 = c0; r0 < nr && c0 > 0; r0 += 8) {
          Double4 acc[4][2] = {};
          for (int cc = 0; cc < cw; ++cc)
            std::memcpy(acc[cc], L0 + std::size_t(cc) * nr + r0, sizeof acc[cc]);
          subtract_products(acc, LJ, std::size_t(nr), sn.D.data() + f, c0, c0, r0);
          take_block(acc, cw, c0, r0, std::min(nr, r0 + 8),
                     [&](int cc, int r, double a) { L0[std::size_t(cc) * nr + r] = a; });
        }
        for (int c = c0; c < c0 + cw; ++c) {
          double* Lc = LJ + std::size_t(c) * nr;
          const double dc = Lc[c];
          if (!(dc > 0)) return false;  // not positive definite (or NaN)
          sn.D[f + c] = dc;
          const double inv = 1 / dc;
          for (int r = c + 1; r < nr; ++r)
            Lc[r] *= inv;
          for (int c2 = c + 1; c2 < c0 + cw; ++c2) {
            const double coef = Lc[c2] * dc;
            double* L2 = LJ + std::size_t(c2) * nr;
            for (int r = c2; r < nr; ++r)
              L2[r] -= Lc[r] * coef;
          }
        }
      }
    }
  return true;
}

// sum_r a[r] b[r] in four interleaved partial sums, added in a fixed order: independent
// chains for the pipeline, and the same bits in every clone (the compiler may not reorder a
// floating-point sum itself)
inline double dot(const double* a, const double* b, int n) {
  double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
  int r = 0;
  for (; r + 4 <= n; r += 4) {
    s0 += a[r] * b[r];
    s1 += a[r + 1] * b[r + 1];
    s2 += a[r + 2] * b[r + 2];
    s3 += a[r + 3] * b[r + 3];
  }
  for (; r < n; ++r)
    s0 += a[r] * b[r];
  return (s0 + s1) + (s2 + s3);
}

// y <- L^-T D^-1 L^-1 y (permuted indices); `g` holds a supernode's rows below its columns.
// Columns go 4 at a time where a supernode has them, giving the bits of one at a time: in the
// forward pass every row receives the same products in the same order (columns increasing),
// in the backward pass the rows below a supernode (g) are read once for 4 dot products, each
// in dot()'s four partial sums.
VAULTGRAPH_SIMD_CLONES void solve_panels(const Panels& sn, double* y, double* g) {
  const int S = sn.supernodes();
  for (int J = 0; J < S; ++J) {  // L y = y: the diagonal block, then the rows below at once
    const int f = sn.col[J], w = sn.col[J + 1] - f;
    const int* rows = sn.rows.data() + sn.row[J];
    const int nr = sn.row[J + 1] - sn.row[J], below = nr - w;
    const double* LJ = sn.val.data() + sn.at[J];
    double* __restrict yJ = y + f;
    double* __restrict gJ = g;
    std::fill(gJ, gJ + below, 0.0);
    int c = 0;
    for (; c + 4 <= w; c += 4) {
      const double* __restrict L0 = LJ + std::size_t(c) * nr;
      const double* __restrict L1 = L0 + nr, * __restrict L2 = L1 + nr, * __restrict L3 = L2 + nr;
      yJ[c + 1] -= L0[c + 1] * yJ[c];  // the block's own triangle
      yJ[c + 2] = (yJ[c + 2] - L0[c + 2] * yJ[c]) - L1[c + 2] * yJ[c + 1];
      yJ[c + 3] = ((yJ[c + 3] - L0[c + 3] * yJ[c]) - L1[c + 3] * yJ[c + 1]) - L2[c + 3] * yJ[c + 2];
      const double y0 = yJ[c], y1 = yJ[c + 1], y2 = yJ[c + 2], y3 = yJ[c + 3];
      for (int r = c + 4; r < w; ++r)
        yJ[r] = (((yJ[r] - L0[r] * y0) - L1[r] * y1) - L2[r] * y2) - L3[r] * y3;
      for (int r = 0; r < below; ++r)
        gJ[r] = (((gJ[r] + L0[w + r] * y0) + L1[w + r] * y1) + L2[w + r] * y2) + L3[w + r] * y3;
    }
    for (; c < w; ++c) {
      const double* Lc = LJ + std::size_t(c) * nr;
      const double yc = yJ[c];
      for (int r = c + 1; r < w; ++r)
        yJ[r] -= Lc[r] * yc;
      for (int r = 0; r < below; ++r)
        gJ[r] += Lc[w + r] * yc;
    }
    for (int r = 0; r < below; ++r)
      y[rows[w + r]] -= g[r];
  }
  for (std::size_t j = 0; j < sn.D.size(); ++j)
    y[j] /= sn.D[j];
  for (int J = S - 1; J >= 0; --J) {  // L^T y = y
    const int f = sn.col[J], w = sn.col[J + 1] - f;
    const int* rows = sn.rows.data() + sn.row[J];
    const int nr = sn.row[J + 1] - sn.row[J], below = nr - w;
    const double* LJ = sn.val.data() + sn.at[J];
    for (int r = 0; r < below; ++r)
      g[r] = y[rows[w + r]];
    int c = w - 1;
    for (; c >= 3; c -= 4) {  // columns c - 3 .. c: their dot products with g at once
      Double4 s[4] = {};
      const int b4 = below & ~3;
      for (int r = 0; r < b4; r += 4) {
        Double4 gv;
        std::memcpy(&gv, g + r, sizeof gv);
        for (int k = 0; k < 4; ++k) {
          Double4 l;
          std::memcpy(&l, LJ + std::size_t(c - k) * nr + w + r, sizeof l);
          s[k] += l * gv;
        }
      }
      double below_dot[4];
      for (int k = 0; k < 4; ++k) {
        double p[4];
        std::memcpy(p, &s[k], sizeof p);
        const double* Lc = LJ + std::size_t(c - k) * nr + w;
        for (int r = b4; r < below; ++r)
          p[0] += Lc[r] * g[r];
        below_dot[k] = (p[0] + p[1]) + (p[2] + p[3]);
      }
      for (int k = 0; k < 4; ++k) {
        const int ck = c - k;
        const double* Lc = LJ + std::size_t(ck) * nr;
        y[f + ck] -= dot(Lc + ck + 1, y + f + ck + 1, w - ck - 1) + below_dot[k];
      }
    }
    for (; c >= 0; --c) {
      const double* Lc = LJ + std::size_t(c) * nr;
      y[f + c] -= dot(Lc + c + 1, y + f + c + 1, w - c - 1) + dot(Lc + w, g, below);
    }
  }
}

}  // namespace

bool QpNormalMatrix::factorize(const Eigen::VectorXd& d, double shift) {
  Impl& I = *impl_;
  if (d.size() != I.m)
    throw GeometryError("QpNormalMatrix::factorize: " + std::to_string(d.size()) +
                        " row weights for " + std::to_string(I.m) + " rows");
  double* v = I.sn.val.data();
  std::fill(I.sn.val.begin(), I.sn.val.end(), 0.0);
  for (std::size_t k = 0; k < I.p_pos.size(); ++k)
    v[I.p_pos[k]] += I.p_val[k];
  for (int j = 0; j < I.n; ++j)
    v[I.diag_pos[j]] += shift;
  for (int i = 0; i < I.m; ++i)
    if (d[i] != 0)
      for (int k = I.pair_start[i]; k < I.pair_start[i + 1]; ++k)
        v[I.pair_pos[k]] += d[i] * I.pair_val[k];
  Panels& sn = I.sn;
  if (sn.top.empty() && sn.group[0].empty()) {
    const std::pair<int, int> all(0, sn.supernodes());
    return factor_panels(sn, &all, 1, sn.where.data(), sn.iwork.data());
  }
  bool ok[2] = {true, true};
  // isolated: while waiting, this thread takes no other task of the caller's arena (a sweep's
  // row could block on a cache claim this thread holds)
  tbb::this_task_arena::isolate([&] {
    tbb::parallel_invoke(
        [&] {
          ok[0] = factor_panels(sn, sn.group[0].data(), sn.group[0].size(), sn.where.data(),
                                sn.iwork.data());
        },
        [&] {
          ok[1] = factor_panels(sn, sn.group[1].data(), sn.group[1].size(), sn.where2.data(),
                                sn.iwork2.data());
        });
  });
  return ok[0] && ok[1] &&
         factor_panels(sn, sn.top.data(), sn.top.size(), sn.where.data(), sn.iwork.data());
}

Eigen::VectorXd QpNormalMatrix::solve(const Eigen::VectorXd& b) const {
  const Impl& I = *impl_;
  if (b.size() != I.n)
    throw GeometryError("QpNormalMatrix::solve: " + std::to_string(b.size()) + " values for " +
                        std::to_string(I.n) + " unknowns");
  Eigen::VectorXd out(I.n), y(I.n), g(I.n);  // locals: solves may run concurrently
  for (int i = 0; i < I.n; ++i)
    y[I.perm[i]] = b[i];
  solve_panels(I.sn, y.data(), g.data());
  for (int i = 0; i < I.n; ++i)
    out[i] = y[I.perm[i]];
  return out;
}

}  // namespace vaultgraph::geometry
