// Shared params of the processing nodes (see processing_params.hpp).
#include "processing_params.hpp"

#include <stdexcept>

#include "geometry/equilibrium/height_solve.hpp"
#include "node_params.hpp"

namespace vaultgraph::nodes {

namespace g = geometry;
using nlohmann::json;

std::string checkFixedLoads(const json& v) {
  const char* help =
      "must be a number (every free vertex), a list (one per vertex), an expression, "
      "{\"per_power_cell_area\": c} or {\"pressure\": f or \"f(x,y)\", \"area\": \"primal\"}";
  if (v.is_number()) return v.get<double>() >= 0 ? "" : "must be >= 0 (loads point down)";
  if (v.is_array() || v.is_string()) return checkNumberListOrExpression(v);
  if (!v.is_object() || v.empty()) return help;
  if (v.contains("per_power_cell_area"))
    return v.size() == 1 && v["per_power_cell_area"].is_number() ? "" : help;
  if (v.contains("pressure")) {
    for (auto it = v.begin(); it != v.end(); ++it)
      if (it.key() != "pressure" && it.key() != "area") return "unknown key '" + it.key() + "'";
    if (v.contains("area") && v["area"] != "primal") return "area must be \"primal\"";
    const json& f = v["pressure"];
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
  if (v.is_array() || v.is_string()) return perVertexField(v, t.points, what);
  if (v.contains("per_power_cell_area"))
    return g::loads_per_cell_area(d, v["per_power_cell_area"].get<double>());
  return g::loads_pressure(d, perVertexField(v["pressure"], t.points, what + " pressure"));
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
