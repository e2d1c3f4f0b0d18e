// The split of an LDL^T factor's elimination tree into K independent parts and a top, so
// the triangular solves (ldlt_solve.hpp) run on two cores, the same bytes on any number of
// threads.
//
// L's elimination tree: parent(j) = the first row below the diagonal in column j (Eigen stores
// each column's rows ascending). Column j of L only has rows on the path from j to its root,
// and row i only has columns in the subtree under i. Cut the tree into disjoint subtrees,
// dealt to the parts 0 .. K-1, and the rest, the top (every ancestor of a cut subtree; closed
// upwards). Then no entry of L couples two parts; a part's column has rows in its own subtree
// (up to the subtree's root: [Lp_j, own_end_j)) and above it in the top; a top column only
// top rows.
//
// Forward solve L w = y, column j scattering w_j into the rows below: each part scatters its
// columns, ascending, into its own rows (all of a part row's updates come from its part, in
// the serial order) and into its own buffer a_b for the top rows, the parts in parallel; then
// the top's columns, ascending: column j takes w_j = ((y_j - a_0,j) - a_1,j) ... - a_K-1,j
// (y_j holding the updates of the top columns before it) and scatters it, as in the serial
// loop. Backward solve L^T x = v, a dot product per column over its rows (ancestors): the
// top's columns, descending, then the parts', descending, in parallel; each dot product is
// the serial one. So the bytes depend on the split (the top rows' sums are grouped by part:
// the last bits differ from the serial solve's) but not on the thread count or the run; the
// split depends only on L's pattern.
//
// The cut: start from the roots as the subtrees; repeatedly move the root of the costliest
// subtree to the top (its children become subtrees); after each step deal the subtrees to the
// K parts largest first to the lightest part (LPT) and keep the step with the least
// max(largest part, half the parts' sum) + top (two cores); stop when the top alone costs more
// than the best. Cost of a vertex: 1 + 2 x its column's entries (one scatter, one dot
// product). Deterministic (ties by column index).
#pragma once

#include <Eigen/Sparse>
#include <vector>

namespace vaultgraph::geometry {

struct LdltSplit {
  /// the columns of each part, ascending
  std::vector<std::vector<int>> part;
  /// per column of a part: the end (position in L) of its entries in its own subtree's rows
  std::vector<int> own_end;
  /// the top's columns, ascending
  std::vector<int> top;
  /// the estimated work (entries) of each part, then of the top
  std::vector<double> cost;
  bool empty() const { return part.empty(); }
};

/// Parts the tree is cut into for two cores: more than two, so that a core taken by another
/// process for a while (a descheduled TBB worker) costs one part, not half the solve
constexpr int kLdltSplitParts = 6;

/// Splits the elimination tree of L (strictly lower part, CSC, rows ascending per column:
/// SimplicialLDLT's matrixL().nestedExpression()). Empty (no split: solve serially) when L
/// has fewer than `min_entries` entries, when its rows are not sorted, or when no cut gives
/// each part work.
LdltSplit split_elimination_tree(const Eigen::SparseMatrix<double>& L, long min_entries,
                                 int parts = kLdltSplitParts);

/// Entries of L from which HeightSolver splits its solves (measured: docs/performance.md,
/// "issue 14: the triangular solves on two cores").
constexpr long kLdltSplitMinEntries = 400000;

}  // namespace vaultgraph::geometry
