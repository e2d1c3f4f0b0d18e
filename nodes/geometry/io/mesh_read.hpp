// Reading meshes from OBJ, OFF and PLY (ASCII, binary little and big endian) exactly: double
// coordinates as written, every polygon fan-triangulated, and anything the mesh cannot be taken
// whole with (a non-finite coordinate, an index out of range, a count the file does not hold,
// an edge shared by more than two faces) an error naming the line, instead of a vertex or face
// dropped with a warning. Memory stays proportional to the file: declared counts are only
// believed as far as the bytes that follow can hold them.
#pragma once

#include <string>
#include <vector>

#include "geometry/core/types.hpp"

namespace vaultgraph::geometry {

/// A mesh read from a file: 3D vertices (z is kept, e.g. as support heights) and triangles
/// (polygons fan-triangulated from their first corner), oriented CCW in xy by majority.
struct MeshData {
  VertexData<Point3> vertices;
  std::vector<Face> faces;
};

/// Reads OFF / OBJ / PLY (by extension, case-insensitive). Throws GeometryError, naming the
/// file and the line (or, in binary PLY, the element), when the file cannot be read, is
/// malformed, has no faces or a non-manifold edge.
MeshData read_mesh(const std::string& path);

/// Same from text; `ext` is ".off", ".obj" or ".ply"; `name` starts every error message.
MeshData read_mesh_text(const std::string& text, const std::string& ext,
                        const std::string& name = "mesh text");

}  // namespace vaultgraph::geometry
