// PointSet's plan through graphs (issue 13 §4): circle and polygon openings with their own
// spacing, support and sag, columns and support lines; the example graph's column carries its
// reaction; errors located at the param the user wrote, naming the loop, corner or column.
#include <catch2/catch.hpp>
#include <cmath>
#include <vaultgraph/vaultgraph.hpp>

using namespace vaultgraph;
using nlohmann::json;

namespace {

const std::string kGraphs = std::string(VAULTGRAPH_SOURCE_DIR) + "/graphs/";

/// PointSet params P, then the chain to a network with self-weight (a Loads node).
std::string graph(const std::string& points) {
  return R"({"vaultgraph": 1, "nodes": {
    "pts": {"type": "PointSet", "params": )" +
         points + R"(},
    "w": {"type": "Weights", "params": {"mode": "stress_potential", "phi": "(x^2 + y^2)/2"},
          "inputs": {"points": "pts.points"}},
    "rt": {"type": "RegularTriangulate", "inputs": {"points": "pts.points", "weights": "w.weights"}},
    "dual": {"type": "PowerDual", "inputs": {"triangulation": "rt.triangulation"}},
    "fd": {"type": "ForceDensity", "inputs": {"dual": "dual.diagram"}},
    "ld": {"type": "Loads", "params": {"thickness": 0.1, "density": 20}},
    "hs": {"type": "HeightSolve", "inputs": {"densities": "fd.densities", "loads": "ld.loads"}}},
    "outputs": {"vault": "hs.network", "points": "pts.points"}})";
}

/// The first diagnostic of loading and evaluating `text` ("" when it runs).
Diagnostic failure(const std::string& text) {
  try {
    Graph g = loadString(text, "bad.json");
    g.evaluate("vault");
  } catch (const DiagnosticError& e) {
    return e.diagnostics().at(0);
  }
  return {};
}

// issue 13's oculus: [-4, 4]^2, a 32-gon of radius 1.2 (written CCW), 101 x 101
std::string oculus(const std::string& rule) {
  json gon = json::array();
  for (int k = 0; k < 32; ++k)
    gon.push_back({1.2 * std::cos(2 * M_PI * k / 32), 1.2 * std::sin(2 * M_PI * k / 32)});
  json p = {{"layout", "grid"},
            {"nx", 101},
            {"ny", 101},
            {"domain", {{"outer", {{-4, -4}, {4, -4}, {4, 4}, {-4, 4}}}, {"holes", {gon}}}},
            {"supported", {{"unsupported", {json::parse(rule)}}}}};
  return graph(p.dump());
}

}  // namespace

TEST_CASE("plan graphs: the example's column carries its reaction, reactions sum to the load",
          "[nodes][plan]") {
  Graph g = load(kGraphs + "vault_column_oculus.json");
  const json net = g.evaluate("vault")->toJson();
  const json& V = net["vertices"];
  int column = -1;
  for (std::size_t i = 0; i < V.size(); ++i)
    if (V[i][0] == 3.0 && V[i][1] == 3.0) column = int(i);
  REQUIRE(column >= 0);
  CHECK(net["supported"][column] == true);
  CHECK(V[column][2] == 0.8);  // the column's top, from support_z
  double load = 0, reaction = 0, walls = 0;
  for (std::size_t i = 0; i < V.size(); ++i) {
    load += net["loads"][i].get<double>();
    reaction += net["reactions"][i].get<double>();
    if (int(i) != column) walls += net["reactions"][i].get<double>();
  }
  CHECK(reaction == Approx(load).epsilon(1e-12));
  // without the column's reaction the balance does not close
  CHECK(net["reactions"][column].get<double>() > 0.01 * load);
  CHECK(std::abs(walls - load) > 0.01 * load);
  // the openings are free: no vertex on them supported (the circle's 0.2 m spacing: 29 points)
  const json pts = g.evaluate("points")->toJson();
  REQUIRE(pts["loops"].size() == 3);
  CHECK(pts["loops"][1].size() == 4 * std::ceil(M_PI * 0.9 / 2 / 0.2));
  for (std::size_t k = 1; k < 3; ++k)
    for (const json& v : pts["loops"][k])
      CHECK(net["supported"][v.get<int>()] == false);
}

TEST_CASE(
    "plan graphs: the issue's oculus at 101 x 101 runs with the default sag, sag 0 is "
    "named by its loop and corners",
    "[nodes][plan]") {
  CHECK(failure(oculus(R"({"loop": 1})")).message.empty());
  CHECK(failure(oculus(R"({"loop": 1, "sag": 0.02})")).message.empty());
  const Diagnostic d = failure(oculus(R"({"loop": 1, "sag": 0})"));
  CHECK(d.node == "pts");
  CHECK(d.pointer == "/nodes/pts/params/supported");
  CHECK_THAT(d.message, Catch::Contains("loop 1 (hole 0), on the edge from corner ") &&
                            Catch::Contains("unsupported but convex"));
  // a sag on a range is refused when the graph is loaded
  CHECK_THAT(failure(oculus(R"({"loop": 1, "from": 0, "to": 3, "sag": 0.1})")).message,
             Catch::Contains("sag shapes a whole free loop"));
}

TEST_CASE("plan graphs: columns and support lines are supported sites, bad ones are located",
          "[nodes][plan]") {
  const std::string domain =
      R"("layout": "grid", "nx": 21, "ny": 13, "domain": {"outer": [[0, 0], [10, 0], [10, 6],
         [0, 6]], "holes": [{"circle": {"centre": [7, 3], "radius": 1}, "support": "unsupported"}]})";
  Graph g = loadString(
      graph("{" + domain + R"(, "columns": [[2.2, 2.1]], "support_lines": [[[4, 1], [4, 5]]]})"),
      "good.json");
  const json net = g.evaluate("vault")->toJson();
  int onLine = 0, column = 0;
  for (std::size_t i = 0; i < net["vertices"].size(); ++i) {
    const double x = net["vertices"][i][0], y = net["vertices"][i][1];
    if (x == 4.0 && y >= 1 && y <= 5) {
      ++onLine;
      CHECK(net["supported"][i] == true);
      CHECK(net["reactions"][i].get<double>() != 0);
    }
    if (x == 2.2 && y == 2.1) column += net["supported"][i] == true;
  }
  CHECK(onLine == 9);  // 4 m at the 0.5 m spacing: 8 parts, 9 sites
  CHECK(column == 1);

  const Diagnostic inHole = failure(graph("{" + domain + R"(, "columns": [[7.2, 3.1]]})"));
  CHECK(inHole.pointer == "/nodes/pts/params/columns");
  CHECK_THAT(inHole.message, Catch::Contains("column 0 (7.2, 3.1) lies in hole 0 (an opening)"));
  const Diagnostic outside = failure(graph("{" + domain + R"(, "columns": [[1, 1], [11, 1]]})"));
  CHECK_THAT(outside.message, Catch::Contains("column 1 (11, 1) lies outside the outer loop"));
  const Diagnostic line =
      failure(graph("{" + domain + R"(, "support_lines": [[[5, 3], [9, 3]]]})"));
  CHECK(line.pointer == "/nodes/pts/params/support_lines");
  CHECK_THAT(line.message, Catch::Contains("support line 0 site") && Catch::Contains("hole 0"));
  // domain loops are checked when the graph is loaded
  CHECK_THAT(failure(graph(R"({"domain": {"outer": {"circle": {"centre": [0, 0]}}}})")).message,
             Catch::Contains("outer circle must be {\"centre\": [x, y], \"radius\": r}"));
  CHECK_THAT(
      failure(graph(R"({"domain": {"outer": {"polygon": [[0, 0], [1, 0], [0, 1]], "sag": 0.1}}})"))
          .message,
      Catch::Contains("sag shapes a free edge"));
  CHECK_THAT(failure(graph(R"({"domain": {"outer": {"arc": {"centre": [0, 0], "radius": 1,
                                "degrees": [0, 400]}}}})"))
                 .message,
             Catch::Contains("0 < to - from < 360"));
}

TEST_CASE("plan graphs: a barrel vault on two walls with free arched ends", "[nodes][plan]") {
  const std::string barrel =
      R"({"layout": "grid", "nx": 25, "ny": 17, "domain": {"outer": {"polygon": [[0, 0], [6, 0],
         [6, 4], [0, 4]], "support": "unsupported", "sag": 0.1}}, "walls": )";
  Graph g = loadString(graph(barrel + R"([[[0, 0], [6, 0]], [[0, 4], [6, 4]]]})"), "barrel.json");
  const json net = g.evaluate("vault")->toJson();
  double load = 0, reaction = 0;
  int free = 0;
  for (std::size_t i = 0; i < net["vertices"].size(); ++i) {
    const double y = net["vertices"][i][1];
    load += net["loads"][i].get<double>();
    reaction += net["reactions"][i].get<double>();
    if (net["supported"][i] == true) CHECK((y == 0 || y == 4));
    free += net["supported"][i] == false && net["vertices"][i][2].get<double>() > 0;
  }
  CHECK(reaction == Approx(load).epsilon(1e-12));
  CHECK(free > 0);
  const Diagnostic off = failure(graph(barrel + R"([[[1, 1], [2, 1]]]})"));
  CHECK(off.pointer == "/nodes/pts/params/walls");
  CHECK_THAT(off.message, Catch::Contains("wall 0 (1, 1) - (2, 1) lies along no straight edge"));
}
