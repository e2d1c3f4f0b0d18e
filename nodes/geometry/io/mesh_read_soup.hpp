// The polygon soup the mesh readers fill (vertices, polygons, where each polygon was read) and
// its checks and fan triangulation into MeshData; internal to mesh_read*.cpp.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "geometry/io/mesh_read.hpp"

namespace vaultgraph::geometry::mesh_read {

struct PolygonSoup {
  std::string name;         ///< the file name, first word of every error
  bool lines_known = true;  ///< origin is a 1-based line; else a 0-based element index
  VertexData<Point3> vertices;
  std::vector<int> corners;        ///< the polygons' corners, one after another
  std::vector<int> polygon_start;  ///< where polygon k starts in corners (size = polygons + 1)
  std::vector<int> origin;         ///< per polygon: its line (or index in the face element)

  PolygonSoup() { polygon_start.push_back(0); }
  void add_polygon(const std::vector<int>& polygon, int where);
  /// "NAME:LINE" or "NAME: face K" for polygon k.
  std::string where(int polygon) const;
  /// "line LINE" or "face K" for polygon k.
  std::string label(int polygon) const;
};

/// "NAME:LINE: message" as a GeometryError.
[[noreturn]] void fail_at(const std::string& name, int line, const std::string& message);

/// The number in `token`, a finite double written in full (no trailing characters).
bool parse_double(std::string_view token, double& out);
/// The integer in `token`, written in full.
bool parse_integer(std::string_view token, long long& out);

/// Checks indices, repeated corners and edges used by more than two faces (or twice in the
/// same direction), then fan-triangulates and orients CCW in xy by majority.
MeshData triangulate(const PolygonSoup& soup);

MeshData read_ply(std::string_view text, const std::string& name);

}  // namespace vaultgraph::geometry::mesh_read
