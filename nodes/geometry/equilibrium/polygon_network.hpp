// Polygonal thrust networks with given force densities: what RhinoVAULT / COMPAS store (a
// form or thrust diagram: vertices, polygon faces, edges with q, supports, thickness, point
// loads), and their vertical equilibrium (thrust network analysis, Block & Ochsendorf 2007):
//
//   free vertex i:  sum_j q_ij (z_i - z_j) = F_i        (F_i >= 0 downward, docs/conventions.md)
//
// with self-weight computed the way compas_tna / RhinoVAULT do it:
//
//   A_u = sum over edges (u, v), over each loaded face f on either side of (u, v):
//         1/4 |(p_v - p_u) x (c_f - p_u)|,      c_f = centroid of f's vertices (3D)
//   F_u = rho t_u A_u - pz_u                      (pz: COMPAS point load, + up)
//
// iterated to a fixed point z = solve(F(z)) from a planar start (Anderson-accelerated,
// load_fixed_point.hpp).
#pragma once

#include <vector>

#include "geometry/equilibrium/height_solve.hpp"
#include "geometry/equilibrium/power_diagram.hpp"

namespace vaultgraph::geometry {

struct PolygonNetwork {
  VertexData<Point3> vertices;          ///< x, y and the stored z
  std::vector<std::vector<int>> faces;  ///< polygons (any orientation)
  std::vector<bool> face_loaded;        ///< per face: contributes self-weight
  EdgeData<Edge> edges;                 ///< i < j, sorted: the edges that carry force
  EdgeData<double> q;                   ///< force density per edge (>= 0 compression)
  VertexData<bool> supported;
  VertexData<double> thickness;    ///< t per vertex
  VertexData<Point3> point_loads;  ///< (px, py, pz), COMPAS convention (+z up)
};

/// Checks sizes, finiteness, edge indices; throws GeometryError naming the element.
void validate_polygon_network(const PolygonNetwork& net);

/// The compas_tna tributary areas A_u for heights z (formula above).
VertexData<double> compas_tributary_areas(const PolygonNetwork& net, const VertexData<double>& z);

struct PolygonSelfWeight {
  double density = 1.0;
  bool use_network_thickness = true;  ///< t per vertex from the network, else `thickness`
  double thickness = 1.0;
  int max_iterations = 200;
  double tolerance = 1e-12;  ///< stop when max |F(z_new) - F(z)| <= tolerance * max |F|
};

/// Heights for fixed loads F (#V, downward) with force densities q (#E); supports at their
/// stored z. Faces of the result are the loaded polygons fanned into triangles (the added
/// diagonals carry no force and are not edges; unloaded faces are openings).
ThrustNetwork solve_polygon_network(const PolygonNetwork& net, const EdgeData<double>& q,
                                    const VertexData<double>& F);

/// Heights for loads F(z) (constant_loads: fixed F), with the force densities scaled by the
/// lambda that meets `target` (load_fixed_point.hpp); supports at their stored z. The
/// network's force_densities are lambda q.
ThrustNetwork solve_polygon_loaded(const PolygonNetwork& net, const EdgeData<double>& q,
                                   const HeightLoads& loads, bool constant_loads,
                                   const HeightTarget& target, LoadFixedPointOptions options);
/// The loaded polygons fanned into triangles: the surface that loads act on.
std::vector<Face> loaded_triangles(const PolygonNetwork& net);

/// Self-weight fixed point (compas tributary areas), from z = 0 at free vertices.
ThrustNetwork solve_polygon_self_weight(const PolygonNetwork& net, const EdgeData<double>& q,
                                        const PolygonSelfWeight& options);
/// Same with a target rise / height (lambda on all q).
ThrustNetwork solve_polygon_self_weight(const PolygonNetwork& net, const EdgeData<double>& q,
                                        const PolygonSelfWeight& options,
                                        const HeightTarget& target);

/// The network as stored (its own z), with loads = rho t A - pz from the compas tributary
/// areas at that z, reactions and the equilibrium residual of the stored state.
ThrustNetwork polygon_network_state(const PolygonNetwork& net, const EdgeData<double>& q,
                                    double density);

/// A triangulated network (the power dual's triangulation, force densities r) as a polygonal
/// one, so that compas tributary loads apply to it: supports at their support_z, hidden
/// vertices fixed at 0, thickness t everywhere.
PolygonNetwork polygon_network_from(const PowerDiagram& d, const EdgeData<double>& r,
                                    double thickness);

/// The polygons fanned into triangles (for OBJ/PLY output).
std::vector<Face> fan_triangulate(const std::vector<std::vector<int>>& faces);

}  // namespace vaultgraph::geometry
