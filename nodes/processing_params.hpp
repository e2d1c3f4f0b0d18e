// Shared params of the processing nodes (CIMCSmooth, ODTRemesh, FitWeights, HeightSolve): the
// rule that loads point down, and JSON forms of the processing logs. Unpacking only: no
// geometry is computed here.
#pragma once

#include <nlohmann/json.hpp>

#include "geometry/equilibrium/power_diagram.hpp"
#include "geometry/optimization/qp_solver.hpp"

namespace vaultgraph::nodes {

/// Throws std::runtime_error naming `what`, the vertex and its position unless every F_i is
/// finite and >= 0 (up to round-off: -1e-9 max |F|): one rule for every load form (negative
/// loads would hang the vault below its supports). `points` may be empty (no positions).
void requireDownwardLoads(const geometry::VertexData<double>& F,
                          const geometry::VertexData<geometry::Point2>& points,
                          const std::string& what);
/// Solver statistics of a QP solve, with their units: `gradientUnit` is the unit of the
/// objective's gradient (the KKT residual |P x + q + A^T y|_inf).
nlohmann::json qpStatsJson(const geometry::QpSolution& s, const std::string& gradientUnit);

}  // namespace vaultgraph::nodes
