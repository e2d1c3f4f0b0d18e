// Interop with RhinoVAULT / COMPAS: importing the two sessions of ../shared/data (MIT),
// re-solving their thrust diagrams with their own force densities and RhinoVAULT's tributary
// self-weight reproduces the stored heights; COMPAS mesh JSON round trips; meshes import.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <vaultgraph/vaultgraph.hpp>

using namespace vaultgraph;
using nlohmann::json;

namespace {
const std::string kRoot = VAULTGRAPH_SOURCE_DIR;

std::string importGraph(const std::string& file, const std::string& loads) {
  return R"({"vaultgraph": 1, "nodes": {
    "rv": {"type": "ImportNetwork", "params": {"file": ")" +
         file + R"("}},
    "ld": {"type": "Loads", "params": )" +
         loads + R"(},
    "hs": {"type": "HeightSolve", "inputs": {"densities": "rv.densities", "loads": "ld.loads"}}},
    "outputs": {"stored": "rv.network", "solved": "hs.network"}})";
}

double maxDz(const json& a, const json& b) {
  double d = 0;
  for (std::size_t i = 0; i < a["vertices"].size(); ++i)
    d = std::max(d,
                 std::fabs(a["vertices"][i][2].get<double>() - b["vertices"][i][2].get<double>()));
  return d;
}
}  // namespace

TEST_CASE("RhinoVAULT sessions: re-solving the thrust diagram with its own q reproduces its z",
          "[nodes][interop]") {
  struct Session {
    const char* file;
    std::size_t vertices, edges, supports;
  };
  // counts read from the files independently (python: _is_edge edges, is_support vertices)
  for (const Session& s : {Session{"examples_barrel_6.json", 121, 200, 22},
                           Session{"examples_holes_5.json", 132, 220, 22}}) {
    INFO(s.file);
    Graph g =
        loadString(importGraph(kRoot + "/tests/data/rhinovault/" + s.file,
                               R"({"thickness": "network", "density": 1, "tributary": "compas"})"));
    json stored = g.evaluate("stored")->toJson(), solved = g.evaluate("solved")->toJson();
    CHECK(stored["vertices"].size() == s.vertices);
    CHECK(stored["edges"].size() == s.edges);
    int supports = 0;
    double zmax = 0;
    for (std::size_t i = 0; i < stored["vertices"].size(); ++i) {
      supports += stored["supported"][i].get<bool>();
      zmax = std::max(zmax, stored["vertices"][i][2].get<double>());
    }
    CHECK(supports == int(s.supports));
    const double dz = maxDz(stored, solved);
    INFO("max |z - stored z| = " << dz << " of zmax " << zmax);
    CHECK(dz < 1e-4 * zmax);  // RhinoVAULT stops its own iteration at a tolerance of this order
    CHECK(solved["residual"]["max"].get<double>() < 1e-8);
    CHECK(solved["iterations"].get<int>() > 2);
    CHECK(solved["iterations"].get<int>() <= 20);  // Anderson-accelerated fixed point
    // the stored state is in equilibrium to RhinoVAULT's tolerance, not to round-off
    CHECK(stored["residual"]["max"].get<double>() < 1e-3);
    // with no self-weight (zero loads) the vault would be flat at its supports' height: the
    // result really depends on the loads
    Graph zero = loadString(importGraph(kRoot + "/tests/data/rhinovault/" + s.file,
                                        R"({"mode": "per_vertex", "per_vertex": 0})"));
    CHECK(maxDz(stored, zero.evaluate("solved")->toJson()) > 0.1 * zmax);
  }
}

TEST_CASE("RhinoVAULT sessions take Loads: one-ring plan pressure and self-weight",
          "[nodes][interop][loads]") {
  for (const char* file : {"examples_barrel_6.json", "examples_holes_5.json"}) {
    INFO(file);
    const std::string text = R"({"vaultgraph": 1, "nodes": {
      "rv": {"type": "ImportNetwork", "params": {"file": ")" +
                             kRoot + "/tests/data/rhinovault/" + file + R"("}},
      "ld": {"type": "Loads", "params": {"thickness": 0, "plan_pressure": 1.5}},
      "sw": {"type": "Loads", "params": {"thickness": 0.1, "density": 20}},
      "hs": {"type": "HeightSolve", "inputs": {"densities": "rv.densities", "loads": "ld.loads"}},
      "hw": {"type": "HeightSolve", "inputs": {"densities": "rv.densities", "loads": "sw.loads"}}},
      "outputs": {"pressure": "hs.network", "weight": "hw.network"}})";
    Graph g = loadString(text);
    const json net = g.evaluate("pressure")->toJson();
    double plan = 0, load = 0;
    for (const json& f : net["faces"]) {
      const json &a = net["vertices"][f[0].get<int>()], &b = net["vertices"][f[1].get<int>()],
                 &c = net["vertices"][f[2].get<int>()];
      plan += 0.5 * std::fabs((b[0].get<double>() - a[0].get<double>()) *
                                  (c[1].get<double>() - a[1].get<double>()) -
                              (b[1].get<double>() - a[1].get<double>()) *
                                  (c[0].get<double>() - a[0].get<double>()));
    }
    for (const json& F : net["loads"])
      load += F.get<double>();
    CHECK(load == Approx(1.5 * plan).epsilon(1e-12));
    CHECK(net["residual"]["max"].get<double>() < 1e-8);
    // masonry self-weight (0.1 m at 20 kN/m^3) on the sessions' own force densities: the
    // fixed point in at most 20 iterations (17 and 12 measured), its loads 2 kN/m^2 of the
    // 3D surface of the solved network (areas from its JSON)
    const json w = g.evaluate("weight")->toJson();
    CHECK(w["iterations"].get<int>() <= 20);
    CHECK(w["residual"]["max"].get<double>() < 1e-8);
    double surface = 0, weight = 0;
    for (const json& f : w["faces"]) {
      double e[2][3];
      for (int k = 0; k < 2; ++k)
        for (int c = 0; c < 3; ++c)
          e[k][c] = w["vertices"][f[k + 1].get<int>()][c].get<double>() -
                    w["vertices"][f[0].get<int>()][c].get<double>();
      surface += 0.5 * std::hypot(e[0][1] * e[1][2] - e[0][2] * e[1][1],
                                  e[0][2] * e[1][0] - e[0][0] * e[1][2],
                                  e[0][0] * e[1][1] - e[0][1] * e[1][0]);
    }
    for (const json& F : w["loads"])
      weight += F.get<double>();
    CHECK(weight == Approx(0.1 * 20 * surface).epsilon(1e-9));
  }
}

TEST_CASE("COMPAS mesh JSON: a solved network exported and imported again gives the same network",
          "[nodes][interop]") {
  Graph dome = load(kRoot + "/graphs/dome.json");
  ValuePtr net = dome.evaluate("vault");
  std::string compas;
  for (const ValueExport& e : net->exports())
    if (e.extension == "compas.json") compas = e.bytes();
  REQUIRE(!compas.empty());
  json doc = json::parse(compas);
  CHECK(doc["dtype"] == "compas.datastructures/Mesh");
  const std::string path = std::string(VAULTGRAPH_BUILD_DIR) + "/dome.compas.json";
  std::ofstream(path) << compas;
  json original = net->toJson();
  json loads = original["loads"];
  Graph g =
      loadString(importGraph(path, json{{"mode", "per_vertex"}, {"per_vertex", loads}}.dump()));
  json again = g.evaluate("solved")->toJson();
  CHECK(again["vertices"].size() == original["vertices"].size());
  CHECK(again["edges"] == original["edges"]);
  CHECK(maxDz(original, again) < 1e-10);
}

TEST_CASE("ImportNetwork: an OBJ mesh imports with one q and solves into equilibrium",
          "[nodes][interop]") {
  Graph dome = load(kRoot + "/graphs/dome.json");
  std::string obj;
  const ValuePtr vault = dome.evaluate("vault");
  for (const ValueExport& e : vault->exports())
    if (e.extension == "obj") obj = e.bytes();
  const std::string path = std::string(VAULTGRAPH_BUILD_DIR) + "/dome-mesh.obj";
  std::ofstream(path) << obj;
  Graph g = loadString(importGraph(path, R"({"mode": "per_vertex", "per_vertex": 0.01})"));
  json net = g.evaluate("solved")->toJson();
  CHECK(net["residual"]["max"].get<double>() < 1e-10);
  double zmax = 0;
  for (const auto& v : net["vertices"])
    zmax = std::max(zmax, v[2].get<double>());
  CHECK(zmax > 0);
}

TEST_CASE("ImportNetwork: malformed files are errors naming the node", "[nodes][interop]") {
  const std::string path = std::string(VAULTGRAPH_BUILD_DIR) + "/not-a-session.json";
  std::ofstream(path) << R"({"scene": {"data": {"items": [{"dtype": "x/Pattern", "data": {}}]}}})";
  Graph g = loadString(importGraph(path, "{}"));
  try {
    g.evaluate("solved");
    FAIL("accepted");
  } catch (const EvaluationError& e) {
    CHECK(e.diagnostics()[0].node == "rv");
    CHECK_THAT(e.diagnostics()[0].message, Catch::Contains("no ThrustDiagram or FormDiagram"));
  }
  Graph h = loadString(importGraph(kRoot + "/tests/data/rhinovault/examples_barrel_6.json",
                                   R"({"mode": "per_power_cell_area", "per_power_cell_area": 1})"));
  CHECK_THROWS_WITH(h.evaluate("solved"), Catch::Contains("need a power diagram"));
}

TEST_CASE("HeightSolve: compas tributary self-weight on a triangulation is a fixed point",
          "[nodes][interop]") {
  Graph g = load(kRoot + "/graphs/dome.json");
  g.setParam("ld.thickness", 0.2);
  g.setParam("ld.density", 1.0);
  g.setParam("ld.tributary", "compas");
  json net = g.evaluate("vault")->toJson();
  CHECK(net["iterations"].get<int>() > 1);
  CHECK(net["residual"]["max"].get<double>() < 1e-9);
  g.setParam("ld.tributary", "one_ring");
  json oneRing = g.evaluate("vault")->toJson();
  // both are self-weight of the same surface: close, but not the same tributary rule
  const double d = maxDz(net, oneRing);
  CHECK(d > 0);
  CHECK(d < 0.1);
}

TEST_CASE("FitWeights on RhinoVAULT sessions: power-diagram weights reproduce their equilibrium",
          "[nodes][interop]") {
  struct Case {
    const char* file;
    double reduction;  // required residual_after / residual_before
  };
  // measured: barrel 1.17 -> 2.6e-5, holes 0.65 -> 1.1e-3 (max vertical residual)
  for (const Case& c :
       {Case{"examples_barrel_6.json", 1e-3}, Case{"examples_holes_5.json", 1e-2}}) {
    INFO(c.file);
    Graph g =
        loadString(R"({"vaultgraph": 1, "nodes": {
      "rv": {"type": "ImportNetwork", "params": {"file": ")" +
                   kRoot + "/tests/data/rhinovault/" + c.file + R"(", "supports": "boundary"}},
      "fit": {"type": "FitWeights", "inputs": {"mesh": "rv.network"}}},
      "outputs": {"report": "fit.report"}})");
    json r = g.evaluate("report")->toJson();
    const double before = r["residual_before"]["max"], after = r["residual_after"]["max"];
    INFO("before " << before << " after " << after);
    CHECK(before > 0.1);
    CHECK(after < c.reduction * before);
    CHECK(r["min_star"].get<double>() > -1e-9);  // locally regular: *1 >= 0
  }
}
