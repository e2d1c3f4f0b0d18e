// Schur-complement active-set iterations on a kept factorization (see
// qp_schur_active_set.hpp; equation numbers refer to its header).
#include "geometry/optimization/qp_schur_active_set.hpp"

#include <Eigen/OrderingMethods>
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "geometry/optimization/up_looking_ldlt.hpp"

namespace vaultgraph::geometry {

using SpMat = Eigen::SparseMatrix<double>;
using RowMat = Eigen::SparseMatrix<double, Eigen::RowMajor>;
using Vec = Eigen::VectorXd;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A sparse vector of the factor's index space: increasing indices and their values.
struct SparseColumn {
  std::vector<int> idx;
  std::vector<double> val;
};

// One row of the border of (2): an added row (not in S0; V's column G_{S0,j}) or a removed
// one (in S0; V's column e_j), with W's column L^-1 V_j.
struct BorderRow {
  int row = 0;
  bool added = false;
  SparseColumn w;
};

// The dense LDL^T of the Schur complement C, kept in step with the border: a row appended by
// bordering, a row deleted by a rank-one update of the rows after it (Gill, Golub, Murray &
// Saunders 1974, method C1), O(k^2) each. No pivoting: C is quasi-definite (its added block
// is the Schur complement of G_S0 in the SPD G_{S0 u N} + delta I, its removed block is
// -(G_S0^-1)_RR), and such a matrix has an LDL^T in every order (Vanderbei 1995).
class BorderFactor {
 public:
  int size() const { return k_; }
  void clear() { k_ = 0; }
  /// Appends a row with C's new column c (k + 1 entries, the diagonal last). False when the
  /// pivot is below `tiny` (the row is still appended: the caller refactorizes).
  bool append(const std::vector<double>& c, double tiny) {
    reserve(k_ + 1);
    double* l = &L_[std::size_t(k_) * cap_];  // row k of L, stored by rows
    double d = c[k_];
    for (int j = 0; j < k_; ++j) {
      double s = c[j];
      const double* lj = &L_[std::size_t(j) * cap_];
      for (int r = 0; r < j; ++r)
        s -= lj[r] * l[r] * D_[r];
      l[j] = s / D_[j];
      d -= l[j] * s;
    }
    D_[k_] = d;
    ++k_;
    return std::abs(d) > tiny;
  }
  /// Deletes row b. False when a pivot falls below `tiny`.
  bool erase(int b, double tiny) {
    // L33 D3 L33^T + d_b l32 l32^T: a rank-one update of the rows after b
    std::vector<double> z(k_);
    for (int r = b + 1; r < k_; ++r)
      z[r] = L_[std::size_t(r) * cap_ + b];
    double alpha = D_[b];
    bool ok = true;
    for (int j = b + 1; j < k_; ++j) {
      const double p = z[j], dbar = D_[j] + alpha * p * p;
      if (!(std::abs(dbar) > tiny)) ok = false;
      const double beta = p * alpha / dbar;
      alpha = D_[j] * alpha / dbar;
      D_[j] = dbar;
      for (int r = j + 1; r < k_; ++r) {
        double& lrj = L_[std::size_t(r) * cap_ + j];
        z[r] -= p * lrj;
        lrj += beta * z[r];
      }
    }
    // close the gap: rows after b move up, and columns after b move left
    for (int r = b; r + 1 < k_; ++r) {
      double* dst = &L_[std::size_t(r) * cap_];
      const double* src = &L_[std::size_t(r + 1) * cap_];
      for (int c = 0; c < b; ++c)
        dst[c] = src[c];
      for (int c = b; c < r; ++c)
        dst[c] = src[c + 1];
      D_[r] = D_[r + 1];
    }
    --k_;
    return ok;
  }
  /// C^-1 r in place
  void solve(double* r) const {
    for (int j = 0; j < k_; ++j) {
      const double* lj = &L_[std::size_t(j) * cap_];
      double s = r[j];
      for (int c = 0; c < j; ++c)
        s -= lj[c] * r[c];
      r[j] = s;
    }
    for (int j = 0; j < k_; ++j)
      r[j] /= D_[j];
    for (int j = k_ - 1; j >= 0; --j) {
      const double v = r[j];
      const double* lj = &L_[std::size_t(j) * cap_];
      for (int c = 0; c < j; ++c)
        r[c] -= lj[c] * v;
    }
  }

 private:
  void reserve(int k) {
    if (k <= cap_) return;
    const int cap = std::max(2 * cap_, std::max(k, 64));
    std::vector<double> L(std::size_t(cap) * cap, 0.0);
    for (int r = 0; r < k_; ++r)
      std::copy(&L_[std::size_t(r) * cap_], &L_[std::size_t(r) * cap_] + r,
                &L[std::size_t(r) * cap]);
    L_ = std::move(L);
    D_.resize(cap);
    cap_ = cap;
  }
  int k_ = 0, cap_ = 0;
  std::vector<double> L_, D_;  // strictly lower rows of L (row r: columns 0..r-1), D
};

}  // namespace

struct SchurActiveSet::Impl {
  int n = 0, m = 0;
  RowMat Ar;  // A by rows
  Vec pinv;   // P^-1's diagonal
  SchurActiveSetOptions opt;
  // G + delta I throughout (4): an iterate's active rows may be dependent (all edges around
  // a vertex: their *1 rows sum to zero weighted by the edge vectors)
  double delta = 0;
  SpMat G;                // G = A P^-1 A^T, all rows (columns sorted)
  std::vector<int> rank;  // per row: its place in a fill-reducing (AMD) order of G
  SpMat G_upper;          // G's entries (i, j) with rank[i] <= rank[j]: G_S0's upper triangle

  // the factorization of G_S0 + delta I = L D L^T, S0 in `rank` order (L unit lower)
  bool factored = false;
  std::vector<signed char> state;  // the active set S the border stands for
  std::vector<int> S0;             // rows of S0, by rank
  std::vector<int> pos0;           // per row: its position in S0, or -1
  UpLookingLdlt ldlt;              // L's columns (below the diagonal), elimination tree, D
  std::vector<int> Cp, Ci;         // G_S0 + delta I's upper triangle by columns (refactor's input)
  std::vector<double> Cx;

  // the border of (2), in order, and the LDL^T of its Schur complement
  std::vector<BorderRow> border;
  std::vector<int> border_of;  // per row: index in `border`, or -1
  BorderFactor C;
  bool C_ok = true;  // no pivot of C fell below tiny() since the last refactorization

  // G_S0^-1 r_0 of (3) for the current right-hand side, with its bound per S0 row
  Vec u0, xu0;
  std::vector<signed char> u0_sign;
  bool u0_valid = false;

  // work
  std::vector<double> work;  // size |S0|, zero between uses
  std::vector<int> mark;     // size |S0|
  int stamp = 0;
  std::vector<double> acc_n;  // size n, zero between uses
  std::vector<double> column;
  // the last gi_direction's W and C columns (of row direction_row, while border_changes is
  // direction_border): what push_border of that row would compute again
  long border_changes = 0, direction_border = -1;
  int direction_row = -1;
  SparseColumn direction_w;
  std::vector<double> direction_column;

  double tiny() const { return 1e-4 * delta; }

  // --- the factorization of G_S0 ---------------------------------------------------------

  bool refactor(const std::vector<signed char>& act, SchurActiveSetStats& st) {
    ++st.refactorizations;
    ++border_changes;
    factored = false;
    state = act;
    border.clear();
    std::fill(border_of.begin(), border_of.end(), -1);
    C.clear();
    C_ok = true;
    u0_valid = false;
    for (int i : S0)
      pos0[i] = -1;
    S0.clear();
    for (int i = 0; i < m; ++i)
      if (act[i]) S0.push_back(i);
    std::sort(S0.begin(), S0.end(), [&](int a, int b) { return rank[a] < rank[b]; });
    const int s0 = int(S0.size());
    for (int k = 0; k < s0; ++k)
      pos0[S0[k]] = k;
    // G_S0 + delta I in S0's order (1), (4), by columns: column k's rows r <= k (the upper
    // triangle), the diagonal with delta
    Cp.assign(s0 + 1, 0);
    Ci.clear();
    Cx.clear();
    for (int k = 0; k < s0; ++k) {
      for (SpMat::InnerIterator it(G_upper, S0[k]); it; ++it) {
        const int r = pos0[it.row()];  // <= k: S0 is in rank order
        if (r >= 0) Ci.push_back(r), Cx.push_back(it.value() + (r == k ? delta : 0.0));
      }
      Cp[k + 1] = int(Ci.size());
    }
    if (!ldlt.factorize(s0, Cp, Ci, Cx, tiny())) {
      st.failure = "G_S0 + delta I not positive definite";
      return false;
    }
    work.assign(s0, 0.0);
    mark.assign(s0, 0);
    stamp = 0;
    factored = true;
    return true;
  }

  // L^-1 v for a sparse v: only the columns reachable from v's nonzeros in the elimination
  // tree are touched (Gilbert & Peierls 1988)
  SparseColumn forward(const std::vector<int>& vi, const std::vector<double>& vv) {
    ++stamp;
    SparseColumn w;
    for (int j : vi)
      for (int k = j; k >= 0 && mark[k] != stamp; k = ldlt.parent[k]) {
        mark[k] = stamp;
        w.idx.push_back(k);
      }
    std::sort(w.idx.begin(), w.idx.end());  // a topological order: parent(k) > k
    for (std::size_t k = 0; k < vi.size(); ++k)
      work[vi[k]] += vv[k];
    w.val.resize(w.idx.size());
    for (std::size_t k = 0; k < w.idx.size(); ++k) {
      const int j = w.idx[k];
      const double xj = work[j];
      w.val[k] = xj;
      work[j] = 0;
      if (xj != 0)
        for (int p = ldlt.Lp[j]; p < ldlt.Lp[j + 1]; ++p)
          work[ldlt.Li[p]] -= ldlt.Lx[p] * xj;
    }
    return w;
  }

  // L^-T D^-1 y in place (y dense, S0's order)
  void back(Vec& y) const { ldlt.backward(y.data()); }

  // (G_S0 + delta I)^-1 r for a dense r
  Vec full_solve(Vec y) const {
    ldlt.solve(y.data());
    return y;
  }

  // W's column of row j: L^-1 G_{S0,j} for an added row (G's column j on S0's rows), L^-1 e_j
  // for a removed one
  SparseColumn w_column(int j, bool added) {
    if (!added) return forward({pos0[j]}, {1.0});
    std::vector<int> vi;
    std::vector<double> vv;
    for (SpMat::InnerIterator it(G, j); it; ++it) {
      const int k = pos0[it.row()];
      if (k >= 0) vi.push_back(k), vv.push_back(it.value());
    }
    return forward(vi, vv);
  }

  // C's column of a row about to join the border (its entries against the border rows, then
  // its diagonal): G_bj [both added] (+ delta on the diagonal) - W_b^T D^-1 W_j
  void c_column(int j, bool added, const SparseColumn& wj) {
    const int k = int(border.size());
    column.assign(k + 1, 0.0);
    for (std::size_t q = 0; q < wj.idx.size(); ++q)
      work[wj.idx[q]] = wj.val[q] / ldlt.D[wj.idx[q]];
    for (int b = 0; b <= k; ++b) {
      const SparseColumn& wb = b < k ? border[b].w : wj;
      double s = 0;
      for (std::size_t q = 0; q < wb.idx.size(); ++q)
        s += wb.val[q] * work[wb.idx[q]];
      column[b] = -s;
    }
    for (std::size_t q = 0; q < wj.idx.size(); ++q)
      work[wj.idx[q]] = 0;
    if (!added) return;
    // G_bj for the added border rows: a_b^T P^-1 a_j
    for (RowMat::InnerIterator a(Ar, j); a; ++a)
      acc_n[a.col()] = a.value() * pinv[a.col()];
    for (int b = 0; b <= k; ++b) {
      if (b < k && !border[b].added) continue;
      double s = 0;
      for (RowMat::InnerIterator a(Ar, b < k ? border[b].row : j); a; ++a)
        s += acc_n[a.col()] * a.value();
      column[b] += s;
    }
    for (RowMat::InnerIterator a(Ar, j); a; ++a)
      acc_n[a.col()] = 0;
    column[k] += delta;
  }

  // --- the border ------------------------------------------------------------------------

  void push_border(int row, bool added) {
    BorderRow b;
    b.row = row;
    b.added = added;
    if (added && direction_row == row && direction_border == border_changes) {
      // the Goldfarb-Idnani direction of this row, on this border, computed them already
      b.w = std::move(direction_w);
      column.swap(direction_column);
    } else {
      b.w = w_column(row, added);
      c_column(row, added, b.w);
    }
    direction_row = -1;
    ++border_changes;
    C_ok = C.append(column, tiny()) && C_ok;
    border_of[row] = int(border.size());
    border.push_back(std::move(b));
  }

  void erase_border(int row) {
    ++border_changes;
    const int b = border_of[row];
    C_ok = C.erase(b, tiny()) && C_ok;
    border.erase(border.begin() + b);
    border_of[row] = -1;
    for (std::size_t k = std::size_t(b); k < border.size(); ++k)
      border_of[border[k].row] = int(k);
  }

  // row's state in S changes from cur[row] to s: the border follows (S = (S0 \ R) u N)
  void set_state(std::vector<signed char>& cur, int row, signed char s) {
    cur[row] = s;
    const bool in0 = pos0[row] >= 0, bordered = border_of[row] >= 0;
    const bool need = in0 ? s == 0 : s != 0;  // removed from S0, or added to it
    if (need && !bordered) push_border(row, !in0);
    if (!need && bordered) erase_border(row);
  }

  // --- solves on the current set -----------------------------------------------------------

  static double bound(signed char s, int i, const Vec& l, const Vec& u) {
    return s == 1 ? u[i] : l[i];
  }

  // P^-1 A_S0^T g (n-vector) for g in S0's order
  Vec times_At(const Vec& g) const {
    Vec x = Vec::Zero(n);
    for (std::size_t k = 0; k < S0.size(); ++k)
      if (g[k] != 0)
        for (RowMat::InnerIterator a(Ar, S0[k]); a; ++a)
          x[a.col()] += a.value() * g[k];
    return x.cwiseProduct(pinv);
  }

  // y_0 = G_S0^-1 (r_0 - V z) (3) as g - L^-T D^-1 (W z), g = G_S0^-1 r_0; or, with w0 = L^-1 r_0
  // given instead of g, L^-T D^-1 (w0 - W z)
  Vec correct(const Vec* g, const SparseColumn* w0, const Vec& z) const {
    Vec y = Vec::Zero(Eigen::Index(S0.size()));
    if (w0)
      for (std::size_t k = 0; k < w0->idx.size(); ++k)
        y[w0->idx[k]] += w0->val[k];
    for (std::size_t b = 0; b < border.size(); ++b)
      for (std::size_t k = 0; k < border[b].w.idx.size(); ++k)
        y[border[b].w.idx[k]] -= z[Eigen::Index(b)] * border[b].w.val[k];
    back(y);
    if (g) y += *g;
    return y;
  }

  // the multipliers of (1) for the current set `cur` (zero off it), through (3)
  Vec multipliers(const std::vector<signed char>& cur, const Vec& Axhat, const Vec& l,
                  const Vec& u) {
    const int s0 = int(S0.size());
    bool same = u0_valid;
    for (int k = 0; same && k < s0; ++k) {
      const signed char s = cur[S0[k]];
      same = s == 0 || s == u0_sign[k];
    }
    if (!same) {
      // r_0 with the bounds of the current signs (a row removed from S0 keeps its old one:
      // its equation is freed, its value does not matter)
      Vec r0(s0);
      u0_sign.resize(s0);
      for (int k = 0; k < s0; ++k) {
        const int i = S0[k];
        const signed char s = cur[i]     ? cur[i]
                              : u0_valid ? u0_sign[k]
                                         : static_cast<signed char>(-1);
        u0_sign[k] = s;
        r0[k] = Axhat[i] - bound(s, i, l, u);
      }
      u0 = full_solve(r0);
      xu0 = times_At(u0);
      u0_valid = true;
    }
    const int k = int(border.size());
    Vec z(k);
    for (int b = 0; b < k; ++b) {
      const int i = border[b].row;
      if (border[b].added) {
        double vg = 0;  // V_b^T u0 = a_j^T P^-1 A_S0^T u0
        for (RowMat::InnerIterator a(Ar, i); a; ++a)
          vg += a.value() * xu0[a.col()];
        z[b] = Axhat[i] - bound(cur[i], i, l, u) - vg;
      } else {
        z[b] = -u0[pos0[i]];
      }
    }
    C.solve(z.data());
    const Vec y0 = k ? correct(&u0, nullptr, z) : u0;
    Vec y = Vec::Zero(m);
    for (int p = 0; p < s0; ++p)
      if (cur[S0[p]]) y[S0[p]] = y0[p];
    for (int b = 0; b < k; ++b)
      if (border[b].added) y[border[b].row] = z[b];
    return y;
  }

  // P^-1 A^T y
  Vec times_At_rows(const Vec& y) const {
    Vec x = Vec::Zero(n);
    for (int i = 0; i < m; ++i)
      if (y[i] != 0)
        for (RowMat::InnerIterator a(Ar, i); a; ++a)
          x[a.col()] += a.value() * y[i];
    return x.cwiseProduct(pinv);
  }

  // Goldfarb-Idnani's direction for adding row p to `cur`: d = (G_S + delta I)^-1 G_{S,p} (on
  // S's rows, zero elsewhere), by (3) with the right-hand side G_{S,p}: its border part less
  // V^T G_S0^-1 G_{S0,p} is the C column p would have in the border
  Vec gi_direction(const std::vector<signed char>& cur, int p) {
    SparseColumn wp = w_column(p, true);
    c_column(p, true, wp);
    const int k = int(border.size()), s0 = int(S0.size());
    Vec z = Eigen::Map<const Vec>(column.data(), k);
    C.solve(z.data());
    const Vec d0 = correct(nullptr, &wp, z);
    // kept for push_border(p) should p join the border next
    direction_row = p;
    direction_border = border_changes;
    direction_w = std::move(wp);
    direction_column.swap(column);
    Vec d = Vec::Zero(m);
    for (int q = 0; q < s0; ++q)
      if (cur[S0[q]]) d[S0[q]] = d0[q];
    for (int b = 0; b < k; ++b)
      if (border[b].added) d[border[b].row] = z[b];
    return d;
  }
};

SchurActiveSet::SchurActiveSet(const SpMat& A, const Vec& p, const SchurActiveSetOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& I = *impl_;
  I.n = int(A.cols());
  I.m = int(A.rows());
  I.Ar = A;
  I.pinv = p.cwiseInverse();
  I.opt = options;
  I.pos0.assign(I.m, -1);
  I.border_of.assign(I.m, -1);
  I.acc_n.assign(I.n, 0.0);
  const SpMat At = A.transpose();
  I.G = SpMat(A * I.pinv.asDiagonal() * At);
  I.G.makeCompressed();
  double gmax = 0;
  for (int i = 0; i < I.m; ++i)
    gmax = std::max(gmax, I.G.coeff(i, i));
  I.delta = 1e-9 * std::max(gmax, 1e-300);
  // one fill-reducing order of all of G: each G_S0 is factorized in its restriction
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> order;
  Eigen::AMDOrdering<int>()(I.G, order);
  I.rank.assign(I.m, 0);
  if (order.size() == I.m)
    for (int k = 0; k < I.m; ++k)
      I.rank[order.indices()[k]] = k;
  else
    for (int k = 0; k < I.m; ++k)
      I.rank[k] = k;
  I.G_upper = I.G;
  I.G_upper.prune([&](Eigen::Index i, Eigen::Index j, double) { return I.rank[i] <= I.rank[j]; });
}

SchurActiveSet::~SchurActiveSet() = default;

bool SchurActiveSet::solve(const Vec& q, const Vec& l, const Vec& u, double tol,
                           std::vector<signed char>& act, SchurActiveSetStats& st) {
  Impl& I = *impl_;
  const int m = I.m;
  const Vec xhat = -q.cwiseProduct(I.pinv);
  const Vec Axhat = I.Ar * xhat;
  // the kept factorization serves when `act` is close to its S0; else factorize at `act`
  int distance = 0;
  if (I.factored)
    for (int i = 0; i < m; ++i)
      distance += (I.pos0[i] >= 0) != (act[i] != 0);
  if (!I.factored || distance > I.opt.max_border / 2) {
    if (!I.refactor(act, st)) return false;
  } else {
    for (int i = 0; i < m; ++i)  // the kept border is reused where it agrees
      if (I.state[i] != act[i]) I.set_state(I.state, i, act[i]);
  }
  I.u0_valid = false;  // a new right-hand side
  std::vector<signed char>& cur = I.state;
  // a border too large, or a pivot of C too small: factorize G at the current set
  const auto ready = [&]() {
    st.largest_border = std::max(st.largest_border, int(I.border.size()));
    if (I.C_ok && int(I.border.size()) <= I.opt.max_border) return true;
    const std::vector<signed char> here = cur;
    return I.refactor(here, st);
  };

  Vec y, x, Ax;
  const auto evaluate = [&]() {
    if (!ready()) return false;
    y = I.multipliers(cur, Axhat, l, u);
    x = xhat - I.times_At_rows(y);
    Ax = I.Ar * x;
    if (y.allFinite() && x.allFinite()) return true;
    st.failure = "not finite";
    return false;
  };
  const auto ytol = [&]() { return 1e-12 * std::max(1.0, y.lpNorm<Eigen::Infinity>()); };

  // primal-dual active-set batches (QpSolver's rule) while the number of rows changing
  // falls; then back to the best iterate for the dual steps. The first evaluation, at the
  // start, also decides whether the start is close enough (with no batches too)
  std::set<std::vector<signed char>> seen;
  int best = std::numeric_limits<int>::max();
  std::vector<signed char> best_state;
  bool evaluated = false;  // y, x and Ax are those of cur
  for (int it = 0;; ++it) {
    if (!evaluate()) return false;
    ++st.batch_iterations;
    const double yt = ytol();
    std::vector<signed char> next = cur;
    int changes = 0;
    for (int i = 0; i < m; ++i) {
      if (cur[i] == 2) continue;
      if (cur[i] == -1 && y[i] > yt) next[i] = 0;
      if (cur[i] == 1 && y[i] < -yt) next[i] = 0;
      if (cur[i] == 0) {
        if (Ax[i] < l[i] - tol)
          next[i] = -1;
        else if (Ax[i] > u[i] + tol)
          next[i] = 1;
      }
      changes += next[i] != cur[i];
    }
    if (changes == 0) {
      act = cur;
      return true;
    }
    if (it == 0 && changes > I.opt.max_border) {
      st.failure = "the start is too far from the answer";
      return false;
    }
    if (it >= I.opt.max_batch_iterations) {
      evaluated = true;
      break;
    }
    if (!seen.insert(cur).second || changes >= best) {  // a cycle, or no progress
      for (int i = 0; i < m; ++i)
        if (cur[i] != best_state[i]) I.set_state(cur, i, best_state[i]);
      break;
    }
    best = changes;
    best_state = cur;
    // a large batch factorizes G at its set: bordering each changed row costs more then (a
    // forward solve, a C column against every border row, an O(k^2) update of C per row)
    if (changes > I.opt.max_batch_border) {
      if (!I.refactor(next, st)) return false;  // cur (= I.state) is `next` now
      continue;
    }
    for (int i = 0; i < m; ++i)
      if (next[i] != cur[i]) I.set_state(cur, i, next[i]);
  }

  // Goldfarb-Idnani from here: first dual feasibility (drop the rows of the wrong sign until
  // none is left), then block steps (all violated rows at once, below) and, when a block
  // makes no progress, one violated row at a time
  for (;;) {
    if (!evaluated && !evaluate()) return false;
    evaluated = false;
    const double yt = ytol();
    std::vector<int> wrong;
    for (int i = 0; i < m; ++i)
      if ((cur[i] == -1 && y[i] > yt) || (cur[i] == 1 && y[i] < -yt)) wrong.push_back(i);
    if (wrong.empty()) break;
    if (int(wrong.size()) > I.opt.max_batch_border) {  // as a large batch: G at the new set
      std::vector<signed char> next = cur;
      for (int i : wrong)
        next[i] = 0;
      if (!I.refactor(next, st)) return false;
    } else {
      for (int i : wrong)
        I.set_state(cur, i, 0);
    }
  }
  bool try_block = I.opt.block_dual_steps;
  for (;;) {
    // the most violated row
    int p = -1;
    double worst = tol;
    signed char sp = 0;
    int violated = 0;
    for (int i = 0; i < m; ++i) {
      if (cur[i] != 0) continue;
      const bool v = l[i] - Ax[i] > tol || Ax[i] - u[i] > tol;
      violated += v;
      if (l[i] - Ax[i] > worst) worst = l[i] - Ax[i], p = i, sp = -1;
      if (Ax[i] - u[i] > worst) worst = Ax[i] - u[i], p = i, sp = 1;
    }
    if (p >= 0 && try_block && violated > 1) {
      // a block dual step: all violated rows B join at once (their bounds b_B). y is dual
      // feasible and 0 on B; the regularized dual function
      //   D(y) = min_x 1/2 x^T P x + q^T x + y^T (A x - b) - delta/2 |y|^2
      // is a concave quadratic on S u B's sign pattern, maximized there by (1)'s y+. Along
      //   y(t) = y + t (y+ - y),  x(t) = x + t (x+ - x)   (x is affine in y)
      // D rises for t in [0, 1]; the first multiplier of S u B to reach 0, at
      //   t = min { y_i / (y_i - y+_i) : y+_i of the wrong sign },
      // leaves (y_i = 0) and the segment starts again from y(t) on the smaller set. A row of
      // B whose y+_i has the wrong sign blocks at t = 0: all such rows leave together, y
      // unchanged. D rises strictly on every segment of positive length and the set shrinks
      // on each of length 0, so no set repeats; a block in which no row of B stays (no
      // progress) is followed by one single step (which always makes some).
      std::vector<signed char> next = cur;
      std::vector<int> B;
      for (int i = 0; i < m; ++i)
        if (cur[i] == 0) {
          if (l[i] - Ax[i] > tol)
            next[i] = -1, B.push_back(i);
          else if (Ax[i] - u[i] > tol)
            next[i] = 1, B.push_back(i);
        }
      if (int(B.size()) > I.opt.max_batch_border) {
        if (!I.refactor(next, st)) return false;
      } else {
        for (int i : B)
          I.set_state(cur, i, next[i]);
      }
      for (;;) {
        if (++st.dual_steps > I.opt.max_dual_steps) {
          st.failure = "dual step budget";
          return false;
        }
        const Vec y0 = y, x0 = x, Ax0 = Ax;
        if (!evaluate()) return false;
        const double yt = ytol();
        double t = 1;
        int block = -1;
        for (int i = 0; i < m; ++i) {
          if (cur[i] != -1 && cur[i] != 1) continue;
          const double yn = y[i];
          if ((cur[i] == -1 && yn > yt) || (cur[i] == 1 && yn < -yt)) {
            const double ti = y0[i] / (y0[i] - yn);
            if (ti < t) t = ti, block = i;
          }
        }
        if (block < 0) break;  // the whole segment: S u B's maximizer
        if (!(t > 0)) {
          // blocked at t = 0: every row whose multiplier is 0 (B's) and would leave with the
          // wrong sign goes at once, y stays where it is (the segment's next start)
          std::vector<int> out;
          for (int i = 0; i < m; ++i) {
            const double yn = y[i];
            if (((cur[i] == -1 && yn > yt) || (cur[i] == 1 && yn < -yt)) &&
                !(y0[i] / (y0[i] - yn) > 0))
              out.push_back(i);
          }
          y = y0, x = x0, Ax = Ax0;
          for (int i : out) {
            y[i] = 0;
            I.set_state(cur, i, 0);
          }
          continue;
        }
        y = y0 + t * (y - y0);
        x = x0 + t * (x - x0);
        Ax = Ax0 + t * (Ax - Ax0);
        y[block] = 0;
        I.set_state(cur, block, 0);
      }
      // progress when some row of B stayed; else one single step below
      bool kept = false;
      for (int i : B)
        kept = kept || cur[i] != 0;
      try_block = kept;
      if (kept) continue;
    }
    try_block = I.opt.block_dual_steps;
    if (p < 0) {
      act = cur;
      return true;
    }
    // raise |y_p| (sign sp) until row p holds, dropping the active rows whose multiplier
    // reaches zero on the way
    for (;;) {
      if (++st.dual_steps > I.opt.max_dual_steps) {
        st.failure = "dual step budget";
        return false;
      }
      if (!ready()) return false;
      const Vec d = I.gi_direction(cur, p);
      // x(t) = x + t sp dx, dx = P^-1 (A_S^T d - a_p)
      Vec e = d;
      e[p] -= 1;
      const Vec dx = I.times_At_rows(e);
      const Vec Adx = I.Ar * dx;
      // row p's regularized value a_p x - delta y_p (4) moves by -t sp (c + delta)
      const double c = -Adx[p] + I.delta;  // a_p^T P^-1 a_p + delta - G_{p,S} d > 0
      const double rho = Ax[p] - I.delta * y[p];
      const double viol = sp < 0 ? l[p] - rho : rho - u[p];
      const double t_full = c > 0 ? viol / c : kInf;
      double t_drop = kInf;
      int drop = -1;
      for (int i = 0; i < m; ++i) {
        if (cur[i] != -1 && cur[i] != 1) continue;
        const double rate = -sp * d[i];  // dy_i / dt
        if ((cur[i] == -1 && rate > 0) || (cur[i] == 1 && rate < 0)) {
          const double t = -y[i] / rate;
          if (t < t_drop) t_drop = t, drop = i;
        }
      }
      if (!(std::min(t_full, t_drop) < kInf)) {
        st.failure = "no bound on the dual step (infeasible?)";
        return false;
      }
      const double t = std::max(0.0, std::min(t_full, t_drop));
      y -= (t * sp) * d;
      y[p] += t * sp;
      x += (t * sp) * dx;
      Ax += (t * sp) * Adx;
      if (!x.allFinite()) {
        st.failure = "not finite";
        return false;
      }
      if (t_full <= t_drop) {
        I.set_state(cur, p, sp);
        break;
      }
      y[drop] = 0;
      I.set_state(cur, drop, 0);
    }
  }
}

}  // namespace vaultgraph::geometry
