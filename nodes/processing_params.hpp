// Shared params of the processing nodes (CIMCSmooth, ODTRemesh, FitWeights): fixed vertical
// loads in the forms HeightSolve accepts (number, list, per_power_cell_area, pressure), and
// JSON forms of the processing logs. Unpacking only: no geometry is computed here.
#pragma once

#include <nlohmann/json.hpp>

#include "geometry/equilibrium/power_diagram.hpp"
#include "geometry/optimization/qp_solver.hpp"

namespace vaultgraph::nodes {

/// "" or a message: number >= 0 | [per vertex] | "f(x,y)" | {"per_power_cell_area": c} |
/// {"pressure": f or "f(x,y)", "area": "primal"}.
std::string checkFixedLoads(const nlohmann::json& v);
/// The loads F (#V) of the diagram's triangulation for such a param: evaluated once on the
/// input and then held fixed by the processing node. Throws std::runtime_error naming `what`.
geometry::VertexData<double> fixedLoads(const nlohmann::json& v, const geometry::PowerDiagram& d,
                                        const std::string& what);
/// Throws std::runtime_error naming `what`, the vertex and its position unless every F_i is
/// finite and >= 0 (up to round-off: -1e-9 max |F|): one rule for every load form (negative
/// loads would hang the vault below its supports). `points` may be empty (no positions).
void requireDownwardLoads(const geometry::VertexData<double>& F,
                          const geometry::VertexData<geometry::Point2>& points,
                          const std::string& what);
/// Solver statistics of a QP solve.
nlohmann::json qpStatsJson(const geometry::QpSolution& s);

}  // namespace vaultgraph::nodes
