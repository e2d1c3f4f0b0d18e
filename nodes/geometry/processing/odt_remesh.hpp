// Self-supporting remeshing: a generalized optimal Delaunay triangulation (paper Sec. 4.3,
// Eqs. 9-14, Remark 2). Given a target stress potential Phi_0 (locally convex), the
// discretization error (Eq. 11) of the piecewise-linear interpolant Phi of Phi_0 on the
// regular triangulation of (p_i, w_0(p_i)) simplifies to (Eq. 12; Chen & Xu 2004, d = 2)
//
//   E = 1/3 sum_i Phi_0(p_i) |Omega_i| - int_Omega Phi_0,      |Omega_i| = one-ring area,
//
// and the vertex update that zeroes dE/dp_i (Eq. 14) is
//
//   p_i' = sum_{T in Omega_i} |T| c_T / sum |T| + grad w_0(p_i) / 2,
//   w_0 = |p|^2 - 2 Phi_0 (Eq. 10),  so  grad w_0 / 2 = p - grad Phi_0,
//
// with c_T the weighted circumcenter. Steps (a)-(d): move interior vertices by Eq. 14, set
// w_i = w_0(p_i), recompute the regular triangulation, repeat until the largest proposed
// move |p_i' - p_i| + |w_i' - w_i| < tolerance * L (L = bounding-box diagonal). Step (e):
// loads F_i = A(p_i) F(p_i) with F the piecewise-linear pressure F_i^0 / A(p_i^0) of the
// initial mesh (A = one-ring area / 3); a supported vertex (no load of its own) takes the
// mean pressure of its free neighbours, so the field does not fall to 0 at the supports.
// With Phi_0 = (x^2 + y^2)/2, w_0 = 0: classic ODT (Alliez et al. 2005), circumcenters.
//
// Robust step (our choice). The plain Eq. 14 step diverges for anisotropic Phi_0 such as
// x^2 + 5y^2 + xy: with the connectivity fixed, E as a function of one interior p_i is
// 1/3 Phi_0(p_i)|Omega_i| + (linear in p_i), so Eq. 14 is the Newton step only when
// Hess Phi_0 = I; in general the Newton step is Q^-1 (p' - p), Q = Hess Phi_0(p_i)
// (`precondition`, on by default). On top of it, `line_search` takes
// p + alpha (p' - p) with the largest alpha in {1, 1/2, ..., 1/1024} that lowers E (Eq. 12,
// evaluated on the new regular triangulation; the integral is constant since the boundary
// is fixed) and keeps every point inside the domain; the next step starts at 2 alpha. The
// stopping rule uses the *proposed* (undamped) move, so damping cannot stop the iteration
// early; it also stops when no alpha lowers E (a local minimum of E to round-off).
// Acceleration (our choice): after a full step the first trial adds a heavy-ball term
// momentum (p - p_previous) (restarted whenever it does not lower E), each vertex's step is
// capped at max_step times its shortest edge, and steps that make slivers are rejected
// (min_area); see OdtOptions. Fig. 6b: 46 instead of 194 iterations.
// `plain` (alpha = 1) and `damped` (fixed alpha) reproduce the paper's rule and the
// prototype's fix.
#pragma once

#include <functional>

#include "geometry/processing/stress_potential.hpp"
#include "geometry/triangulation/triangulation.hpp"

namespace vaultgraph::geometry {

enum class OdtStep { line_search, plain, damped };

struct OdtIteration;

struct OdtOptions {
  int max_iterations = 300;
  double tolerance = 1e-4;  ///< times L, on the proposed move (step d)
  OdtStep step = OdtStep::line_search;
  double damping = 0.1;  ///< alpha for OdtStep::damped
  /// Precondition the Eq. 14 move d_i by the local Hessian Q_i of Phi_0 (d_i <- Q_i^-1 d_i):
  /// Q_i from a least-squares quadratic fit of Phi_0 at p_i and its one-ring (its two-ring
  /// when it has fewer than 5 neighbours), or Phi_0's own Hessian when the potential has a
  /// jet (the tabulated estimate); exact for a quadratic Phi_0; Q = I for Phi_0 = |p|^2/2,
  /// i.e. classic ODT is unchanged.
  bool precondition = true;
  /// Heavy-ball momentum for OdtStep::line_search: the first trial of every step after the
  /// first is p + alpha (p' - p) + momentum (p - p_previous); when it does not lower E the
  /// step falls back to the plain line search (restart). 0: off (the plain line search).
  double momentum = 0.7;
  /// OdtStep::line_search rejects a trial step whose triangulation has a face smaller than
  /// min_area times the input's mean face area and smaller than the current smallest face (a
  /// vertex pressed onto the boundary makes a sliver there: E hardly notices, the force
  /// densities blow up, and the line search stalls).
  double min_area = 1e-2;
  /// OdtStep::line_search caps each vertex's step at max_step times its shortest one-ring
  /// edge (before alpha): a vertex whose proposal jumps several edges (at 1e5 vertices, near
  /// the boundary) would otherwise shrink every step through the common alpha and stall the
  /// search. <= 0: no cap. The stopping rule (d) uses the uncapped proposal.
  double max_step = 0.5;
  /// Called with every log line (iteration 0, then each accepted step) as soon as it is
  /// known: a host's progress report. It may throw to stop the remeshing (cancel).
  std::function<void(const OdtIteration&)> on_iteration;
};

struct OdtIteration {
  int iteration = 0;
  double energy = 0;    ///< 1/3 sum_i Phi_0(p_i)|Omega_i| (Eq. 12 without the constant integral)
  double max_move = 0;  ///< max proposed |p' - p| + |w' - w| (step d)
  double alpha = 0;     ///< step taken
  int flips = 0;        ///< edges not present before the step
  double momentum = 0;  ///< beta of the step's heavy-ball term (0: a plain line-search step)
};

struct OdtResult {
  Triangulation triangulation;  ///< points moved, weights w_0(p_i), regular again
  VertexData<double> loads;     ///< step (e): A(p_i) F(p_i) on free vertices, 0 on supports
  std::vector<OdtIteration> log;
  bool converged = false;
  double L = 0;  ///< bounding-box diagonal
};

/// Remeshes t towards Phi_0 with initial loads F0 (#V, per vertex of t). Boundary (loop)
/// vertices are fixed. Throws GeometryError on #F0 != #V or when a step leaves no valid
/// triangulation.
OdtResult odt_remesh(const Triangulation& t, const StressPotential& phi0,
                     const VertexData<double>& F0, const OdtOptions& options = {});

/// One proposal of Eq. 14 for every vertex with `movable` (others keep their position), on
/// the triangulation t (weights inside t are used for the weighted circumcenters).
VertexData<Point2> odt_proposal(const Triangulation& t, const StressPotential& phi0,
                                const VertexData<bool>& movable, bool precondition = false);

/// Eq. 12 without the integral: 1/3 sum_T |T| (Phi_0(a) + Phi_0(b) + Phi_0(c)).
double odt_energy(const Triangulation& t, const StressPotential& phi0);

}  // namespace vaultgraph::geometry
