// Mesh input/output as strings (the engine writes files atomically itself):
// OBJ (stream_writers.hpp, doubles in shortest round-trip text), ASCII PLY with per-vertex
// weight / load / support and per-edge force density (hand-written: OpenMesh's PLY writer has
// no edge element), an SVG drawing in the spirit of the paper's figures (primal triangulation,
// power diagram, edge width ~ force density, force-density histogram). Reading is in
// mesh_read.hpp.
#pragma once

#include <string>

#include "geometry/equilibrium/height_solve.hpp"
#include "geometry/equilibrium/power_diagram.hpp"
#include "geometry/input/point_set.hpp"
#include "geometry/io/mesh_read.hpp"

namespace vaultgraph::geometry {

/// Wavefront OBJ of 3D vertices and faces (every vertex written, hidden ones too, so indices
/// match the triangulation; shortest round-trip doubles).
std::string write_obj(const VertexData<Point3>& vertices, const std::vector<Face>& faces);
std::string write_obj(const ThrustNetwork& net);

/// ASCII PLY: vertex (x y z weight load supported hidden), face (vertex_indices), edge
/// (vertex1 vertex2 force_density axial_force). `weights` may be empty (written as 0).
std::string write_ply(const ThrustNetwork& net, const VertexData<double>& weights);

/// A triangulation (no heights yet) as OBJ / ASCII PLY, z = 0: PLY vertex (x y z weight
/// supported hidden), face (vertex_indices).
std::string write_obj(const Triangulation& t);
std::string write_ply(const Triangulation& t);

struct SvgOptions {
  double width_px = 800;         ///< drawing width; height follows the aspect ratio
  bool power_diagram = true;     ///< draw the dual edges (red)
  bool histogram = true;         ///< force-density histogram below the drawing
  double max_edge_width_px = 4;  ///< width of the edge with the largest |r_e|
  /// horizontal support reactions (#V, kN; empty: none drawn), as dark green arrows that end
  /// at the support and point the way the support pushes the network; the longest is 10 % of
  /// the drawing's span, zero ones are not drawn
  VertexData<Point2> reactions;
};
/// Primal edges in blue with width proportional to |r_e| (tension edges dashed orange),
/// dual edges in red, hidden vertices as green circles, supported vertices as black dots.
std::string write_svg(const PowerDiagram& d, const EdgeData<double>& r,
                      const SvgOptions& options = {});

/// The point set of a mesh: xy positions, its boundary loops (outer = largest area),
/// boundary supported at the mesh's z.
PointSet point_set_from_mesh(const MeshData& mesh);

}  // namespace vaultgraph::geometry
