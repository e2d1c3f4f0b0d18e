// Scalar summaries of a thrust network, for sweeps and reports: heights, rise and span,
// loads and reactions, and the horizontal thrust the supports must resist.
//
//   horizontal thrust at support s:  H_s = sum_j r_sj (p_j - p_s)   (xy components)
//   (the horizontal reaction of s, pointing into the vault; the network pushes on s with -H_s)
// Support loops: the supported vertices joined by network edges between two supports (a
// supported boundary loop, a run of supports on it, an isolated column), each with its total
// thrust sum_s |H_s| and its resultant sum_s R_s, what one buttress or tie must resist.
#pragma once

#include "geometry/equilibrium/height_solve.hpp"

namespace vaultgraph::geometry {

struct SupportLoop {
  std::vector<int> vertices;          ///< ascending
  double thrust = 0;                  ///< sum over its supports of |H_s| (kN)
  Point3 resultant = Point3::Zero();  ///< sum over its supports of the 3D reaction (kN)
};

struct NetworkMetrics {
  double max_height = 0, min_height = 0, mean_height = 0;  ///< over non-hidden vertices
  double rise = 0;                                         ///< max height minus the lowest support
  double span = 0;  ///< the larger side of the xy bounding box
  double total_load = 0, total_reaction = 0;
  double horizontal_thrust = 0;            ///< sum over supports of |H_s|
  double max_horizontal_reaction = 0;      ///< max over supports of |H_s|
  double max_loop_thrust = 0;              ///< max over support loops of their thrust
  std::vector<SupportLoop> support_loops;  ///< ordered by smallest vertex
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
/// The support loops of a network whose reaction_vectors are set (complete_equilibrium).
std::vector<SupportLoop> support_loops(const ThrustNetwork& net);

}  // namespace vaultgraph::geometry
