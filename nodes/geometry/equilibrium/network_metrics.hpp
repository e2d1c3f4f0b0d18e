// Scalar summaries of a thrust network, for sweeps and reports: heights, rise and span,
// loads and reactions, and the horizontal thrust the supports must resist.
//
//   horizontal thrust at support s:  H_s = sum_j r_sj (p_j - p_s)   (xy components)
//   (the horizontal force the network exerts on s; its vertical counterpart is the reaction)
#pragma once

#include "geometry/equilibrium/height_solve.hpp"

namespace vaultgraph::geometry {

struct NetworkMetrics {
  double max_height = 0, min_height = 0, mean_height = 0;  ///< over non-hidden vertices
  double rise = 0;                                         ///< max height minus the lowest support
  double span = 0;  ///< the larger side of the xy bounding box
  double total_load = 0, total_reaction = 0;
  double horizontal_thrust = 0;  ///< sum over supports of |H_s|
  double max_axial_force = 0;
  /// volume between the surface and the plane z = 0: sum over faces of the xy area times the
  /// mean of the three heights (exact for the piecewise-linear surface)
  double volume = 0;
  /// load path sum_e |axial force_e| |3D edge_e| = sum_e |r_e| |e|^2 (the structural volume
  /// of the network per unit allowable stress)
  double load_path = 0;
  int hidden = 0, supports = 0;
};

NetworkMetrics network_metrics(const ThrustNetwork& net);

}  // namespace vaultgraph::geometry
