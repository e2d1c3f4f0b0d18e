// Shared params of the processing nodes (see processing_params.hpp).
#include "processing_params.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "geometry/core/number_text.hpp"
#include "geometry/equilibrium/height_solve.hpp"
#include "node_params.hpp"

namespace vaultgraph::nodes {

namespace g = geometry;
using nlohmann::json;

namespace {
std::string shortestText(double x) {
  std::ostringstream s;
  s << g::Shortest{x};
  return s.str();
}
}  // namespace

std::string checkFixedLoads(const json& v) {
  const char* help =
      "must be a number (every free vertex), a list (one per vertex), an expression, "
      "{\"per_power_cell_area\": c} or {\"pressure\": f or \"f(x,y)\", \"area\": \"primal\"}";
  const char* downward = "must be >= 0 (loads point down)";
  if (v.is_number()) return v.get<double>() >= 0 ? "" : downward;
  if (v.is_array())
    for (std::size_t i = 0; i < v.size(); ++i)
      if (v[i].is_number() && !(v[i].get<double>() >= 0))
        return "element " + std::to_string(i) + " = " + v[i].dump() + " " + downward;
  if (v.is_array() || v.is_string()) return checkNumberListOrExpression(v);
  if (!v.is_object() || v.empty()) return help;
  if (v.contains("per_power_cell_area")) {
    if (v.size() != 1 || !v["per_power_cell_area"].is_number()) return help;
    return v["per_power_cell_area"].get<double>() >= 0
               ? ""
               : std::string("per_power_cell_area ") + downward;
  }
  if (v.contains("pressure")) {
    for (auto it = v.begin(); it != v.end(); ++it)
      if (it.key() != "pressure" && it.key() != "area") return "unknown key '" + it.key() + "'";
    if (v.contains("area") && v["area"] != "primal") return "area must be \"primal\"";
    const json& f = v["pressure"];
    if (f.is_number() && !(f.get<double>() >= 0)) return std::string("pressure ") + downward;
    return f.is_number() || f.is_string() ? "" : "pressure must be a number or an expression";
  }
  return help;
}

g::VertexData<double> fixedLoads(const json& v, const g::PowerDiagram& d, const std::string& what) {
  const g::Triangulation& t = d.triangulation;
  const std::size_t n = t.points.size();
  if (v.is_number()) {
    g::VertexData<double> F(n, 0.0);
    for (std::size_t i = 0; i < n; ++i)
      if (!t.supported[i]) F[i] = v.get<double>();
    return F;
  }
  g::VertexData<double> F;
  if (v.is_array() || v.is_string())
    F = perVertexField(v, t.points, what);
  else if (v.contains("per_power_cell_area"))
    F = g::loads_per_cell_area(d, v["per_power_cell_area"].get<double>());
  else
    F = g::loads_pressure(d, perVertexField(v["pressure"], t.points, what + " pressure"));
  requireDownwardLoads(F, t.points, what);
  return F;
}

void requireDownwardLoads(const g::VertexData<double>& F, const g::VertexData<g::Point2>& points,
                          const std::string& what) {
  // round-off below zero is not a load pointing up: at most 1e-9 max |F|
  double largest = 0;
  for (double f : F)
    if (std::isfinite(f)) largest = std::max(largest, std::fabs(f));
  const double roundOff = -1e-9 * largest;
  for (std::size_t i = 0; i < F.size(); ++i)
    if (!(F[i] >= roundOff) || !std::isfinite(F[i]))
      throw std::runtime_error(what + " at vertex " + std::to_string(i) +
                               (i < points.size() ? " " + g::format_point(points[i]) : "") +
                               " is " + shortestText(F[i]) +
                               ": loads must be finite and >= 0 (they point down)");
}

json qpStatsJson(const g::QpSolution& s) {
  return {{"method", s.method},
          {"active_set_iterations", s.active_set_iterations},
          {"interior_point_iterations", s.interior_point_iterations},
          {"admm_iterations", s.admm_iterations},
          {"dual_steps", s.dual_steps},
          {"factorizations", s.factorizations},
          {"kkt_residual", s.kkt_residual},
          {"max_violation", s.max_violation}};
}

}  // namespace vaultgraph::nodes
