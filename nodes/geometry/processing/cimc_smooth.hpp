// Self-supporting smoothing towards constant isotropic mean curvature (paper Sec. 4.2,
// Eqs. 6-8). A surface is CIMC with respect to its stress potential when
//
//   2 F_i = A_i H   at every free vertex                                          (Eq. 6)
//
// (A_i = power-cell area, F_i = load). With Eq. 7,
//   4 A_i = sum_j (*0)_ij |e_ij|^2 + sum_j [(*1)_ij + (*0)_ij] (w_i - w_j),
// Newton's method on Eq. 6 in w_i alone gives the update (Eq. 8)
//
//   w_i' = w_i + lambda (E_i - sum_j [(*1)_ij + (*0)_ij](w_i - w_j))
//                 / (sum_j [(*1)_ij + (*0)_ij] + sum_j d(*1)_ij/dw_i (w_i - w_j)),
//   E_i = 8 F_i / H - sum_j (*0)_ij |e_ij|^2,
//
// i.e. lambda (8 F_i/H - 4 A_i) / (d 4A_i / dw_i). All interior vertices are updated at once
// (Jacobi) from one power dual; the regular triangulation and its dual are recomputed after
// every iteration (footnote 2). Boundary weights stay fixed.
//
// Damping (our choice, documented): a step is accepted only if it lowers the merit
// sum_i (4 A_i - 8 F_i / H)^2 over the interior vertices; otherwise lambda is halved and the
// step retried (down to min_lambda). After an accepted step lambda doubles again (<= 1).
// Hidden vertices (Sec. 4.2) are repaired after each step: the weight of a hidden vertex is
// reset so that its lifted point lies on the lifted triangle containing it, lowered by
// 1e-3 h^2 (h = that triangle's longest edge) so that it reappears with a small cell
// (1e-2, 1e-1 h^2 if it stays hidden); the input's hidden vertices are repaired first.
// keep_topology: lambda is halved until the triangulation has exactly the old edges.
#pragma once

#include <functional>
#include <optional>

#include "geometry/equilibrium/power_diagram.hpp"
#include "geometry/triangulation/triangulation.hpp"

namespace vaultgraph::geometry {

struct CimcIteration;

struct CimcOptions {
  std::optional<double> H;  ///< curvature constant; default: median of 2F_i/A_i (initial mesh)
  int iterations = 35;      ///< maximal number of accepted iterations
  double tolerance = 1e-6;  ///< stop when max_i |2F_i/A_i - H| <= tolerance * H
  double lambda = 1.0;      ///< initial damping
  double min_lambda = 1.0 / 1024;
  bool keep_topology = false;
  bool repair_hidden = true;
  /// Called with every log line (iteration 0, then each accepted step) as soon as it is
  /// known: a host's progress report. It may throw to stop the smoothing (cancel).
  std::function<void(const CimcIteration&)> on_iteration;
};

/// One line of the log; iteration 0 is the input (after repairing its hidden vertices).
struct CimcIteration {
  int iteration = 0;
  double spread = 0;         ///< standard deviation of H_i = 2F_i/A_i over interior vertices
  double max_deviation = 0;  ///< max_i |H_i - H|
  double merit = 0;          ///< sum_i (4A_i - 8F_i/H)^2
  int flips = 0;             ///< edges of this triangulation that were not edges before
  int hidden = 0;            ///< hidden interior vertices after the step, before repair
  int repaired = 0;          ///< hidden vertices whose weight was reset
  double lambda = 0;         ///< damping of the accepted step
  int trials = 0;            ///< triangulations computed for this step
};

struct CimcResult {
  Triangulation triangulation;  ///< the smoothed regular triangulation (weights inside)
  double H = 0;
  std::vector<CimcIteration> log;
  bool converged = false;
};

/// Smooths t with fixed loads F (#V, downward; only interior vertices matter). Throws
/// GeometryError when #F != #V, H <= 0, or the triangulation has no interior vertex.
/// Cost per iteration: one power dual plus one regular triangulation per trial step.
CimcResult cimc_smooth(const Triangulation& t, const VertexData<double>& F,
                       const CimcOptions& options = {});

/// Eq. 8's denominator d(4 A_i)/dw_i at interior vertex i, from the cotan form (Eq. 5).
double cimc_newton_denominator(const PowerDiagram& d, int i);
/// Same with the diagram's force densities r = hodge_star(d) already computed (O(degree)).
double cimc_newton_denominator(const PowerDiagram& d, const EdgeData<double>& r, int i);

/// H_i = 2F_i / A_i (NaN where A_i <= 0 or the vertex is not interior).
VertexData<double> cimc_curvatures(const PowerDiagram& d, const VertexData<double>& F);

}  // namespace vaultgraph::geometry
