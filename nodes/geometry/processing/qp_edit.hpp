// Weight editing with fixed connectivity (paper Sec. 5, Eq. 15; Fig. 10, Fig. 11):
//
//   min_w  sum_i (w_i - w^_i)^2 + sum_k (h_k - h^_k)^2
//   s.t.   *1_e(w) >= eps                  on every interior edge (Eq. 5, affine in w)
//          (|p_i|^2 - w_i)/2 = a_k x_i + b_k y_i + h_k   for every vertex i of segment k
//          w_i = w^_i                      for fixed vertices (sharp features, Fig. 11)
//          Phi_v >= lifted triangle at p_v  for hidden vertices v (they stay hidden)
//
// The segment points c_k = (a_k, b_k) are the current ones or the caller's targets (Fig. 10:
// moving the dual vertices); the offsets h_k are variables penalized towards h^_k (their
// current values), or fixed. The result keeps the input's faces: with *1 >= eps >= 0 it is
// locally regular. Solved by QpSolver (primal-dual active set on the normal matrix, interior
// point and dual active set as fallbacks; warm starts through QpEditor).
#pragma once

#include <memory>
#include <optional>

#include "geometry/equilibrium/power_diagram.hpp"
#include "geometry/optimization/qp_solver.hpp"

namespace vaultgraph::geometry {

struct SegmentTarget {
  int segment = 0;  ///< index into PowerDiagram::segments
  double a = 0, b = 0;
};

struct QpEditOptions {
  double epsilon = 0;                   ///< lower bound of *1 on interior edges
  VertexData<bool> fixed;               ///< empty, or #V flags: w_i held at w^_i
  std::vector<SegmentTarget> segments;  ///< new (a_k, b_k); others keep the current ones
  bool free_offsets = true;             ///< h_k variables (penalized) or fixed at h^_k
  /// QpEditor's re-solves start from the previous active set; else each one takes the cold
  /// path of a fresh editor (same bits and solver statistics), reusing only the set-up
  bool warm_start = true;
  QpOptions qp;
};

struct QpEditResult {
  Triangulation triangulation;     ///< input faces, new weights
  std::vector<double> h;           ///< segment offsets h_k
  bool as_asked = false;           ///< w == w^ (and h == h^): the edit needed no correction
  double max_change = 0;           ///< max_i |w_i - w^_i|
  double min_star = 0;             ///< min *1 over interior edges
  std::vector<Edge> active_edges;  ///< interior edges with *1 = eps at the optimum
  int active_hidden = 0;           ///< hidden-vertex rows at their bound
  QpSolution qp;                   ///< solver statistics
};

/// Keeps the constraint matrix and the solver's symbolic factorization for one diagram:
/// repeated edits (w^ changes) are warm-started from the previous active set.
class QpEditor {
 public:
  QpEditor(const PowerDiagram& d, const QpEditOptions& options = {});
  ~QpEditor();
  /// Throws GeometryError when #w^ != #V or the constraints are infeasible (message says
  /// which kind of constraint was asked for), or the solver did not converge.
  QpEditResult solve(const VertexData<double>& w_hat);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// One-shot edit.
QpEditResult qp_edit(const PowerDiagram& d, const VertexData<double>& w_hat,
                     const QpEditOptions& options = {});

}  // namespace vaultgraph::geometry
