// Mesh files written straight to a stream, for networks too big to hold as one string:
// Wavefront OBJ with doubles in shortest round-trip text, and binary little-endian PLY with
// every per-vertex and per-edge quantity (about a third of the ASCII PLY's size, and no
// number formatting at all). The string writers in mesh_io.hpp are the small-file forms.
#pragma once

#include <ostream>

#include "geometry/equilibrium/height_solve.hpp"
#include "geometry/triangulation/triangulation.hpp"

namespace vaultgraph::geometry {

/// OBJ: every vertex (hidden ones too, so indices match), `v x y z` with the shortest text
/// that reads back to the same double, then `f i j k` (1-based).
void write_obj(std::ostream& out, const VertexData<Point3>& vertices,
               const std::vector<Face>& faces);

/// Binary little-endian PLY 1.0 with the ASCII writer's elements: vertex (double x y z weight
/// load, uchar supported hidden), face (uchar count, int indices), edge (int vertex1 vertex2,
/// double force_density axial_force). `weights` may be empty (written as 0).
void write_ply_binary(std::ostream& out, const ThrustNetwork& net,
                      const VertexData<double>& weights);

/// The PLY header of those files; `format` is "ascii" or "binary_little_endian".
void write_ply_header(std::ostream& out, const ThrustNetwork& net, const char* format);
void write_ply_header(std::ostream& out, const Triangulation& t, const char* format);

/// A triangulation (no heights yet) as binary PLY, z = 0: vertex (double x y z weight, uchar
/// supported hidden), face (vertex_indices).
void write_ply_binary(std::ostream& out, const Triangulation& t);

}  // namespace vaultgraph::geometry
