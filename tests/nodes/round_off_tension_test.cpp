// Tension by round-off (issue 13 §4): a grid layout with an unsupported hole has edges whose
// exact force density is 0 and whose computed one is about -1e-15; the summary, the `negative`
// metric and the drawings count them as zero (|r| <= 1e-12 max|r|, docs/conventions.md). A
// genuinely negative edge still counts: tests/geometry/test_hodge_star.cpp.
#include <catch2/catch.hpp>
#include <cmath>
#include <vaultgraph/vaultgraph.hpp>

using namespace vaultgraph;
using nlohmann::json;

namespace {

/// The hole of graphs/vault_with_hole.json (a 16-gon of radius 0.35, unsupported) in a
/// 21 x 21 grid on [-1, 1]^2, zero weights, up to ForceDensity.
std::string holeGrid() {
  json hole = json::array();
  for (int k = 0; k < 16; ++k) {
    const double a = -2 * 3.14159265358979323846 * k / 16;
    hole.push_back({0.35 * std::cos(a), 0.35 * std::sin(a)});
  }
  json g = json::parse(R"({"vaultgraph": 1, "nodes": {
    "pts": {"type": "PointSet", "params": {"layout": "grid", "nx": 21, "ny": 21,
            "supported": {"unsupported": [{"loop": 1}]}}},
    "rt": {"type": "RegularTriangulate", "inputs": {"points": "pts.points", "weights": "w.weights"}},
    "dual": {"type": "PowerDual", "inputs": {"triangulation": "rt.triangulation"}},
    "fd": {"type": "ForceDensity", "inputs": {"dual": "dual.diagram"}}},
    "outputs": {"densities": "fd.densities", "summary": "fd.summary"}})");
  g["nodes"]["pts"]["params"]["domain"] = {{"outer", {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}},
                                           {"holes", {hole}}};
  g["nodes"]["w"] = {{"type", "Weights"},
                     {"params", {{"mode", "constant"}, {"value", 0}}},
                     {"inputs", {{"points", "pts.points"}}}};
  return g.dump();
}

int rawNegatives(const json& densities) {
  int n = 0;
  for (double r : densities["force_densities"])
    n += r < 0;
  return n;
}

}  // namespace

TEST_CASE("tension by round-off: a grid with a hole reports no negative edge (issue 13 §4)",
          "[nodes][tension]") {
  Graph g = Graph::fromString(holeGrid(), builtinRegistry(), "hole_grid.json");
  const json d = g.evaluate("densities")->toJson();
  const json summary = g.evaluate("summary")->toJson();
  // the set-up of the issue: computed values below zero by round-off only
  REQUIRE(rawNegatives(d) > 0);
  REQUIRE(summary["min"].get<double>() < 0);
  REQUIRE(summary["min"].get<double>() > -1e-12 * summary["max"].get<double>());
  CHECK(summary["negative"] == 0);
  CHECK(d["summary"]["negative"] == 0);
  const ValuePtr densities = g.evaluate("densities");
  CHECK(builtinRegistry()
            .find("ForceDensity")
            ->findMetric("densities", "negative")
            ->extract(*densities) == 0);
  // and no edge of the force-diagram picture is drawn as tension
  for (const ValueExport& e : densities->exports())
    if (e.extension == "svg") CHECK(e.bytes().find("stroke-dasharray") == std::string::npos);
}
