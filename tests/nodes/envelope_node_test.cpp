// The Envelope node through graphs (issue 15): Envelope(dome) -> PointSet (its domain) -> ...
// -> HeightSolve (its self-weight Loads). Truth: the total load is density x the volume of the
// spherical shell over the plan disk r <= R, in closed form here:
// V = 2 pi / 3 [R_e^3 - (R_e^2 - R^2)^(3/2) - R_i^3], R_e,i = R +- t/2.
#include <catch2/catch.hpp>
#include <cmath>
#include <vaultgraph/vaultgraph.hpp>

using namespace vaultgraph;
using nlohmann::json;

namespace {

std::string domeGraph(const std::string& envelopeParams, int cells) {
  const std::string n = std::to_string(cells);
  return R"({"vaultgraph": 1, "nodes": {
    "env": {"type": "Envelope", "params": )" +
         envelopeParams + R"(},
    "pts": {"type": "PointSet", "params": {"layout": "jittered_grid", "nx": )" +
         n + R"(, "ny": )" + n + R"(, "seed": 2},
            "inputs": {"domain": "env.domain"}},
    "w": {"type": "Weights", "params": {"mode": "stress_potential", "phi": "(x^2 + y^2)/2"},
          "inputs": {"points": "pts.points"}},
    "rt": {"type": "RegularTriangulate", "inputs": {"points": "pts.points", "weights": "w.weights"}},
    "dual": {"type": "PowerDual", "inputs": {"triangulation": "rt.triangulation"}},
    "fd": {"type": "ForceDensity", "inputs": {"dual": "dual.diagram"}},
    "hs": {"type": "HeightSolve", "inputs": {"densities": "fd.densities", "loads": "env.loads"}}},
    "outputs": {"vault": "hs.network", "envelope": "env.envelope", "loads": "env.loads",
                "domain": "env.domain"}})";
}

double shellVolumeOverPlan(double R, double t) {
  const double re = R + t / 2, ri = R - t / 2;
  return 2 * M_PI / 3 * (re * re * re - std::pow(re * re - R * R, 1.5) - ri * ri * ri);
}

double totalLoad(const json& vault) {
  double sum = 0;
  for (const json& f : vault["loads"])
    sum += f.get<double>();
  return sum;
}

}  // namespace

TEST_CASE("Envelope(dome) -> PointSet -> HeightSolve: the load is the shell's weight",
          "[envelope]") {
  const double R = 5, t = 0.5, density = 18;
  const double weight = density * shellVolumeOverPlan(R, t);
  double previous = 1;
  for (int cells : {17, 33}) {
    Graph g = loadString(domeGraph(R"({"kind": "dome", "radius": 5, "thickness": 0.5,
        "density": 18, "outline_spacing": )" +
                                       std::to_string(10.0 / cells) + "}",
                                   cells));
    const json vault = g.evaluate("vault")->toJson();
    const double error = std::abs(totalLoad(vault) / weight - 1);
    INFO(cells << " cells: total load " << totalLoad(vault) << " kN, shell " << weight
               << " kN, relative error " << error);
    // Lumping at the vertices (q_i A_i) misses part of the column near the rim, where
    // hi - lo has a square-root profile: the error is O(h) (measured 5.2 % and 2.3 % at
    // h = R / 8.5 and R / 16.5) and falls by about 2 per halving of h.
    const double h = 2 * R / cells;
    CHECK(error < 0.5 * h / R);
    CHECK(error < previous / 1.8);
    previous = error;
    // The domain is the springing circle of the middle surface, r = R.
    const json domain = g.evaluate("domain")->toJson();
    for (const json& p : domain["outer"])
      CHECK(std::hypot(p[0].get<double>(), p[1].get<double>()) == Approx(R));
    CHECK(g.evaluate("envelope")->toJson()["kind"] == "dome");
  }
}

TEST_CASE("Envelope: fill above the extrados, cache identity, located errors", "[envelope]") {
  // A fill to the level of the crown adds rho_f * (volume between the extrados and the level).
  const double R = 5, t = 0.5;
  Graph plain = loadString(domeGraph(R"({"radius": 5, "thickness": 0.5, "density": 0,
      "outline_spacing": 0.3})",
                                     33));
  CHECK(totalLoad(plain.evaluate("vault")->toJson()) == 0.0);
  Graph filled = loadString(domeGraph(R"({"radius": 5, "thickness": 0.5, "density": 0,
      "fill_density": 16, "fill_level": 5.25, "outline_spacing": 0.3})",
                                      33));
  // Cylinder r <= R up to the level minus the extrados sphere's cap over r <= R.
  const double re = R + t / 2, level = 5.25;
  const double under = 2 * M_PI / 3 * (re * re * re - std::pow(re * re - R * R, 1.5));
  const double fill = 16 * (M_PI * R * R * level - under);
  CHECK(totalLoad(filled.evaluate("vault")->toJson()) == Approx(fill).epsilon(0.02));
  // Different envelopes are different loads (the cache keys differ).
  CHECK(plain.evaluate("loads")->contentHash() != filled.evaluate("loads")->contentHash());
  // A rise above the radius: the error names the node and the param.
  Graph bad = loadString(domeGraph(R"({"radius": 5, "rise": 6})", 9), "bad.json");
  try {
    bad.evaluate("vault");
    FAIL("no error");
  } catch (const EvaluationError& e) {
    const Diagnostic& d = e.diagnostics().at(0);
    CHECK(d.node == "env");
    CHECK(d.pointer == "/nodes/env/params/rise");
    CHECK_THAT(d.message, Catch::Matchers::Contains("rise 6 exceeds the radius 5"));
    CHECK_THAT(d.format(), Catch::Matchers::StartsWith("bad.json:"));
  }
}
