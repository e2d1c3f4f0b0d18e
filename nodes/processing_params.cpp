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

json qpStatsJson(const g::QpSolution& s, const std::string& gradientUnit) {
  return {
      {"method", s.method},
      {"active_set_iterations", s.active_set_iterations},
      {"interior_point_iterations", s.interior_point_iterations},
      {"admm_iterations", s.admm_iterations},
      {"dual_steps", s.dual_steps},
      {"factorizations", s.factorizations},
      {"kkt_residual", s.kkt_residual},
      {"max_violation", s.max_violation},
      // rows: star1_e(w) >= epsilon (kN/m) and the plane rows (|p|^2 - w)/2 = a x + b y + h
      {"units",
       {{"kkt_residual", gradientUnit}, {"max_violation", "kN/m (star1 rows), m^2 (plane rows)"}}}};
}

}  // namespace vaultgraph::nodes
