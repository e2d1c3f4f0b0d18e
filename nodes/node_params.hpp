// Shared unpacking of the thrust-network nodes' JSON params into geometry inputs (points,
// domains, per-vertex fields), and the structural checks that validation runs on them before
// any node computes. No geometry is computed here.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "geometry/core/types.hpp"
#include "geometry/input/point_set.hpp"
#include "geometry/io/mesh_read.hpp"

namespace vaultgraph::nodes {

// ---- checks (return "" when fine, else a message; used as ParamSpec::check) ----
std::string checkPointList(const nlohmann::json& v);  ///< [[x, y], ...]
/// number | [numbers] | "f(x,y)" (an expression must compile)
std::string checkNumberListOrExpression(const nlohmann::json& v);
/// a string that compiles as an expression in x, y
std::string checkExpression(const nlohmann::json& v);

// ---- unpacking (throw std::runtime_error naming the param) ----
std::vector<geometry::Point2> pointsFromJson(const nlohmann::json& v, const std::string& what);
/// An OBJ / OFF / PLY mesh file (by extension), read as an input file (regular, size-limited).
geometry::MeshData readMeshFile(const std::string& path);
/// Points from a CSV file with x, y columns (a header row naming x and y is optional).
std::vector<geometry::Point2> readPointsCsv(const std::string& path);
/// A per-vertex field from a number (constant), a list (one per vertex) or an expression in
/// x and y (muparser syntax). Errors name `what` and, for expressions, the position.
geometry::VertexData<double> perVertexField(const nlohmann::json& v,
                                            const geometry::VertexData<geometry::Point2>& points,
                                            const std::string& what);

}  // namespace vaultgraph::nodes
