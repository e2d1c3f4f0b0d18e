// The starting point of the thrust-in-envelope NLP (thrust_in_envelope.hpp) from the pipeline:
// the heights of the given weights (one height solve, supports at the springing), with the
// force diagram scaled so that the network fits the envelope (docs/assessment.md "Starting
// point"). Scaling the force densities by mu scales the heights above the springing by 1/mu
// (T1 is linear in z for fixed r), and r(mu w + (1 - mu)|p|^2) = mu r(w) because r(|p|^2) = 0
// (all weighted circumcentres at the origin), so every scale is one choice of weights.
#pragma once

#include <vector>

#include "geometry/assessment/envelope.hpp"

namespace vaultgraph::geometry {

/// The smallest s in [s_lo, s_hi] with lo_i(s) <= z_i <= hi_i(s) at every listed vertex
/// (bisection to 1e-9 relative: the bounds widen monotonically with s); s_hi when even s_hi
/// does not contain them.
double containing_scale(const Envelope& envelope, const VertexData<Point2>& p,
                        const VertexData<double>& z, const std::vector<int>& vertices, double s_lo,
                        double s_hi);

/// How far the heights z0 + k dz are stretched (k, the inverse force scale) and the
/// thickness scale s they need.
struct StartScale {
  double k = 1;  ///< heights above the springing: k dz (force densities scaled by s / k)
  double s = 1;  ///< thickness scale of the start
};

/// min_thickness: the stretch k minimizing containing_scale(z0 + k dz) (a log-spaced scan
/// of k over four decades about k_guess, then golden-section refinement).
StartScale thinnest_containing_stretch(const Envelope& envelope, const VertexData<Point2>& p,
                                       const VertexData<double>& dz, double z0,
                                       const std::vector<int>& vertices, double k_guess,
                                       double s_lo, double s_hi);

/// min_thickness's feasible start (docs/assessment.md "Starting point"), shared by both
/// formulations: the heights z0 + k (z_start_i - z0) of the free vertices (supports whose
/// height is free stay at z0) stretched by the k of thinnest_containing_stretch over every
/// vertex with a free height, and s 5 % above that thinnest envelope's s0 (at most s_hi).
/// Returns that k and s (the force densities then scale by s / k: the loads are s f).
StartScale feasible_thickness_start(const Envelope& envelope, const VertexData<Point2>& p,
                                    const VertexData<bool>& free_height,
                                    const VertexData<bool>& supported,
                                    const VertexData<double>& z_start, double z0, double k_guess,
                                    double s_lo, double s_hi);

}  // namespace vaultgraph::geometry
