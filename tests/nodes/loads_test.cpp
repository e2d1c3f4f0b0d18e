// The Loads node and HeightSolve's loads input, target rise and reactions through graphs
// (issue 13 §1-3). Truths computed here from the output JSON: plan and surface areas of the
// output faces, the load resultant and its moment, the rise, global equilibrium.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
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
  return test::pipelineGraph(
      R"({"layout": "jittered_grid", "nx": 13, "ny": 9, "seed": 4,
          "domain": {"rectangle": [0, 0, 6, 4]}})",
      R"({"mode": "stress_potential", "phi": ")" + exact(k) + R"(*(x^2 + y^2)/2"})", loads, hs,
      R"({"vault": "hs.network", "loads": "ld.loads"})");
}

/// The diagnostic of evaluating the graph's "vault", required to be at HeightSolve's `param`.
Diagnostic hsParamFailure(const std::string& text, const std::string& param) {
  Graph g = loadString(text, "bad.json");
  try {
    g.evaluate("vault");
  } catch (const EvaluationError& e) {
    const Diagnostic& d = e.diagnostics().at(0);
    CHECK(d.node == "hs");
    CHECK(d.pointer == "/nodes/hs/params/" + param);
    return d;
  }
  FAIL("no error at " << param);
  return {};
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

TEST_CASE("Loads: plan pressure totals q times the plan area, units in the outputs",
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

TEST_CASE("Loads: point loads keep their resultant and moment, cases combine with factors",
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

TEST_CASE("HeightSolve: the removed loads param is a located error naming the Loads node",
          "[nodes][loads][migration]") {
  struct Old {
    const char* loads;  // the old HeightSolve param
    const char* node;   // the Loads params the error must name
  };
  for (const Old& o :
       {Old{R"({"per_power_cell_area": 2})",
            R"({"mode":"per_power_cell_area","per_power_cell_area":2})"},
        Old{"0.5", R"({"mode":"per_vertex","per_vertex":0.5})"},
        Old{R"("1 + x")", R"({"mode":"per_vertex","per_vertex":"1 + x"})"},
        Old{R"({"pressure": 1.5, "area": "primal"})", R"({"plan_pressure":1.5,"thickness":0})"},
        Old{R"({"self_weight": {"thickness": 0.2, "density": 18}})",
            R"({"density":18,"thickness":0.2})"},
        Old{R"({"self_weight": {"density": 1}, "tributary": "compas"})",
            R"({"density":1,"thickness":"network","tributary":"compas"})"}}) {
    INFO(o.loads);
    std::string text = graph("{}", std::string(R"({"loads": )") + o.loads + "}");
    try {
      loadString(text, "old.json");
      FAIL("the old param was accepted");
    } catch (const GraphError& e) {
      const Diagnostic& d = e.diagnostics().at(0);
      CHECK(d.node == "hs");
      CHECK(d.pointer == "/nodes/hs/params/loads");
      CHECK(d.at.line == 9);
      CHECK_THAT(d.message, Catch::Contains("param 'loads' was removed") &&
                                Catch::Contains(std::string("\"ld\": {\"type\": \"Loads\", "
                                                            "\"params\": ") +
                                                o.node + "}") &&
                                Catch::Contains("\"inputs\": {\"loads\": \"ld.loads\"}"));
    }
  }
  // what the hint says to write is the old load: per power-cell area c gives F_i = c A_i
  // (A_i the power-cell areas the network reports) at free vertices
  Graph g = loadString(graph(R"({"mode":"per_power_cell_area","per_power_cell_area":2})"));
  const json net = g.evaluate("vault")->toJson();
  for (std::size_t i = 0; i < net["loads"].size(); ++i) {
    const double c = net["supported"][i].get<bool>() ? 0.0 : 2.0;
    CHECK(net["loads"][i].get<double>() ==
          Approx(c * net["power_cell_areas"][i].get<double>()).epsilon(1e-14));
  }
}

TEST_CASE(
    "HeightSolve max_iterations / tolerance: applied to height-dependent loads, an error "
    "naming the param with loads that take one solve",
    "[nodes][loads][iterations]") {
  const std::string pressure = R"({"thickness": 0, "plan_pressure": 3.5})";
  // fixed loads, with and without a target (its lambda is in closed form): nothing iterates
  for (const std::string hs : {R"({"max_iterations": 5})", R"({"tolerance": 1e-6})",
                               R"({"target_rise": 1, "max_iterations": 5})"}) {
    INFO(hs);
    const std::string param =
        hs.find("tolerance") != std::string::npos ? "tolerance" : "max_iterations";
    const Diagnostic d = hsParamFailure(graph(pressure, hs), param);
    CHECK(d.at.line == 9);
    CHECK_THAT(d.message, Catch::Contains(param + " is used only with loads that depend on the "
                                                  "heights") &&
                              Catch::Contains("so it would be ignored"));
  }
  // per-vertex loads from a NumberList (ODTRemesh's step (e)) take one solve too
  {
    std::string text = graph(pressure, R"({"max_iterations": 5})");
    const std::string link = R"("loads": "ld.loads"}})";
    text.replace(text.find(link), link.size(), R"("loads": "fl.values"}})");
    text.replace(text.find(R"("hs": {)"), 0,
                 R"("fl": {"type": "NumberList", "params": {"values": [1, 2]}}, )");
    Graph g = loadString(text, "list.json");
    CHECK_THROWS_WITH(g.evaluate("vault"),
                      Catch::Contains("per-vertex input loads (a NumberList) do not"));
  }
  // without either param the fixed loads solve as before
  CHECK(failureOf(graph(pressure)) == "no error");
  // self-weight iterates: the params are applied (one iteration cannot converge; 20 do)
  CHECK_THAT(failureOf(graph("{}", R"({"max_iterations": 1})")),
             Catch::Contains("did not converge in 1 iterations"));
  Graph g = loadString(graph("{}", R"({"max_iterations": 20, "tolerance": 1e-12})"));
  const json net = g.evaluate("vault")->toJson();
  CHECK(net["iterations"].get<int>() > 1);
  CHECK(net["iterations"].get<int>() <= 20);
  // the tolerance is met: the loads of the answer are the loads at its heights to 1e-12 (the
  // default's own answer is that fixed point to 1e-10)
  Graph g10 = loadString(graph("{}"));
  const json net10 = g10.evaluate("vault")->toJson();
  double largest = 0, change = 0;
  for (std::size_t i = 0; i < net["loads"].size(); ++i) {
    largest = std::max(largest, std::fabs(net["loads"][i].get<double>()));
    change = std::max(change,
                      std::fabs(net["loads"][i].get<double>() - net10["loads"][i].get<double>()));
  }
  CHECK(change <= 1e-9 * largest);
}

TEST_CASE("HeightSolve without a loads input takes the Loads node's default self-weight",
          "[nodes][loads]") {
  std::string text = graph("{}");
  text.replace(text.find(", \"loads\": \"ld.loads\""),
               std::string(", \"loads\": \"ld.loads\"").size(), "");
  Graph bare = loadString(text);
  const json net = bare.evaluate("vault")->toJson();
  // 0.1 m at 20 kN/m^3 over the 3D surface (areas from the output faces)
  REQUIRE(totals(net).load == Approx(0.1 * 20 * totals(net).surface).epsilon(1e-9));
  Graph linked = loadString(graph("{}"));
  CHECK(linked.evaluate("vault")->toJson()["vertices"] == net["vertices"]);
}

TEST_CASE("Loads per_vertex: a number loads the free vertices, a list or an expression every one",
          "[nodes][loads]") {
  Graph g = loadString(graph(R"({"mode": "per_vertex", "per_vertex": 0.25})"));
  json net = g.evaluate("vault")->toJson();
  int free = 0;
  for (std::size_t i = 0; i < net["loads"].size(); ++i) {
    const bool s = net["supported"][i].get<bool>();
    free += !s;
    CHECK(net["loads"][i].get<double>() == (s ? 0.0 : 0.25));
  }
  REQUIRE(free > 50);
  g.setParam("ld.per_vertex", "1 + x");
  net = g.evaluate("vault")->toJson();
  for (std::size_t i = 0; i < net["loads"].size(); ++i)
    CHECK(net["loads"][i].get<double>() ==
          Approx(1 + net["vertices"][i][0].get<double>()).epsilon(1e-15));
  CHECK_THAT(failureOf(graph(R"({"mode": "per_vertex", "per_vertex": [1, 2]})")),
             Catch::Contains("hs:") && Catch::Contains("2 values for 117 vertices"));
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
    // Phi = 4 (x^2 + y^2)/2 scaled by lambda: w' = |p|^2 - 2 lambda Phi = (1 - 4 lambda)|p|^2
    for (std::size_t i = 0; i < net["vertices"].size(); ++i) {
      const double x = net["vertices"][i][0], y = net["vertices"][i][1];
      REQUIRE(net["scaled_weights"][i].get<double>() ==
              Approx((1 - 4 * lambda) * (x * x + y * y)).epsilon(1e-12).margin(1e-12));
    }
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
  // unreachable targets are errors located at the param that gives them
  struct Unreachable {
    const char* params;
    const char* param;
    const char* message;
  };
  for (const Unreachable& u :
       {Unreachable{R"({"target_z": {"z": 1.0, "vertex": 0}})", "target_z", "is a support"},
        Unreachable{R"({"target_z": {"z": -1.0, "at": [3, 2]}})", "target_z", "is unreachable"},
        Unreachable{R"({"target_rise": 1, "target_z": {"z": 1.0, "at": [3, 2]}})", "target_z",
                    "not both"}}) {
    INFO(u.params);
    CHECK_THAT(hsParamFailure(graph("{}", u.params), u.param).message,
               Catch::Matchers::Contains(u.message));
  }
  // no free load: the rise cannot be reached by any scale
  CHECK_THAT(
      failureOf(graph(R"({"thickness": 0})", R"({"target_rise": 1})")),
      Catch::Matchers::Contains("target_rise 1 is unreachable: no free vertex carries load"));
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

namespace {
const std::string kSource = VAULTGRAPH_SOURCE_DIR;

/// Sum of a JSON list of numbers.
double sum(const json& values) {
  double s = 0;
  for (const json& v : values)
    s += v.get<double>();
  return s;
}

/// Planar one-ring areas / 3 of the network's (triangle) faces, from its JSON.
std::vector<double> planThirds(const json& net) {
  std::vector<double> A(net["vertices"].size(), 0.0);
  const json& v = net["vertices"];
  for (const json& f : net["faces"]) {
    const json &a = v[f[0].get<int>()], &b = v[f[1].get<int>()], &c = v[f[2].get<int>()];
    const double area = 0.5 * std::fabs((b[0].get<double>() - a[0].get<double>()) *
                                            (c[1].get<double>() - a[1].get<double>()) -
                                        (b[1].get<double>() - a[1].get<double>()) *
                                            (c[0].get<double>() - a[0].get<double>()));
    for (const json& i : f)
      A[i.get<int>()] += area / 3;
  }
  return A;
}
}  // namespace

TEST_CASE("graphs/: every graph that is not a paper figure gives a plausible vault",
          "[nodes][loads][graphs]") {
  // paper figures and their set-ups keep the paper's loads (fig*, sec5*, fit_weights*); every
  // other graph's networks must stand with 1/10 <= rise / span <= 1/2 (span: the larger side
  // of the plan's bounding box, rise: max z - lowest support), both computed from the JSON.
  // Graphs with an Envelope node model an existing vault as it stands (a hemisphere has
  // rise / span = 1/2, its thrust may rise to the extrados): they are not designs and are
  // checked against their envelope by their own tests.
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kSource + "/graphs")) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() != ".json" || name.rfind("fig", 0) == 0 ||
        name.rfind("sec", 0) == 0 || name.rfind("fit_weights", 0) == 0)
      continue;
    std::ifstream file(entry.path());
    const json spec = json::parse(file);
    bool envelope = false;
    for (const auto& node : spec["nodes"].items())
      envelope = envelope || node.value().value("type", "") == "Envelope";
    if (envelope) continue;
    Graph g = load(entry.path().string());
    for (const std::string& out : g.outputNames()) {
      const json net = g.evaluate(out)->toJson();
      if (!net.is_object() || !net.contains("supported") || !net.contains("loads")) continue;
      INFO(name << " output " << out);
      double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300, zmax = -1e300, zs = 1e300;
      for (std::size_t i = 0; i < net["vertices"].size(); ++i) {
        const json& p = net["vertices"][i];
        x0 = std::min(x0, p[0].get<double>()), x1 = std::max(x1, p[0].get<double>());
        y0 = std::min(y0, p[1].get<double>()), y1 = std::max(y1, p[1].get<double>());
        zmax = std::max(zmax, p[2].get<double>());
        if (net["supported"][i].get<bool>()) zs = std::min(zs, p[2].get<double>());
      }
      const double ratio = (zmax - zs) / std::max(x1 - x0, y1 - y0);
      INFO("rise / span = " << ratio);
      CHECK(ratio >= 0.1);
      CHECK(ratio <= 0.5);
      ++checked;
    }
  }
  CHECK(checked >= 12);
}

TEST_CASE("RhinoVAULT sessions take every mesh-only load form, reactions carry the total load",
          "[nodes][interop][loads]") {
  for (const char* file : {"examples_barrel_6.json", "examples_holes_5.json"}) {
    INFO(file);
    auto text = [&](const std::string& dead, const std::string& live) {
      return R"({"vaultgraph": 1, "nodes": {
        "rv": {"type": "ImportNetwork", "params": {"file": ")" +
             kSource + "/tests/data/rhinovault/" + file + R"("}},
        "live": {"type": "Loads", "params": )" +
             live + R"(},
        "dead": {"type": "Loads", "params": )" +
             dead + R"(, "inputs": {"add": "live.loads"}},
        "hs": {"type": "HeightSolve", "params": {"target_rise": 2},
               "inputs": {"densities": "rv.densities", "loads": "dead.loads"}}},
        "outputs": {"vault": "hs.network"}})";
    };
    // a point inside the plan: the centroid of the first loaded triangle
    Graph probe =
        loadString(text(R"({"thickness": 0, "plan_pressure": 1})", R"({"thickness": 0})"));
    const json first = probe.evaluate("vault")->toJson();
    const json& f0 = first["faces"][0];
    double cx = 0, cy = 0;
    for (const json& i : f0)
      cx += first["vertices"][i.get<int>()][0].get<double>() / 3,
          cy += first["vertices"][i.get<int>()][1].get<double>() / 3;
    // (a target rise of 2 m: the barrel's own force diagram is too weak for these loads)
    // dead: 1.35 x (self-weight 0.05 m at 20 kN/m^3 + 0.5 kN/m^2 on the surface); live: 1.5 x
    // (1.5 kN/m^2 of plan + 10 kN at (cx, cy) + fill of 18 kN/m^3 up to z = 0.5)
    Graph g = loadString(
        text(R"({"thickness": 0.05, "density": 20, "surface_pressure": 0.5, "factor": 1.35})",
             R"({"thickness": 0, "plan_pressure": 1.5, "fill_density": 18, "fill_level": 0.5,
            "factor": 1.5, "point_loads": [{"at": [)" +
                 exact(cx) + ", " + exact(cy) + R"(], "force": 10}]})"));
    const json net = g.evaluate("vault")->toJson();
    CHECK(net["iterations"].get<int>() <= 20);
    CHECK(net["residual"]["max"].get<double>() < 1e-8);
    const Totals t = totals(net);
    const std::vector<double> A = planThirds(net);
    double fill = 0;
    for (std::size_t i = 0; i < A.size(); ++i)
      fill += 18 * std::max(0.0, 0.5 - net["vertices"][i][2].get<double>()) * A[i];
    REQUIRE(fill > 0);  // the fill level is above part of the vault
    const double expected = 1.35 * (0.05 * 20 + 0.5) * t.surface + 1.5 * (1.5 * t.plan + 10 + fill);
    CHECK(t.load == Approx(expected).epsilon(1e-9));
    // global equilibrium: the supports carry it all (vertical reactions, an independent sum)
    CHECK(sum(net["reactions"]) == Approx(t.load).epsilon(1e-9));
    // plan pressure alone totals the pressure times the plan area of the mesh
    const json p = probe.evaluate("vault")->toJson();
    CHECK(sum(p["loads"]) == Approx(totals(p).plan).epsilon(1e-12));
    CHECK(sum(p["reactions"]) == Approx(totals(p).plan).epsilon(1e-9));
  }
}

TEST_CASE("graphs/dome.json: a stiffer force diagram (Phi x 2, x 4) flattens the vault",
          "[nodes][loads][graphs]") {
  // Phi -> k Phi scales every force density by k (Eq. 5), so z = L^-1 F / k with the supports
  // at 0: under a plan pressure the rise is exactly rise_1 / k. Under self-weight the load
  // t rho A3(z) is at least t rho times the plan thirds, and L^-1 >= 0 elementwise (an
  // M-matrix), so each self-weight vault stands above the plan-pressure vault of the same
  // t rho = 2 kN/m^2; and it flattens as k grows (the issue saw 0.29 -> 0.59 -> 1.17 m).
  auto riseOf = [](Graph& g) {
    const json net = g.evaluate("vault")->toJson();
    return totals(net).rise;
  };
  Graph g = load(kSource + "/graphs/dome.json");
  std::vector<double> selfWeight, plan;
  for (double k : {1.0, 2.0, 4.0}) {
    g.setParam("w.phi", exact(k) + "*(x^2 + y^2)/2");
    g.setParam("ld.plan_pressure", 0.0);
    selfWeight.push_back(riseOf(g));
    g.setParam("ld.plan_pressure", 2.0);
    g.setParam("ld.thickness", 0.0);
    plan.push_back(riseOf(g));
    g.setParam("ld.thickness", 0.1);
  }
  INFO("self-weight rises " << selfWeight[0] << " " << selfWeight[1] << " " << selfWeight[2]);
  for (int k : {1, 2}) {
    CHECK(plan[k] == Approx(plan[0] / (k == 1 ? 2 : 4)).epsilon(1e-12));
    CHECK(selfWeight[k] < selfWeight[k - 1]);
  }
  for (int k : {0, 1, 2})
    CHECK(selfWeight[k] >= plan[k]);
}
