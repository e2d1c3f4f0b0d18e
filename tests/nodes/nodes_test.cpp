// The thrust-network nodes end to end through graphs: the example graphs run, the outputs
// satisfy equilibrium recomputed here from their JSON (not from the code that made them),
// the paper's Fig. 8 converges as O(h^2), segments close, hidden vertices drop out, caching
// spares the upstream nodes, and every bad input is an error naming its node.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vaultgraph/vaultgraph.hpp>

#include "graph_errors.hpp"

using namespace vaultgraph;
using nlohmann::json;
using vaultgraph::test::failureOf;

namespace {

const std::string kGraphs = std::string(VAULTGRAPH_SOURCE_DIR) + "/graphs/";

json evalJson(Graph& g, const std::string& out) {
  return g.evaluate(out)->toJson();
}

/// A graph text: PointSet params P and Weights params W, then the standard chain with a Loads
/// node of params L (the paper's load per power-cell area by default).
std::string pipeline(
    const std::string& pointParams, const std::string& weightParams,
    const std::string& loads = R"({"mode": "per_power_cell_area", "per_power_cell_area": 1.0})") {
  return R"({"vaultgraph": 1, "nodes": {
    "pts": {"type": "PointSet", "params": )" +
         pointParams + R"(},
    "w": {"type": "Weights", "params": )" +
         weightParams + R"(, "inputs": {"points": "pts.points"}},
    "rt": {"type": "RegularTriangulate", "inputs": {"points": "pts.points", "weights": "w.weights"}},
    "dual": {"type": "PowerDual", "inputs": {"triangulation": "rt.triangulation"}},
    "fd": {"type": "ForceDensity", "inputs": {"dual": "dual.diagram"}},
    "ld": {"type": "Loads", "params": )" +
         loads + R"(},
    "hs": {"type": "HeightSolve", "inputs": {"densities": "fd.densities", "loads": "ld.loads"}}},
    "outputs": {"vault": "hs.network", "diagram": "dual.diagram", "tri": "rt.triangulation"}})";
}

struct Residuals {
  double horizontal = 0;  ///< max |sum_j r_ij (p_j - p_i)| over interior free vertices
  double vertical = 0;    ///< max |sum_j r_ij (z_i - z_j) - F_i| over free vertices
  int interior = 0;
};

/// Equilibrium recomputed from a network's JSON alone.
Residuals equilibrium(const json& net) {
  const auto& V = net["vertices"];
  const auto& E = net["edges"];
  const auto& r = net["force_densities"];
  const std::size_t n = V.size();
  std::vector<double> hx(n), hy(n), vz(n);
  std::vector<bool> boundary(n, false);
  std::map<std::pair<int, int>, int> faceCount;
  for (const auto& f : net["faces"])
    for (int k = 0; k < 3; ++k) {
      int a = f[k], b = f[(k + 1) % 3];
      ++faceCount[{std::min(a, b), std::max(a, b)}];
    }
  for (const auto& [e, c] : faceCount)
    if (c == 1) boundary[e.first] = boundary[e.second] = true;
  for (std::size_t e = 0; e < E.size(); ++e) {
    int i = E[e][0], j = E[e][1];
    double re = r[e];
    for (auto [a, b] : {std::pair{i, j}, std::pair{j, i}}) {
      hx[a] += re * (V[b][0].get<double>() - V[a][0].get<double>());
      hy[a] += re * (V[b][1].get<double>() - V[a][1].get<double>());
      vz[a] += re * (V[a][2].get<double>() - V[b][2].get<double>());
    }
  }
  Residuals res;
  for (std::size_t i = 0; i < n; ++i) {
    if (net["supported"][i] == true) continue;
    bool hidden = false;
    for (const auto& h : net["hidden"])
      hidden |= h == int(i);
    if (hidden) continue;
    res.vertical = std::max(res.vertical, std::fabs(vz[i] - net["loads"][i].get<double>()));
    if (!boundary[i]) {
      ++res.interior;
      res.horizontal = std::max(res.horizontal, std::hypot(hx[i], hy[i]));
    }
  }
  return res;
}

}  // namespace

TEST_CASE("graphs: every example graph validates and evaluates every output", "[nodes][graphs]") {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kGraphs)) {
    if (entry.path().extension() != ".json") continue;
    INFO(entry.path().string());
    Graph g = load(entry.path().string());
    for (const OutputResult& r : g.evaluateAll()) {
      INFO(r.name << ": " << formatDiagnostics(r.diagnostics));
      CHECK(r.value);
    }
    ++count;
  }
  CHECK(count >= 6);
}

TEST_CASE("graphs: example networks are in equilibrium, recomputed from their JSON",
          "[nodes][graphs]") {
  for (const char* name :
       {"dome.json", "vault_with_hole.json", "unsupported_segment.json", "hidden_vertex.json",
        "fig8_analytic.json", "masonry_vault.json", "vault_column_oculus.json"}) {
    INFO(name);
    Graph g = load(kGraphs + name);
    const std::string out = g.spec().outputs.count("vault") ? "vault" : "surface";
    json net = evalJson(g, out);
    Residuals r = equilibrium(net);
    CHECK(r.interior > 20);
    CHECK(r.horizontal < 1e-10);
    CHECK(r.vertical < 1e-10);
    CHECK(net["residual"]["max"].get<double>() < 1e-10);
    // faces are counter-clockwise in xy
    for (const auto& f : net["faces"]) {
      const auto &a = net["vertices"][f[0].get<int>()], &b = net["vertices"][f[1].get<int>()],
                 &c = net["vertices"][f[2].get<int>()];
      double cross =
          (b[0].get<double>() - a[0].get<double>()) * (c[1].get<double>() - a[1].get<double>()) -
          (b[1].get<double>() - a[1].get<double>()) * (c[0].get<double>() - a[0].get<double>());
      REQUIRE(cross > 0);
    }
    CHECK(net["edges"].size() == net["force_densities"].size());
    for (const char* key : {"weights", "hidden", "supported", "loads", "power_cell_areas",
                            "reactions", "axial_forces"})
      CHECK(net.contains(key));
  }
}

TEST_CASE("paper Fig. 8: max |z - s| falls as O(h^2) under refinement", "[nodes][paper]") {
  Graph g = load(kGraphs + "fig8_analytic.json");
  auto error = [&](int n) {
    g.setParam("pts.nx", n);
    g.setParam("pts.ny", n);
    json net = evalJson(g, "surface");
    double worst = 0;
    for (std::size_t i = 0; i < net["vertices"].size(); ++i) {
      double x = net["vertices"][i][0], y = net["vertices"][i][1], z = net["vertices"][i][2];
      double s = (-2 * x * x - 4 * y * y - x * y + 1) / 4;  // the paper's analytic surface
      worst = std::max(worst, std::fabs(z - s));
    }
    return worst;
  };
  // On an exactly regular grid the discrete solution is exact for this quadratic; the graph
  // uses a jittered grid, where the error is a genuine O(h^2) discretisation error.
  const double e17 = error(17), e33 = error(33), e65 = error(65);
  INFO("errors " << e17 << " " << e33 << " " << e65);
  CHECK(e17 / e33 > 3.0);  // h halves: O(h^2) divides the error by ~4
  CHECK(e33 / e65 > 3.0);
  CHECK(e65 < 1e-4);
}

TEST_CASE(
    "HeightSolve metrics: volume converges to the analytic integral, load path is sum |r| |e|^2",
    "[nodes][metrics]") {
  // Fig. 8: the heights approach s(x,y) = (-2x^2 - 4y^2 - xy + 1)/4 on [-1,1]^2, whose
  // integral is (1/4)(-2 * 4/3 - 4 * 4/3 - 0 + 4) = -1. The metric integrates the
  // piecewise-linear surface through the computed heights: it differs from the integral of
  // s's own linear interpolant on the same faces (computed here from the JSON) by the heights'
  // O(h^2) error only, and both approach -1 as O(h^2).
  Graph g = load(kGraphs + "fig8_analytic.json");
  const NodeType& hs = *builtinRegistry().find("HeightSolve");
  auto s = [](double x, double y) { return (-2 * x * x - 4 * y * y - x * y + 1) / 4; };
  double previous = 0;
  ValuePtr v;
  for (int n : {33, 65}) {
    g.setParam("pts.nx", n);
    g.setParam("pts.ny", n);
    v = g.evaluate("surface");
    const json net = v->toJson();
    double interpolant = 0;
    for (const json& f : net["faces"]) {
      const json &a = net["vertices"][f[0].get<int>()], &b = net["vertices"][f[1].get<int>()],
                 &c = net["vertices"][f[2].get<int>()];
      const double ax = a[0], ay = a[1], bx = b[0], by = b[1], cx = c[0], cy = c[1];
      const double area = 0.5 * ((bx - ax) * (cy - ay) - (by - ay) * (cx - ax));
      interpolant += area * (s(ax, ay) + s(bx, by) + s(cx, cy)) / 3;
    }
    const double volume = hs.findMetric("network", "volume")->extract(*v);
    INFO("n " << n << " volume " << volume << " interpolant " << interpolant);
    CHECK(std::abs(volume - interpolant) < 2e-4);
    CHECK(std::abs(volume + 1.0) < 1e-2);
    if (previous != 0) CHECK(std::abs(previous + 1.0) / std::abs(volume + 1.0) > 3.0);
    previous = volume;
  }
  // the load path recomputed here from the network's JSON
  const json net = v->toJson();
  double path = 0;
  for (std::size_t e = 0; e < net["edges"].size(); ++e) {
    const json &a = net["vertices"][net["edges"][e][0].get<int>()],
               &b = net["vertices"][net["edges"][e][1].get<int>()];
    double len2 = 0;
    for (int k = 0; k < 3; ++k)
      len2 += (b[k].get<double>() - a[k].get<double>()) * (b[k].get<double>() - a[k].get<double>());
    path += std::abs(net["force_densities"][e].get<double>()) * len2;
  }
  CHECK(hs.findMetric("network", "load_path")->extract(*v) == Approx(path).epsilon(1e-12));
  CHECK(path > 0);
}

TEST_CASE("unsupported segment: its cells close at one dual vertex (a_k, b_k)", "[nodes][graphs]") {
  Graph g = load(kGraphs + "unsupported_segment.json");
  json d = evalJson(g, "diagram");
  REQUIRE(d["segments"].size() == 1);
  const json& s = d["segments"][0];
  CHECK(s["vertices"].size() > 10);
  // Every segment vertex has the same power distance to c_k: computed from positions and
  // weights alone.
  const double a = s["a"], b = s["b"];
  std::vector<double> power;
  for (const auto& v : s["vertices"]) {
    const auto& p = d["vertices"][v.get<int>()];
    double dx = a - p[0].get<double>(), dy = b - p[1].get<double>();
    power.push_back(dx * dx + dy * dy - d["weights"][v.get<int>()].get<double>());
  }
  for (double pw : power)
    CHECK(pw == Approx(power[0]).epsilon(1e-9));
  // the unsupported vertices are free (in equilibrium, checked above) and above the supports
  json net = evalJson(g, "vault");
  for (const auto& v : s["vertices"])
    if (net["supported"][v.get<int>()] == false)
      CHECK(net["vertices"][v.get<int>()][2].get<double>() > 0);
}

TEST_CASE("hidden vertex: reported, in no face, excluded from the network", "[nodes][graphs]") {
  Graph g = load(kGraphs + "hidden_vertex.json");
  json tri = evalJson(g, "triangulation");
  REQUIRE(tri["hidden"].size() == 1);
  const int h = tri["hidden"][0];
  CHECK(tri["vertices"][h] == json({0.0, 0.0}));
  for (const auto& f : tri["faces"])
    for (const auto& v : f)
      CHECK(v != h);
  json net = evalJson(g, "vault");
  CHECK(net["hidden"] == json::array({h}));
  CHECK(net["loads"][h] == 0.0);
  for (const auto& e : net["edges"])
    CHECK((e[0] != h && e[1] != h));
  g.setParam("w.bumps", nullptr);  // without the bump nothing is hidden
  CHECK(evalJson(g, "triangulation")["hidden"].empty());
}

TEST_CASE("RegularTriangulate: CGAL and the flip algorithm agree on a convex domain", "[nodes]") {
  Graph g = loadString(pipeline(R"({"layout": "jittered_grid", "nx": 12, "ny": 12, "seed": 7})",
                                R"({"mode": "random", "range": [0, 0.004], "seed": 3})"));
  g.setParam("rt.method", "cgal");
  json cgal = evalJson(g, "tri");
  g.setParam("rt.method", "delaunay_flips");
  json flips = evalJson(g, "tri");
  CHECK(cgal["method"] == "cgal_regular");
  CHECK(flips["method"] == "constrained_delaunay_flips");
  CHECK(flips["flips"].get<int>() > 0);
  CHECK(cgal["faces"] == flips["faces"]);
  CHECK(cgal["hidden"] == flips["hidden"]);
}

TEST_CASE("ForceDensity: Eq. 4 and Eq. 5 agree through the node", "[nodes]") {
  Graph g = loadString(pipeline(R"({"layout": "jittered_grid", "nx": 10, "ny": 10})",
                                R"({"mode": "random", "range": [0, 0.01], "seed": 5})"));
  json r4 = g.evaluate("fd.densities")->toJson();
  g.setParam("fd.formula", "eq5");
  json r5 = g.evaluate("fd.densities")->toJson();
  REQUIRE(r4["force_densities"].size() == r5["force_densities"].size());
  for (std::size_t e = 0; e < r4["force_densities"].size(); ++e)
    CHECK(r4["force_densities"][e].get<double>() ==
          Approx(r5["force_densities"][e].get<double>()).epsilon(1e-9).margin(1e-12));
}

TEST_CASE("HeightSolve: changing the loads reruns only HeightSolve", "[nodes]") {
  Graph g = load(kGraphs + "dome.json");
  g.evaluate("vault");
  g.resetStats();
  g.setParam("ld.thickness", 0.0);
  g.setParam("ld.plan_pressure", 2.0);
  json net = evalJson(g, "vault");
  for (const char* id : {"pts", "w", "rt", "dual", "fd"})
    CHECK(g.stats().nodes.at(id).evaluations == 0);
  CHECK(g.stats().nodes.at("hs").evaluations == 1);
  // linearity: twice the load, twice the rise (supports at 0)
  g.setParam("ld.plan_pressure", 1.0);
  json base = evalJson(g, "vault");
  for (std::size_t i = 0; i < net["vertices"].size(); ++i)
    CHECK(net["vertices"][i][2].get<double>() ==
          Approx(2 * base["vertices"][i][2].get<double>()).margin(1e-12));
}

TEST_CASE("HeightSolve: the self-weight iteration converges to a fixed point", "[nodes]") {
  Graph g = load(kGraphs + "dome.json");
  g.setParam("ld.density", 2.0);
  json net = evalJson(g, "vault");
  CHECK(net["iterations"].get<int>() > 1);
  Residuals r = equilibrium(net);
  CHECK(r.vertical < 1e-9);
  // the fixed point: loads = t rho (3D one-ring area / 3) at the final heights
  const auto& V = net["vertices"];
  std::vector<double> area(V.size(), 0.0);
  for (const auto& f : net["faces"]) {
    double p[3][3];
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c)
        p[k][c] = V[f[k].get<int>()][c];
    double u[3], v[3];
    for (int c = 0; c < 3; ++c) {
      u[c] = p[1][c] - p[0][c];
      v[c] = p[2][c] - p[0][c];
    }
    double cx = u[1] * v[2] - u[2] * v[1], cy = u[2] * v[0] - u[0] * v[2],
           cz = u[0] * v[1] - u[1] * v[0];
    double a = 0.5 * std::sqrt(cx * cx + cy * cy + cz * cz);
    for (int k = 0; k < 3; ++k)
      area[f[k].get<int>()] += a / 3;
  }
  for (std::size_t i = 0; i < V.size(); ++i)
    if (net["supported"][i] == false)
      CHECK(net["loads"][i].get<double>() == Approx(0.1 * 2.0 * area[i]).epsilon(1e-6));
}

TEST_CASE("bad inputs: each is a clear error naming the node", "[nodes][errors]") {
  const std::string zero = R"({"mode": "constant", "value": 0})";
  CHECK_THAT(failureOf(pipeline(R"({"layout": "explicit", "points": [[0,0],[1,0]]})", zero)),
             Catch::StartsWith("pts: PointSet failed") && Catch::Contains("at least 3"));
  CHECK_THAT(
      failureOf(pipeline(R"({"layout": "explicit", "points": [[0,0],[1,0],[0,1],[1,0]]})", zero)),
      Catch::StartsWith("pts:") && Catch::Contains("points 1 and 3 are duplicates"));
  CHECK_THAT(failureOf(pipeline(R"({"layout": "explicit", "points": [[0,0],[1,0],[2,0]]})", zero)),
             Catch::StartsWith("pts:") && Catch::Contains("collinear"));
  CHECK_THAT(failureOf(pipeline(R"({"layout": "grid"})",
                                R"J({"mode": "expression", "expression": "sqrt(x)"})J")),
             Catch::StartsWith("w: Weights failed") && Catch::Contains("not finite at point 0"));
  CHECK_THAT(
      failureOf(pipeline(R"({"layout": "grid", "domain": {"outer": [[-1,-1],[1,-1],[1,1],[-1,1]],
                                   "holes": [[[0.5,0],[1.5,0],[1.5,0.5]]]}})",
                         zero)),
      Catch::StartsWith("pts:") && Catch::Contains("crosses outer loop"));
  CHECK_THAT(
      failureOf(pipeline(
          R"({"layout": "grid", "supported": {"unsupported": [{"loop": 0, "where": "x > 0.99"}]}})",
          zero)),
      Catch::StartsWith("pts: PointSet failed") &&
          Catch::Contains("loop 0 (outer), corner 1 (1, -1): unsupported but convex"));
  CHECK_THAT(failureOf(pipeline(R"({"layout": "grid"})",
                                R"J({"mode": "expression", "expression": "100*(x^2+y^2)"})J")),
             Catch::StartsWith("rt: RegularTriangulate failed") &&
                 Catch::Contains("every interior vertex is hidden"));
  CHECK_THAT(failureOf(pipeline(R"({"layout": "grid", "nx": 3, "ny": 3})",
                                R"({"bumps": [{"vertex": 99, "dw": 1, "sigma": 1}]})")),
             Catch::StartsWith("w:") && Catch::Contains("bump vertex 99 does not exist"));
  CHECK_THAT(failureOf(pipeline(R"({"layout": "grid", "nx": 4, "ny": 4})",
                                R"({"mode": "list", "values": [1, 2]})")),
             Catch::StartsWith("w:") && Catch::Contains("values has 2 weights for 16 points"));
}

TEST_CASE("bad params: structure errors are found before anything runs", "[nodes][errors]") {
  auto loadError = [](const std::string& text) -> std::string {
    try {
      loadString(text, "bad.json");
    } catch (const GraphError& e) {
      return e.diagnostics().at(0).node + ": " + e.diagnostics().at(0).message;
    }
    return "no error";
  };
  const std::string zero = R"({"mode": "constant", "value": 0})";
  CHECK_THAT(
      loadError(pipeline(R"({"layout": "explicit", "points": [[0,0],[1,0],[1e999,0]]})", zero)),
      Catch::StartsWith("pts: param 'points' contains a non-finite number at /2/0"));
  CHECK_THAT(loadError(pipeline(R"({"domain": {"rectangle": [1, 0, 0, 1]}})", zero)),
             Catch::StartsWith("pts: param 'domain'") && Catch::Contains("xmin < xmax"));
  CHECK_THAT(loadError(pipeline(R"({"support_z": "x^"})", zero)),
             Catch::StartsWith("pts: param 'support_z'") && Catch::Contains("position"));
  CHECK_THAT(loadError(pipeline("{}", R"({"mode": "stress_potential", "phi": "x^2 + foo"})")),
             Catch::StartsWith("w: param 'phi'"));
  CHECK_THAT(loadError(pipeline("{}", zero, R"({"presure": 1})")),
             Catch::StartsWith("ld: unknown param 'presure'"));
  CHECK_THAT(loadError(pipeline("{}", zero, R"({"thickness": -1, "density": 1})")),
             Catch::StartsWith("ld: param 'thickness'") && Catch::Contains(">= 0"));
}

TEST_CASE("outputs: the same graph gives the same bytes in every format", "[nodes]") {
  auto render = [] {
    Graph g = load(kGraphs + "unsupported_segment.json");
    std::string all;
    ValuePtr v = g.evaluate("vault");
    all += v->toJson().dump();
    for (const ValueExport& e : v->exports())
      all += e.extension + e.bytes();
    return all;
  };
  const std::string a = render();
  CHECK(a.find("svg<svg") != std::string::npos);
  CHECK(a.find("plyply") != std::string::npos);
  CHECK(a == render());
}

namespace {
std::string solverNote(Graph& g) {
  return g.stats().nodes.at("hs").notes.value("reused", std::string("?"));
}
}  // namespace

TEST_CASE(
    "HeightSolve keeps its solver: new loads reuse the factorization, new force densities on the "
    "same connectivity the symbolic analysis, results equal a fresh solve byte for byte",
    "[nodes][solver-reuse]") {
  // direct path; multigrid path (205^2 points, above the direct path's usual sizes; `auto`
  // picks multigrid only above 250,000 free vertices, so it is selected)
  for (int side : {17, 205}) {
    INFO("side " << side);
    const std::string points = R"({"layout": "jittered_grid", "nx": )" + std::to_string(side) +
                               R"(, "ny": )" + std::to_string(side) +
                               R"(, "seed": 913, "domain": {"rectangle": [-1, -1, 1, 1]}})";
    releaseKeptSolvers();
    const char* solver = side > 200 ? "multigrid" : "auto";
    Graph g = loadString(pipeline(points, R"({"mode": "stress_potential", "phi": "(x^2+y^2)/2"})"));
    g.setParam("hs.solver", solver);
    const json first = evalJson(g, "vault");
    CHECK(solverNote(g) == "nothing");
    CHECK(g.stats().nodes.at("hs").notes.at("solver") == (side > 200 ? "multigrid" : "direct"));
    g.setParam("ld.per_power_cell_area", 2.0);
    const json loads2 = evalJson(g, "vault");
    CHECK(solverNote(g) == (side > 200 ? "multigrid setup" : "factorization"));
    // Phi scaled by s = 0.7: w = (1 - s)|p|^2, the same (Delaunay) connectivity, weighted
    // circumcenters s times the Voronoi vertices: every r_e = |dual| / |primal| scales by s,
    // every power cell area (the loads) by s^2, so every height scales by s
    g.setParam("w.phi", "0.7*(x^2+y^2)/2");
    const json scaled = evalJson(g, "vault");
    CHECK(solverNote(g) == (side > 200 ? "pattern" : "symbolic analysis"));
    double zmax = 0, err = 0, err2 = 0;
    for (std::size_t i = 0; i < first["vertices"].size(); ++i) {
      const double z1 = first["vertices"][i][2], z2 = loads2["vertices"][i][2];
      const double z3 = scaled["vertices"][i][2];
      zmax = std::max(zmax, std::abs(z2));
      err = std::max(err, std::abs(z3 - 0.7 * z2));
      err2 = std::max(err2, std::abs(z2 - 2 * z1));
    }
    CHECK(err <= 1e-8 * zmax);
    CHECK(err2 <= 1e-8 * zmax);
    // a fresh solver for the final state gives the same bytes as the kept one
    releaseKeptSolvers();
    Graph fresh =
        loadString(pipeline(points, R"({"mode": "stress_potential", "phi": "0.7*(x^2+y^2)/2"})",
                            R"({"mode": "per_power_cell_area", "per_power_cell_area": 2.0})"));
    fresh.setParam("hs.solver", solver);
    const json again = evalJson(fresh, "vault");
    CHECK(solverNote(fresh) == "nothing");
    CHECK(again.dump() == scaled.dump());
  }
}

TEST_CASE("CIMCSmooth publishes its spread as sweep metrics, read from its log",
          "[nodes][metrics]") {
  Graph g = load(kGraphs + "fig5_cimc.json");
  const ValuePtr log = g.evaluate("log");
  const json j = log->toJson();
  const NodeType& cimc = *builtinRegistry().find("CIMCSmooth");
  auto metric = [&](const char* name) { return cimc.findMetric("log", name)->extract(*log); };
  // the metrics agree with the per-iteration log they summarize
  CHECK(metric("spread") == j["log"].back()["spread"].get<double>());
  CHECK(metric("initial_spread") == j["log"].front()["spread"].get<double>());
  CHECK(metric("spread_reduction") == Approx(metric("initial_spread") / metric("spread")));
  CHECK(metric("iterations") == double(j["log"].size() - 1));
  CHECK(metric("spread_reduction") >= 10.0);  // Fig. 5: the spread falls >= 10x in 35 iterations
}

TEST_CASE(
    "HeightSolve solver param: direct and multigrid agree, kept solvers are not shared "
    "across solver settings, height_tolerance 0 gives round-off residuals",
    "[nodes][solver-reuse]") {
  const std::string points =
      R"({"layout": "jittered_grid", "nx": 80, "ny": 80, "seed": 77, "domain": {"rectangle": [-1, -1, 1, 1]}})";
  releaseKeptSolvers();
  Graph g = loadString(pipeline(points, R"({"mode": "stress_potential", "phi": "(x^2+y^2)/2"})"));
  g.setParam("hs.solver", "multigrid");
  const json mg = evalJson(g, "vault");
  CHECK(g.stats().nodes.at("hs").notes.at("solver") == "multigrid");
  CHECK(solverNote(g) == "nothing");
  g.setParam("hs.solver", "direct");
  const json direct = evalJson(g, "vault");
  CHECK(g.stats().nodes.at("hs").notes.at("solver") == "direct");
  CHECK(solverNote(g) == "nothing");  // same pattern, other settings: a solver of its own
  double zmax = 0, diff = 0;
  for (std::size_t i = 0; i < direct["vertices"].size(); ++i) {
    const double a = direct["vertices"][i][2], b = mg["vertices"][i][2];
    zmax = std::max(zmax, std::abs(a));
    diff = std::max(diff, std::abs(a - b));
  }
  CHECK(diff <= 1e-8 * zmax);  // the multigrid stops at an estimated 1e-9 max |z|
  CHECK(direct["residual"]["max"].get<double>() < 1e-12);
  g.setParam("hs.solver", "multigrid");
  g.setParam("hs.height_tolerance", 0.0);
  const json tight = evalJson(g, "vault");
  CHECK(tight["residual"]["max"].get<double>() <
        1e-9 * mg["residual"]["max"].get<double>() + 1e-12);
  CHECK(tight["residual"]["max"].get<double>() < mg["residual"]["max"].get<double>());
}

TEST_CASE("outputs: streamed NAME.json is the same bytes as the JSON document", "[nodes]") {
  // networks with hidden vertices and unsupported segments, a triangulation, an imported one
  for (const char* file :
       {"dome.json", "hidden_vertex.json", "unsupported_segment.json", "rhinovault_barrel.json"}) {
    Graph g = load(kGraphs + file);
    for (const std::string& name : g.outputNames()) {
      const ValuePtr v = g.evaluate(name);
      for (const ValueExport& e : v->exports())
        if (e.extension == "json") {
          std::ostringstream document;
          writeJson(document, v->toJson());
          document << '\n';
          INFO(file << " output " << name);
          CHECK(e.bytes() == document.str());
        }
    }
  }
}

TEST_CASE("PointSet: a CSV file with header, comments, blanks and '+' signs", "[nodes]") {
  const std::string dir = std::string(VAULTGRAPH_BUILD_DIR);
  const std::string csv = dir + "/points_test.csv";
  std::ofstream(csv) << "# a comment\n\nid, X ,y\n0, 0, 0\r\n1, 1,+0\n2,1 ,1\n 3, 0, 1e0\n";
  const std::string graph = R"({"vaultgraph": 1, "nodes": {"pts": {"type": "PointSet",
      "params": {"layout": "explicit", "file": ")" +
                            csv + R"("}}}, "outputs": {"p": "pts.points"}})";
  Graph g = loadString(graph, "csv.json");
  CHECK(g.evaluate("p")->toJson()["vertices"] == json::parse("[[0,0],[1,0],[1,1],[0,1]]"));
  std::ofstream(csv) << "x,y\n0,0\n1,0\n1,1x\n";
  Graph bad = loadString(graph, "csv.json");
  OutputResult r = bad.evaluateAll().front();
  REQUIRE_FALSE(r.value);
  CHECK_THAT(r.diagnostics.front().message,
             Catch::Contains(csv + ":4: expected finite numbers x, y"));
  std::ofstream(csv) << "a,b\n0,0\n";
  Graph header = loadString(graph, "csv.json");
  CHECK_THAT(header.evaluateAll().front().diagnostics.front().message,
             Catch::Contains(csv + ":1: expected numbers or a header naming columns x and y"));
  std::filesystem::remove(csv);
}
