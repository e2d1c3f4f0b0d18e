// The elimination tree's cut into two parts and a top (see ldlt_split.hpp).
#include "geometry/equilibrium/ldlt_split.hpp"

#include <algorithm>
#include <numeric>

#include "geometry/core/parallel.hpp"

namespace vaultgraph::geometry {

LdltSplit split_elimination_tree(const Eigen::SparseMatrix<double>& L, long min_entries,
                                 int parts) {
  LdltSplit s;
  const int K = std::max(2, parts);
  const int n = int(L.cols());
  const int* Lp = L.outerIndexPtr();
  const int* Li = L.innerIndexPtr();
  if (n < 2 || L.nonZeros() < min_entries || !L.isCompressed()) return s;
  // strictly lower, rows ascending per column (or no split)
  std::vector<char> bad(std::size_t(n + kParallelChunk - 1) / kParallelChunk, 0);
  parallel_chunks(n, kParallelChunk, [&](int j0, int j1) {
    for (int j = j0; j < j1; ++j)
      for (int p = Lp[j]; p < Lp[j + 1]; ++p)
        if (Li[p] <= (p > Lp[j] ? Li[p - 1] : j)) bad[j0 / kParallelChunk] = 1;
  });
  if (std::find(bad.begin(), bad.end(), 1) != bad.end()) return s;
  std::vector<int> parent(n, -1);
  for (int j = 0; j < n; ++j)
    if (Lp[j] < Lp[j + 1]) parent[j] = Li[Lp[j]];
  // cost per vertex and per subtree (parent(j) > j: one ascending pass sums the subtrees)
  std::vector<double> cost(n), subtree(n);
  for (int j = 0; j < n; ++j)
    cost[j] = 1.0 + 2.0 * (Lp[j + 1] - Lp[j]);
  for (int j = 0; j < n; ++j) {
    subtree[j] += cost[j];
    if (parent[j] >= 0) subtree[parent[j]] += subtree[j];
  }
  // children, ascending (CSR by parent)
  std::vector<int> child_start(n + 1, 0), children(n);
  for (int j = 0; j < n; ++j)
    if (parent[j] >= 0) ++child_start[parent[j] + 1];
  std::partial_sum(child_start.begin(), child_start.end(), child_start.begin());
  {
    std::vector<int> fill(child_start.begin(), child_start.end() - 1);
    for (int j = 0; j < n; ++j)
      if (parent[j] >= 0) children[fill[parent[j]]++] = j;
  }
  // the subtrees' roots, the costliest last (ties: the larger column is costlier)
  const auto lighter = [&](int a, int b) {
    return subtree[a] != subtree[b] ? subtree[a] < subtree[b] : a < b;
  };
  std::vector<int> cand;
  for (int j = 0; j < n; ++j)
    if (parent[j] < 0) cand.push_back(j);
  std::sort(cand.begin(), cand.end(), lighter);
  const auto deal = [&](const std::vector<int>& roots, std::vector<std::vector<int>>* bins) {
    std::vector<double> load(K, 0.0);
    for (auto it = roots.rbegin(); it != roots.rend(); ++it) {  // costliest first (LPT)
      const int b = int(std::min_element(load.begin(), load.end()) - load.begin());
      load[b] += subtree[*it];
      if (bins) (*bins)[b].push_back(*it);
    }
    return load;
  };
  double top_cost = 0, best = -1, best_top = 0;
  std::vector<int> best_cand;
  while (true) {
    const auto load = deal(cand, nullptr);
    // two cores: the parts take at least half their sum and at least the largest part
    const double c = std::max(*std::max_element(load.begin(), load.end()),
                              0.5 * std::accumulate(load.begin(), load.end(), 0.0)) +
                     top_cost;
    if (*std::min_element(load.begin(), load.end()) > 0 && (best < 0 || c < best)) {
      best = c;
      best_cand = cand;
      best_top = top_cost;
    }
    if (cand.empty() || (best >= 0 && top_cost >= best)) break;
    const int r = cand.back();  // the costliest root to the top, its children in
    cand.pop_back();
    top_cost += cost[r];
    for (int q = child_start[r]; q < child_start[r + 1]; ++q)
      cand.insert(std::upper_bound(cand.begin(), cand.end(), children[q], lighter), children[q]);
  }
  if (best < 0) return s;
  // the parts: every vertex of a subtree dealt to it (own_end: its entries up to the
  // subtree's root, the rows above it are top rows)
  std::vector<std::vector<int>> bins(K);
  const auto load = deal(best_cand, &bins);
  std::vector<int> where(n, -1);  // the part, -1 top
  s.own_end.assign(n, 0);
  s.part.resize(K);
  for (int b = 0; b < K; ++b) {
    std::vector<int> stack;
    for (int root : bins[b]) {
      stack.push_back(root);
      while (!stack.empty()) {
        const int j = stack.back();
        stack.pop_back();
        where[j] = b;
        s.part[b].push_back(j);
        s.own_end[j] = int(std::upper_bound(Li + Lp[j], Li + Lp[j + 1], root) - Li);
        for (int q = child_start[j]; q < child_start[j + 1]; ++q)
          stack.push_back(children[q]);
      }
    }
    std::sort(s.part[b].begin(), s.part[b].end());
  }
  for (int j = 0; j < n; ++j)
    if (where[j] < 0) s.top.push_back(j);
  s.cost = load;
  s.cost.push_back(best_top);
  return s;
}

}  // namespace vaultgraph::geometry
