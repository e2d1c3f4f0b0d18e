// The Loads node and HeightSolve's loads input, target rise and reactions through graphs
// (issue 13 §1-3). Truths computed here from the output JSON: plan and surface areas of the
// output faces, the load resultant and its moment, the rise, global equilibrium.
#include <catch2/catch.hpp>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <vaultgraph/vaultgraph.hpp>

#include "graph_errors.hpp"

using namespace vaultgraph;
using nlohmann::json;
using vaultgraph::test::failureOf;

namespace {

std::string exact(double x) {
  std::ostringstream s;
  s << std::setprecision(17) << x;
  return s.str();
}

/// A 6 m x 4 m jittered grid, Phi = k (x^2 + y^2)/2 (kN m), a Loads node with params L, HeightSolve
/// params H.
std::string graph(const std::string& loads, const std::string& hs = "{}", double k = 4) {
  return R"({"vaultgraph": 1, "nodes": {
    "pts": {"type": "PointSet", "params": {"layout": "jittered_grid", "nx": 13, "ny": 9, "seed": 4,
            "domain": {"rectangle": [0, 0, 6, 4]}}},
    "w": {"type": "Weights", "params": {"mode": "stress_potential", "phi": ")" +
         exact(k) + R"(*(x^2 + y^2)/2"}, "inputs": {"points": "pts.points"}},
    "rt": {"type": "RegularTriangulate", "inputs": {"points": "pts.points", "weights": "w.weights"}},
    "dual": {"type": "PowerDual", "inputs": {"triangulation": "rt.triangulation"}},
    "fd": {"type": "ForceDensity", "inputs": {"dual": "dual.diagram"}},
    "ld": {"type": "Loads", "params": )" +
         loads + R"(},
    "hs": {"type": "HeightSolve", "params": )" +
         hs + R"(, "inputs": {"densities": "fd.densities", "loads": "ld.loads"}}},
    "outputs": {"vault": "hs.network", "loads": "ld.loads"}})";
}

/// HeightSolve metric `name` of the graph's "vault" output.
double metric(Graph& g, const std::string& name) {
  return builtinRegistry()
      .find("HeightSolve")
      ->findMetric("network", name)
      ->extract(*g.evaluate("vault"));
}

struct Totals {
  double load = 0, plan = 0, surface = 0, rise = 0;
  double mx = 0, my = 0;  // sum F_i x_i, sum F_i y_i
};
Totals totals(const json& net) {
  Totals t;
  const json& v = net["vertices"];
  for (const json& f : net["faces"]) {
    double p[3][3];
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c)
        p[k][c] = v[f[k].get<int>()][c].get<double>();
    const double a[3] = {p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]};
    const double b[3] = {p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
    const double cx = a[1] * b[2] - a[2] * b[1], cy = a[2] * b[0] - a[0] * b[2],
                 cz = a[0] * b[1] - a[1] * b[0];
    t.plan += 0.5 * std::fabs(cz);
    t.surface += 0.5 * std::sqrt(cx * cx + cy * cy + cz * cz);
  }
  double zmax = -1e300, zsupport = 1e300;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double F = net["loads"][i].get<double>();
    t.load += F;
    t.mx += F * v[i][0].get<double>();
    t.my += F * v[i][1].get<double>();
    zmax = std::max(zmax, v[i][2].get<double>());
    if (net["supported"][i].get<bool>()) zsupport = std::min(zsupport, v[i][2].get<double>());
  }
  t.rise = zmax - zsupport;
  return t;
}

}  // namespace

TEST_CASE("Loads: plan pressure totals q times the plan area; units in the outputs",
          "[nodes][loads]") {
  Graph g = loadString(graph(R"({"thickness": 0, "plan_pressure": 3.5})"));
  const json net = g.evaluate("vault")->toJson();
  const Totals t = totals(net);
  REQUIRE(t.plan == Approx(24.0).epsilon(1e-12));
  REQUIRE(t.load == Approx(3.5 * 24.0).epsilon(1e-12));
  CHECK(net["units"]["length"] == "m");
  CHECK(net["units"]["force"] == "kN");
  CHECK(net["units"]["force_density"] == "kN/m");
  const json loads = g.evaluate("loads")->toJson();
  CHECK(loads["units"]["pressure"] == "kN/m^2");
  CHECK(loads["units"]["density"] == "kN/m^3");
  CHECK(loads["cases"][0]["plan_pressure"] == 3.5);
}

TEST_CASE("Loads: the default is the self-weight of 0.1 m at 20 kN/m^3 on the 3D surface",
          "[nodes][loads]") {
  Graph g = loadString(graph("{}"));
  const json net = g.evaluate("vault")->toJson();
  const Totals t = totals(net);
  INFO("surface " << t.surface << " plan " << t.plan << " rise " << t.rise << " iterations "
                  << net["iterations"]);
  REQUIRE(t.surface > 1.01 * t.plan);  // curved: the 3D area counts
  // loads are 2 kN/m^2 of the surface the network stands on (fixed point to 1e-10)
  REQUIRE(t.load == Approx(2.0 * t.surface).epsilon(1e-8));
  REQUIRE(net["iterations"].get<int>() <= 20);
  // a plausible vault: rise / span in [1/10, 1/2]
  REQUIRE(t.rise / 6.0 > 0.1);
  REQUIRE(t.rise / 6.0 < 0.5);
}

TEST_CASE("Loads: point loads keep their resultant and moment; cases combine with factors",
          "[nodes][loads]") {
  Graph g = loadString(graph(
      R"({"thickness": 0, "point_loads": [{"at": [2.3, 1.7], "force": 10}, {"vertex": 40, "force": 4}]})"));
  json net = g.evaluate("vault")->toJson();
  Totals t = totals(net);
  const double x40 = net["vertices"][40][0], y40 = net["vertices"][40][1];
  REQUIRE(t.load == Approx(14.0).epsilon(1e-14));
  REQUIRE(t.mx == Approx(10 * 2.3 + 4 * x40).epsilon(1e-12));
  REQUIRE(t.my == Approx(10 * 1.7 + 4 * y40).epsilon(1e-12));
  // combination 1.35 (plan 2 kN/m^2) + 1.5 (point 10 kN): totals add with their factors
  const std::string combo = R"({"vaultgraph": 1, "nodes": {
    "pts": {"type": "PointSet", "params": {"layout": "jittered_grid", "nx": 13, "ny": 9, "seed": 4,
            "domain": {"rectangle": [0, 0, 6, 4]}}},
    "w": {"type": "Weights", "params": {"mode": "stress_potential", "phi": "4*(x^2 + y^2)/2"},
          "inputs": {"points": "pts.points"}},
    "rt": {"type": "RegularTriangulate", "inputs": {"points": "pts.points", "weights": "w.weights"}},
    "dual": {"type": "PowerDual", "inputs": {"triangulation": "rt.triangulation"}},
    "fd": {"type": "ForceDensity", "inputs": {"dual": "dual.diagram"}},
    "live": {"type": "Loads", "params": {"thickness": 0, "factor": 1.5,
             "point_loads": [{"at": [3, 2], "force": 10}]}},
    "dead": {"type": "Loads", "params": {"thickness": 0, "plan_pressure": 2, "factor": 1.35},
             "inputs": {"add": "live.loads"}},
    "hs": {"type": "HeightSolve", "inputs": {"densities": "fd.densities", "loads": "dead.loads"}}},
    "outputs": {"vault": "hs.network"}})";
  Graph c = loadString(combo);
  t = totals(c.evaluate("vault")->toJson());
  REQUIRE(t.load == Approx(1.35 * 2 * 24 + 1.5 * 10).epsilon(1e-12));
  CHECK_THAT(failureOf(graph(R"({"point_loads": [{"at": [7, 1], "force": 1}]})")),
             Catch::Matchers::Contains("hs:") && Catch::Matchers::Contains("outside the plan"));
}

TEST_CASE("Loads: fill up to a level weighs rho_f times the volume between surface and level",
          "[nodes][loads]") {
  Graph g = loadString(graph(R"({"thickness": 0, "fill_density": 16, "fill_level": 5})", "{}", 40));
  const json net = g.evaluate("vault")->toJson();
  const Totals t = totals(net);
  // the level is above the vault: fill = rho_f (5 A - integral of z) with the network's volume
  double zmax = 0;
  for (const json& v : net["vertices"])
    zmax = std::max(zmax, v[2].get<double>());
  REQUIRE(zmax < 5);
  const double volume = metric(g, "volume");
  REQUIRE(t.load == Approx(16 * (5 * 24 - volume)).epsilon(1e-9));
}

TEST_CASE("Loads: per_power_cell_area mode is the paper's load (the old loads param)",
          "[nodes][loads]") {
  Graph a = loadString(graph(R"({"mode": "per_power_cell_area", "per_power_cell_area": 2})"));
  std::string text = graph("{}", R"({"loads": {"per_power_cell_area": 2}})");
  text.replace(text.find(", \"loads\": \"ld.loads\""),
               std::string(", \"loads\": \"ld.loads\"").size(), "");
  Graph b = loadString(text);
  REQUIRE(a.evaluate("vault")->toJson()["vertices"] == b.evaluate("vault")->toJson()["vertices"]);
}

TEST_CASE("HeightSolve target_rise: the rise exactly, lambda and the scaled force diagram",
          "[nodes][loads][target]") {
  for (const char* loads : {R"({"thickness": 0, "plan_pressure": 2})", "{}"}) {
    INFO(loads);
    Graph g = loadString(graph(loads, R"({"target_rise": 1.2})"));
    const json net = g.evaluate("vault")->toJson();
    REQUIRE(std::fabs(totals(net).rise - 1.2) <= 1.2e-9);
    const double lambda = net["lambda"];
    REQUIRE(metric(g, "lambda") == lambda);
    REQUIRE(lambda > 0);
    REQUIRE(net["scaled_weights"].size() == net["vertices"].size());
    // the plain solve with Phi scaled by lambda (weights of 4 lambda (x^2 + y^2)/2) is the
    // same vault
    Graph plain = loadString(graph(loads, "{}", 4 * lambda));
    const json p = plain.evaluate("vault")->toJson();
    double dz = 0;
    for (std::size_t i = 0; i < p["vertices"].size(); ++i)
      dz = std::max(
          dz, std::fabs(p["vertices"][i][2].get<double>() - net["vertices"][i][2].get<double>()));
    REQUIRE(dz < 1e-7);
  }
  CHECK_THAT(failureOf(graph("{}", R"({"target_z": {"z": 1.0, "vertex": 0}})")),
             Catch::Matchers::Contains("hs:") && Catch::Matchers::Contains("is a support"));
  Graph g = loadString(graph("{}", R"({"target_z": {"z": 0.9, "at": [3, 2]}})"));
  const json net = g.evaluate("vault")->toJson();
  double best = 1e300, z = 0;
  for (const json& v : net["vertices"]) {
    const double d = std::hypot(v[0].get<double>() - 3, v[1].get<double>() - 2);
    if (d < best) best = d, z = v[2].get<double>();
  }
  REQUIRE(z == Approx(0.9).epsilon(1e-9));
}

TEST_CASE("HeightSolve: reactions in the network JSON close global equilibrium",
          "[nodes][loads][reactions]") {
  Graph g = loadString(graph(R"({"thickness": 0, "plan_pressure": 2})"));
  const json net = g.evaluate("vault")->toJson();
  double sx = 0, sy = 0, sz = 0, hmax = 0;
  for (const json& R : net["reaction_vectors"]) {
    sx += R[0].get<double>(), sy += R[1].get<double>(), sz += R[2].get<double>();
    hmax = std::max(hmax, std::hypot(R[0].get<double>(), R[1].get<double>()));
  }
  const double load = totals(net).load, H = metric(g, "horizontal_thrust");
  REQUIRE(sz == Approx(load).epsilon(1e-12));
  REQUIRE(std::fabs(sx) < 1e-12 * H);
  REQUIRE(std::fabs(sy) < 1e-12 * H);
  REQUIRE(metric(g, "max_horizontal_reaction") == Approx(hmax).epsilon(1e-14));
  REQUIRE(net["support_loops"].size() == 1);
  REQUIRE(net["support_loops"][0]["thrust"].get<double>() == Approx(H).epsilon(1e-12));
}
