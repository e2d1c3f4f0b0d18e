// Mesh input/output as strings (the engine writes files atomically itself):
// OBJ (stream_writers.hpp, doubles in shortest round-trip text), ASCII PLY with per-vertex
// weight / load / support and per-edge force density (hand-written: OpenMesh's PLY writer has
// no edge element). The SVG pictures are in svg_pictures.hpp, reading is in mesh_read.hpp.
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

/// The point set of a mesh: xy positions, its boundary loops (outer = largest area),
/// boundary supported at the mesh's z.
PointSet point_set_from_mesh(const MeshData& mesh);

}  // namespace vaultgraph::geometry
