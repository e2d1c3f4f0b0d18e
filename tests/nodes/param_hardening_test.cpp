// Hardening of the built-in nodes' params and outputs: one rule for negative loads in every
// load form, no non-finite output, bounded counts (points, iterations) and params that the
// chosen mode would ignore, each a located error naming the node.
#include <catch2/catch.hpp>
#include <filesystem>
#include <vaultgraph/vaultgraph.hpp>

#include "graph_errors.hpp"

using namespace vaultgraph;
using nlohmann::json;
using vaultgraph::test::failureOf;

namespace {

const std::string kGraphs = std::string(VAULTGRAPH_SOURCE_DIR) + "/graphs/";

/// PointSet params P, Weights params W, HeightSolve params H and Loads params L in the
/// standard chain.
std::string chain(
    const std::string& points, const std::string& weights, const std::string& heights = "{}",
    const std::string& loads = R"({"mode": "per_power_cell_area", "per_power_cell_area": 1.0})") {
  return vaultgraph::test::pipelineGraph(points, weights, loads, heights);
}

const std::string kDome = R"({"mode": "stress_potential", "phi": "(x^2 + y^2)/2"})";

/// "node: message [pointer]" of the first load diagnostic, or "no error".
std::string loadError(const std::string& text) {
  try {
    loadString(text, "bad.json");
  } catch (const GraphError& e) {
    const Diagnostic& d = e.diagnostics().at(0);
    return d.node + ": " + d.message + " [" + d.pointer + "]";
  }
  return "no error";
}

}  // namespace

TEST_CASE("HeightSolve: a negative load is an error in every load form", "[nodes][hardening]") {
  const std::string grid = R"({"nx": 5, "ny": 5})";
  // forms checked when the graph is loaded (Loads params)
  struct Form {
    const char* loads;
    const char* param;
  };
  for (const Form& f :
       {Form{R"({"mode": "per_vertex", "per_vertex": -1})", "per_vertex"},
        Form{R"({"mode": "per_vertex", "per_vertex": [0, 0, 0, 0, 0, 0, -1]})", "per_vertex"},
        Form{R"({"mode": "per_power_cell_area", "per_power_cell_area": -1})",
             "per_power_cell_area"},
        Form{R"({"thickness": 0, "plan_pressure": -2})", "plan_pressure"},
        Form{R"({"thickness": -0.1})", "thickness"}, Form{R"({"density": -20})", "density"}})
    CHECK_THAT(loadError(chain(grid, kDome, "{}", f.loads)),
               Catch::StartsWith(std::string("ld: param '") + f.param + "'") &&
                   Catch::Contains("0") &&
                   Catch::EndsWith(std::string("[/nodes/ld/params/") + f.param + "]"));
  // forms known only per vertex: expressions
  for (const char* loads :
       {R"({"mode": "per_vertex", "per_vertex": "x - 2"})",
        R"({"thickness": 0, "plan_pressure": "x - 2"})", R"({"thickness": "x - 2"})"})
    CHECK_THAT(failureOf(chain(grid, kDome, "{}", loads)),
               Catch::StartsWith("hs: HeightSolve failed: input loads: load case 0 ") &&
                   Catch::Contains("must be finite and >= 0"));
  // zero loads are fine, and a positive expression too
  CHECK(failureOf(chain(grid, kDome, "{}", R"({"mode": "per_vertex", "per_vertex": "x + 2"})")) ==
        "no error");
  CHECK(failureOf(chain(grid, kDome, "{}", R"({"mode": "per_vertex", "per_vertex": 0})")) ==
        "no error");
}

TEST_CASE("CIMCSmooth: its fixed loads follow the same rule", "[nodes][hardening]") {
  // CIMCSmooth (and ODTRemesh) resolve Loads as HeightSolve does, held fixed
  const std::string text = R"({"vaultgraph": 1, "nodes": {
    "pts": {"type": "PointSet", "params": {"nx": 5, "ny": 5}},
    "w": {"type": "Weights", "params": {"mode": "stress_potential", "phi": "(x^2 + y^2)/2"},
          "inputs": {"points": "pts.points"}},
    "rt": {"type": "RegularTriangulate", "inputs": {"points": "pts.points", "weights": "w.weights"}},
    "ld": {"type": "Loads", "params": {"mode": "per_vertex", "per_vertex": "y - 5"}},
    "cimc": {"type": "CIMCSmooth", "inputs": {"triangulation": "rt.triangulation", "loads": "ld.loads"}}},
    "outputs": {"tri": "cimc.triangulation"}})";
  CHECK_THAT(
      failureOf(text, "tri"),
      Catch::StartsWith("cimc: CIMCSmooth failed: input loads: load case 0 per_vertex at vertex") &&
          Catch::Contains("is -"));
}

TEST_CASE("no output is ever non-finite: the node fails naming the first such number",
          "[nodes][hardening]") {
  // 1e300 per unit of power-cell area: finite loads, infinite axial forces
  const std::string text =
      chain(R"({"nx": 5, "ny": 5})", kDome, "{}",
            R"({"mode": "per_power_cell_area", "per_power_cell_area": 1e300})");
  CHECK_THAT(failureOf(text), Catch::StartsWith("hs: HeightSolve failed: output 'network' is not "
                                                "finite: ") &&
                                  Catch::Contains(" = inf"));
}

TEST_CASE("PointSet: a count derived from a spacing is bounded, not overflowed",
          "[nodes][hardening]") {
  CHECK_THAT(failureOf(chain(R"({"boundary_spacing": 1e-20})", kDome)),
             Catch::StartsWith("pts: PointSet failed: boundary_spacing 1e-20 and nx x ny = 11 x 11 "
                               "would make 8e+20 points") &&
                 Catch::Contains("the limit is 30000000"));
  CHECK_THAT(failureOf(chain(R"({"layout": "random", "n": 100, "boundary_spacing": 1e-9})", kDome)),
             Catch::Contains("n = 100 would make 8e+09 points"));
  // a fine but sane spacing still works
  CHECK(failureOf(chain(R"({"nx": 3, "ny": 3, "boundary_spacing": 0.25})", kDome)) == "no error");
}

TEST_CASE("integer params: no silent narrowing, iteration counts have a documented maximum",
          "[nodes][hardening]") {
  const std::string selfWeight = R"({"max_iterations": )";
  CHECK_THAT(loadError(chain("{}", kDome, selfWeight + "4294967301}")),
             Catch::StartsWith("hs: param 'max_iterations' = 4294967301 is out of range [1, "
                               "1000000]"));
  CHECK_THAT(loadError(chain("{}", kDome, selfWeight + "1e12}")),
             Catch::StartsWith("hs: param 'max_iterations' = 1000000000000 is out of range"));
  // beyond int64: out of range, not wrapped around
  CHECK_THAT(loadError(chain("{}", kDome, selfWeight + "18446744073709551615}")),
             Catch::StartsWith("hs: param 'max_iterations' = 1.84467e+19 is out of range"));
  // every Integer param the nodes narrow to an int is bounded by an int
  for (const NodeType* t : builtinRegistry().types())
    for (const ParamSpec& p : t->params)
      if (p.kind == ParamKind::Integer && p.name != "seed") {
        INFO(t->name << "." << p.name);
        REQUIRE(p.max);
        CHECK(*p.max <= 2147483647.0);
      }
}

TEST_CASE("a param that the chosen mode ignores is a located error naming the mode",
          "[nodes][hardening]") {
  CHECK(loadError(chain(R"({"points": [[0,0],[1,0],[0,1]]})", kDome)) ==
        "pts: param 'points' is used only with layout 'explicit'; here it would be ignored "
        "[/nodes/pts/params/points]");
  CHECK(loadError(chain(R"({"layout": "random", "nx": 5})", kDome)) ==
        "pts: param 'nx' is used only with layout 'grid' or 'jittered_grid'; here it would be "
        "ignored [/nodes/pts/params/nx]");
  CHECK(loadError(chain(R"({"layout": "grid", "jitter": 0.1})", kDome)) ==
        "pts: param 'jitter' is used only with layout 'jittered_grid'; here it would be ignored "
        "[/nodes/pts/params/jitter]");
  CHECK(loadError(chain("{}", R"({"mode": "constant", "phi": "x"})")) ==
        "w: param 'phi' is used only with mode 'stress_potential'; here it would be ignored "
        "[/nodes/w/params/phi]");
  CHECK(loadError(chain("{}", R"({"value": 1, "seed": 3})")) ==
        "w: param 'seed' is used only with mode 'random'; here it would be ignored "
        "[/nodes/w/params/seed]");
  // the mode that uses them: fine
  CHECK(loadError(chain(R"({"layout": "jittered_grid", "nx": 5, "jitter": 0.1, "seed": 2})",
                        R"({"mode": "random", "range": [0, 0.1], "seed": 3})")) == "no error");
  // --set / session set follow the same rule, with the node's other params as they are
  Graph g = loadString(chain("{}", kDome), "g.json");
  CHECK_THROWS_WITH(g.setParam("pts.n", 50),
                    Catch::Contains("param 'n' is used only with layout 'random'"));
  g.setParam("pts.layout", "random");
  g.setParam("pts.n", 50);
  CHECK(g.param("pts.n") == 50);
}

TEST_CASE("every example graph still validates under the unused-param rule", "[nodes][hardening]") {
  int graphs = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kGraphs)) {
    if (entry.path().extension() != ".json") continue;
    INFO(entry.path().string());
    CHECK_NOTHROW(load(entry.path().string()));
    ++graphs;
  }
  CHECK(graphs >= 5);
}

TEST_CASE("coordinates in messages are the shortest text that reads back", "[nodes][hardening]") {
  const std::string zero = R"({"mode": "constant", "value": 0})";
  CHECK_THAT(
      failureOf(chain(R"({"layout": "explicit", "points": [[0,0],[0.1,0],[0,1],[0.1,0]]})", zero)),
      Catch::EndsWith("duplicates at (0.1, 0) (while evaluating 'vault')"));
}
