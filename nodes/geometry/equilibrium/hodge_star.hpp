// Discrete Hodge star on primal edges = force density (paper Eqs. 3-5, docs/conventions.md):
//
//  Eq. 4:  *1_ij = sgn((c_ijk - c_ijl) . e_ij^perp) |c_ijk - c_ijl| / |e_ij|
//  Eq. 5:  *1_ij = 1/2 ( cot a_k + cot a_l
//                 + [(w_i - w_k) cot a_j^(k) + (w_j - w_k) cot a_i^(k)] / |e_ij|^2
//                 + [(w_i - w_l) cot a_j^(l) + (w_j - w_l) cot a_i^(l)] / |e_ij|^2 )
//          a_k = angle at k in face ijk; a_i^(k), a_j^(k) = angles at i, j in face ijk.
//
// Edge e = (i, j), i < j, e = p_j - p_i, e^perp = e rotated +90 deg (pointing into the face on
// the left of i->j); c_ijk = dual point on the left, c_ijl on the right (PowerDiagram::
// dual_edges). r_e = *1_e >= 0 is compression; r_e < 0 (tension) is reported, never clamped.
// Boundary edges: the dual edge ends at the segment point c_k on unsupported segments; on
// supported boundary edges the dual edge has length 0, so r_e = 0 (no force used anywhere).
#pragma once

#include "geometry/equilibrium/power_diagram.hpp"

namespace vaultgraph::geometry {

/// Eq. 4 from the power dual. #E values, units 1 (force / horizontal length per length).
EdgeData<double> hodge_star(const PowerDiagram& d);

/// Eq. 5 (cotan form) on interior edges, from positions and weights alone. Boundary edges
/// carry the one-face half of Eq. 5 plus, on a segment edge, the signed distance of c_k from
/// the edge line / |e| (the outer "half-dual" edge), which equals Eq. 4 there.
EdgeData<double> hodge_star_cotan(const PowerDiagram& d);

/// Round-off zero of force densities (docs/conventions.md, "Tension by round-off"): r_e is
/// tension only when r_e < -kRoundOffZero * max|r|; smaller magnitudes are zero (a grid with a
/// hole gave r_e = -1.1e-14 on edges whose exact value is 0).
constexpr double kRoundOffZero = 1e-12;
inline bool is_tension(double r, double max_abs_r) {
  return r < -kRoundOffZero * max_abs_r;
}

/// Summary of force densities: min, max, mean, median, count of negative (tension) edges
/// (is_tension against the largest |r_e| summarized),
/// and a histogram of `bins` equal bins over [min, max]. Computed in fixed parallel chunks:
/// the same bytes on any number of threads (the mean is summed chunk by chunk).
struct ForceDensitySummary {
  double min = 0, max = 0, mean = 0, median = 0;
  int negative = 0;
  int count = 0;
  std::vector<int> histogram;
  double bin_width = 0;  ///< bin k covers [min + k w, min + (k+1) w)
};
/// Only edges with include[e] (e.g. interior edges) when given; else all edges.
ForceDensitySummary summarize(const EdgeData<double>& r, int bins = 20,
                              const std::vector<bool>& include = {});
/// The summary over the interior edges of `topology` (what ForceDensity reports).
ForceDensitySummary summarize_interior(const EdgeData<double>& r, const MeshTopology& topology,
                                       int bins = 20);

}  // namespace vaultgraph::geometry
