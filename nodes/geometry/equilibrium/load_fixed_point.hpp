// Heights for loads that depend on the heights (self-weight, surface pressure, fill), and the
// one scale factor on all force densities that gives a prescribed rise (issue 13 §1, §2).
//
// Scaling every force density by lambda scales the height system (paper Eq. 2) by lambda:
//
//   z = z_h + u / lambda,   L z_h = 0 with z_h = support heights,   L u = F with u = 0 there
//
// (L the Laplacian of r, docs/conventions.md). So for fixed loads a target rise T picks
// mu = 1/lambda from max_i (z_h,i + mu u_i) - min_supports z = T, a convex, nondecreasing,
// piecewise-linear equation in mu (u >= 0 for F >= 0) that Newton's method solves exactly in
// a few steps from above; a target height z_v at vertex v gives mu = (z_v - z_h,v) / u_v.
// With loads F(z) the map z -> z_h + mu(z) L^-1 F(z) (mu chosen for the target each time, or
// mu = 1 without one) is iterated to its fixed point with Anderson acceleration (depth m,
// Walker & Ni 2011): x_{k+1} = H(x_k) - dH gamma, gamma = argmin |f_k - dF gamma|, f = H(x) - x.
// Anderson mixes the loads, not the heights: x = F, H(F) = F(G(F)) (the heights of F, then
// their loads), so a step is one solve and ONE load evaluation (mixing heights needed the
// loads of G(x) for the stop test and those of the mixed heights for the next solve: two
// evaluations of the 3D tributary areas a step). The stop test is the same: the heights
// g = G(F_k) are in exact equilibrium with F_k, and |F(g) - F_k| <= tolerance max |F(g)|.
// Every step is one solve with the factorization kept (lambda does not change L's pattern
// or its factor: L/lambda^-1 is the same matrix up to the scale carried by mu). The early
// steps are inexact (Dembo, Eisenstat & Steihaug's forcing, applied to the fixed point): step
// k's solve may stop at a relative height error of `forcing` times the previous step's
// relative load change (an iterative solver then runs fewer iterations while the fixed point
// is still far); the step that meets the tolerance is always an exact solve.
//
// Near the fold (a force diagram barely strong enough) the map's Jacobian has an eigenvalue
// close to 1 and Anderson slows to a linear contraction (0.4 per step on the L-shaped plan at
// 1.5x its threshold). With the loads' derivative J = dF/dz given, the iteration then switches
// to Newton's method on the fixed-point residual r(x) = G(x) - x in the heights (from the
// heights g of the last mixed loads, whose loads F(g) are at hand: one plain step first):
//
//   (I - G'(x)) dx = r(x),   G'(x) v = mu w + dmu u,   w = L^-1 (J v),   dmu = -mu w_a / u_a
//
// (u = L^-1 F(x), a the vertex that sets mu: the highest one for a rise, v for a target height;
// without a target mu = 1, dmu = 0, and this is (L - J) dx = F(x) - L x preconditioned by L).
// The system is solved by GMRES (Saad & Schultz 1986), one exact height solve per inner
// iteration, inexactly: to the relative residual eta_k of Eisenstat & Walker (1996, choice 2),
// eta_k = 0.9 (|dF_k| / |dF_k-1|)^2, at most `newton_forcing_max` and no tighter than
// `newton_gmres_tolerance` or than the stop needs (0.5 tolerance / relative change). Far from
// the fixed point a rough step is as good as an exact one (the quadratic error dominates);
// near it eta falls with the square of the contraction. Near the fold of the L-shaped plan
// (1.6-2x its threshold) this took 53, 38, 32 solves where a fixed 1e-6 took 68, 47, 39.
// The switch happens when Anderson's contraction over its last three steps, (max|dF_k| /
// max|dF_k-3|)^(1/3), exceeds `newton_switch_ratio`, from step 5 on: one step's ratio
// oscillates (0.05-0.55 on graphs/dome.json, where Anderson alone then converges in 10-15
// steps but a switch on one ratio above 0.3 made it 16-26 solves of Newton), while near the
// fold it stays at ~0.4 step after step (0.4: on the dome at 1.9 x its density 0.3 switched
// and took 22 solves, Anderson alone 16).
#pragma once

#include <functional>
#include <string>

#include "geometry/core/types.hpp"

namespace vaultgraph::geometry {

/// What the scale factor lambda is chosen for.
struct HeightTarget {
  enum class Kind { none, rise, vertex_height };
  Kind kind = Kind::none;
  double value = 0;         ///< the rise (max z - lowest support) or the height z_v (m)
  int vertex = -1;          ///< vertex_height: the vertex v
  VertexData<bool> hidden;  ///< vertices not in the network (not counted in the rise); may be empty
};

struct LoadFixedPointOptions {
  int max_iterations = 100;
  /// stop when max |F(z_new) - F(z)| <= tolerance * max |F|
  double tolerance = 1e-10;
  int anderson_depth = 5;  ///< 0: plain fixed-point iteration
  /// inexact early solves: relative height accuracy = forcing x the previous relative load
  /// change (the first step: forcing x 0.1); 0: every solve exact
  double forcing = 1e-2;
  /// plan span (m), for the "force diagram too weak" diagnosis (0: no diagnosis)
  double span = 0;
  /// J(z): the loads' derivative dF/dz at z as a linear map v -> J v (#V, v zero on the
  /// fixed vertices), built once per Newton step and applied once per GMRES iteration;
  /// optional: without it the iteration is Anderson's only
  std::function<std::function<VertexData<double>(const VertexData<double>& v)>(
      const VertexData<double>& z)>
      loads_jacobian;
  /// Newton when the contraction per step over the last three steps exceeds this (from step 5)
  double newton_switch_ratio = 0.4;
  /// GMRES: the relative residual of each Newton system is Eisenstat & Walker's forcing
  /// (header), between newton_gmres_tolerance and newton_forcing_max; its most inner
  /// iterations (solves)
  double newton_gmres_tolerance = 1e-6;
  double newton_forcing_max = 0.1;
  int newton_gmres_max = 40;
};

struct LoadFixedPointResult {
  VertexData<double> z;  ///< heights (#V)
  VertexData<double> F;  ///< the loads in equilibrium with z (#V)
  double lambda = 1;     ///< the factor on all force densities (1 without a target)
  int iterations = 1;    ///< steps of the fixed point, Anderson + Newton (1 for fixed loads)
  int newton_steps = 0;  ///< of which Newton steps
  int solves = 1;        ///< height solves in all (GMRES inner iterations included)
};

/// Heights (and lambda) for loads F(z).
/// @param solve      z = solve(F, z_fixed, accuracy): one height solve with the force
///                   densities as given (factorization kept by the caller); z_fixed
///                   prescribes the fixed vertices, and on them solve returns z_fixed.
///                   accuracy 0: as exact as the solver is; > 0: a relative height error up
///                   to that is enough (an iterative solver may stop there).
/// @param loads      F(z) (#V); called with the start heights z_fixed first.
/// @param z_fixed    #V, the fixed vertices' heights (others ignored).
/// @param fixed      #V, true where the height is prescribed.
/// @param constant_loads  true when loads(z) does not depend on z (one solve, no iteration)
/// Throws GeometryError: an unreachable target (naming why), non-convergence, and a force
/// diagram too weak for self-weight (no fixed point: heights grow without bound), with the
/// factor to scale the force densities by.
LoadFixedPointResult solve_load_fixed_point(
    const std::function<VertexData<double>(const VertexData<double>&, const VertexData<double>&,
                                           double)>& solve,
    const std::function<VertexData<double>(const VertexData<double>&)>& loads,
    const VertexData<double>& z_fixed, const VertexData<bool>& fixed, bool constant_loads,
    const HeightTarget& target, const LoadFixedPointOptions& options);

}  // namespace vaultgraph::geometry
