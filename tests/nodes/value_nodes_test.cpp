// The value nodes (nodes/values/): each one's output against the value it was given or an
// exact formula, slider / choice checks as located errors, Expression's errors located at the
// formula, and a sweep over one Number that drives three nodes through param links.
#include <catch2/catch.hpp>
#include <vaultgraph/vaultgraph.hpp>

#include "graph_errors.hpp"

using namespace vaultgraph;
using nlohmann::json;
using vaultgraph::test::failureOf;

namespace {

std::string graphText(const std::string& nodes, const std::string& outputs) {
  return R"({"vaultgraph": 1, "nodes": {)" + nodes + R"(}, "outputs": {)" + outputs + "}}";
}

json valueOf(const std::string& nodes, const std::string& port) {
  Graph g = loadString(graphText(nodes, R"("out": ")" + port + "\""));
  return g.evaluate("out")->toJson();
}

/// The first load error of `text` as "POINTER: MESSAGE".
std::string loadError(const std::string& text) {
  try {
    loadString(text, "bad.json");
  } catch (const GraphError& e) {
    return e.diagnostics().at(0).pointer + ": " + e.diagnostics().at(0).message;
  }
  return "no error";
}

}  // namespace

TEST_CASE("value nodes: each outputs what it was given", "[nodes][values]") {
  CHECK(valueOf(R"("v": {"type": "Number", "params": {"value": 2.5}})", "v.value") == 2.5);
  CHECK(valueOf(R"("v": {"type": "Integer", "params": {"value": 7}})", "v.value") == 7);
  CHECK(valueOf(R"("v": {"type": "Toggle", "params": {"value": true}})", "v.value") == true);
  CHECK(valueOf(R"("v": {"type": "Text", "params": {"value": "abc"}})", "v.value") == "abc");
  CHECK(valueOf(R"("v": {"type": "Choice", "params": {"choices": ["a", "b"]}})", "v.value") == "a");
  CHECK(valueOf(R"("v": {"type": "Choice", "params": {"choices": ["a", "b"], "value": "b"}})",
                "v.value") == "b");
  CHECK(valueOf(R"("v": {"type": "Point", "params": {"x": 1.5, "y": -2}})", "v.point") ==
        json({1.5, -2.0}));
  CHECK(valueOf(R"("v": {"type": "NumberList", "params": {"values": [3, 1, 2]}})", "v.values") ==
        json({3.0, 1.0, 2.0}));
  CHECK(valueOf(R"("v": {"type": "Record", "params": {"template": {"a": ["$x", "$y", "$"]}},
                  "inputs": {"x": "x.value", "y": "y.value"}},
                  "x": {"type": "Number", "params": {"value": 4}},
                  "y": {"type": "Number", "params": {"value": -1}})",
                "v.record") == json({{"a", {4.0, -1.0, "$"}}}));
}

TEST_CASE("value nodes: NumberList ranges are x_k = start + k (stop - start)/(count - 1)",
          "[nodes][values]") {
  CHECK(valueOf(R"("v": {"type": "NumberList",
                  "params": {"mode": "range", "start": 0, "stop": 1, "count": 5}})",
                "v.values") == json({0.0, 0.25, 0.5, 0.75, 1.0}));
  CHECK(valueOf(R"("v": {"type": "NumberList",
                  "params": {"mode": "range", "start": 2, "stop": -4, "count": 4}})",
                "v.values") == json({2.0, 0.0, -2.0, -4.0}));
  CHECK(valueOf(R"("v": {"type": "NumberList",
                  "params": {"mode": "range", "start": 3, "stop": 9, "count": 1}})",
                "v.values") == json({3.0}));
  // 0.1 is not exact in binary: the last number is still `stop` itself
  json tenths = valueOf(R"("v": {"type": "NumberList",
                  "params": {"mode": "range", "start": 0, "stop": 0.3, "count": 4}})",
                        "v.values");
  CHECK(tenths[3] == 0.3);
  CHECK_THAT(loadError(graphText(R"("v": {"type": "NumberList",
                  "params": {"values": [1], "count": 3}})",
                                 R"("o": "v.values")")),
             Catch::Contains("/nodes/v/params/count: param 'count' is used only with mode "
                             "'range'"));
}

TEST_CASE("value nodes: Number / Integer sliders and Choice values are checked",
          "[nodes][values]") {
  CHECK(loadError(graphText(R"("v": {"type": "Number", "params": {"value": 12, "min": 0,
                  "max": 10}})",
                            R"("o": "v.value")")) ==
        "/nodes/v/params/value: param 'value' = 12.0 is outside [min, max] = [0.0, 10.0]");
  CHECK(loadError(graphText(R"("v": {"type": "Integer", "params": {"value": 1, "min": 5,
                  "max": 3}})",
                            R"("o": "v.value")")) ==
        "/nodes/v/params/max: param 'max' = 3 is below min = 5");
  CHECK_THAT(loadError(graphText(R"("v": {"type": "Number", "params": {"step": 0}})",
                                 R"("o": "v.value")")),
             Catch::Contains("param 'step' must be > 0"));
  CHECK(loadError(graphText(R"("v": {"type": "Choice", "params": {"choices": ["arch", "dome"],
                  "value": "doom"}})",
                            R"("o": "v.value")")) ==
        "/nodes/v/params/value: param 'value' = 'doom' is not one of 'arch', 'dome' (did you "
        "mean 'dome'?)");
  CHECK_THAT(loadError(graphText(R"("v": {"type": "Choice", "params": {"choices": ["a", "a"]}})",
                                 R"("o": "v.value")")),
             Catch::Contains("lists 'a' twice"));

  Graph g = loadString(graphText(R"("v": {"type": "Number", "params": {"value": 1, "min": 0,
                  "max": 10}})",
                                 R"("o": "v.value")"));
  CHECK_THROWS_WITH(g.setParam("v.value", 11.0), Catch::Contains("outside [min, max]"));
  CHECK_THROWS_WITH(g.setParam("v.max", 0.5), Catch::Contains("outside [min, max]"));
  g.setParam("v.value", 10.0);
  CHECK(g.evaluate("o")->toJson() == 10.0);
}

TEST_CASE("value nodes: a linked slider value out of [min, max] fails at evaluation",
          "[nodes][values]") {
  CHECK(failureOf(graphText(R"("a": {"type": "Number", "params": {"value": 20}},
      "v": {"type": "Number", "params": {"min": 0, "max": 10}, "inputs": {"value": "a.value"}})",
                            R"("o": "v.value")"),
                  "o") ==
        "v: Number failed: param 'value' = 20.0 is outside [min, max] = [0.0, 10.0] (while "
        "evaluating 'o')");
}

TEST_CASE("value nodes: Expression over named inputs, its errors located at the formula",
          "[nodes][values]") {
  const std::string inputs = R"("span": {"type": "Number", "params": {"value": 10}},
      "a": {"type": "Number", "params": {"value": 3}},
      "b": {"type": "Number", "params": {"value": 0.5}},)";
  CHECK(valueOf(inputs + R"("e": {"type": "Expression", "params": {"expression": "span/5 + a*b"},
      "inputs": {"span": "span.value", "a": "a.value", "b": "b.value"}})",
                "e.value") == 10.0 / 5 + 3 * 0.5);
  CHECK(valueOf(R"("e": {"type": "Expression", "params": {"expression": "2*_pi"}})", "e.value") ==
        Approx(2 * M_PI));

  CHECK(loadError(graphText(R"("e": {"type": "Expression", "params": {"expression": "1 +"}})",
                            R"("o": "e.value")"))
            .rfind("/nodes/e/params/expression: param 'expression' formula '1 +'", 0) == 0);

  Graph g = loadString(
      graphText(inputs + R"("e": {"type": "Expression", "params": {"expression": "span/c"},
      "inputs": {"span": "span.value"}})",
                R"("o": "e.value")"),
      "g.json");
  try {
    g.evaluate("o");
    FAIL("evaluated");
  } catch (const EvaluationError& e) {
    const Diagnostic& d = e.diagnostics().at(0);
    CHECK(d.pointer == "/nodes/e/params/expression");
    CHECK(d.at.line == 3);  // where "span/c" is
    CHECK_THAT(d.message, Catch::Contains("formula 'span/c'"));
    CHECK_THAT(d.message, Catch::Contains("its variables are span"));
  }
  CHECK_THAT(failureOf(graphText(inputs + R"x("e": {"type": "Expression",
      "params": {"expression": "a/(b-0.5)"}, "inputs": {"a": "a.value", "b": "b.value"}})x",
                                 R"("o": "e.value")"),
                       "o"),
             Catch::Contains("formula 'a/(b-0.5)' is not finite for a = 3, b = 0.5"));
  CHECK_THAT(loadError(graphText(R"("n": {"type": "PointSet"},
      "e": {"type": "Expression", "params": {"expression": "x"}, "inputs": {"x": "n.points"}})",
                                 R"("o": "e.value")")),
             Catch::Contains("type mismatch: input 'x' expects a Number, but 'n.points' is a "
                             "PointSet"));
}

TEST_CASE("value nodes: a sweep over one Number varies the three nodes it drives",
          "[nodes][values][sweep]") {
  const std::string text = graphText(R"(
      "n": {"type": "Number", "params": {"value": 1}},
      "twice": {"type": "Math", "params": {"op": "mul", "b": 2}, "inputs": {"a": "n.value"}},
      "square": {"type": "Expression", "params": {"expression": "n^2"},
                 "inputs": {"n": "n.value"}},
      "copy": {"type": "Number", "inputs": {"value": "n.value"}})",
                                     R"("t": "twice.value")");
  GraphSpec spec = parseGraph(text, "sweep.json", builtinRegistry());
  SweepSpec sweep;
  sweep.axes.push_back(parseAxis("n.value", "[1, 2, 3]", false));
  for (const char* m : {"t=twice.value:value", "s=square.value:value", "c=copy.value:value"})
    sweep.metrics.push_back(parseMetric(m));
  std::vector<std::vector<double>> rows;
  SweepOptions options;
  options.onResult = [&](const SweepResult& r) {
    REQUIRE(r.ok);
    rows.push_back(
        {r.metrics[0].get<double>(), r.metrics[1].get<double>(), r.metrics[2].get<double>()});
  };
  runSweep(spec, builtinRegistry(), sweep, sweepRows(sweep), options);
  CHECK(rows == std::vector<std::vector<double>>{{2, 1, 1}, {4, 4, 2}, {6, 9, 3}});
}

TEST_CASE("value nodes: a Record drives PointSet's domain param, a NumberList HeightSolve's loads",
          "[nodes][values]") {
  const std::string chain = R"(
      "w": {"type": "Weights", "params": {"mode": "stress_potential", "phi": "(x^2 + y^2)/2"},
            "inputs": {"points": "pts.points"}},
      "rt": {"type": "RegularTriangulate", "inputs": {"points": "pts.points", "weights": "w.weights"}},
      "dual": {"type": "PowerDual", "inputs": {"triangulation": "rt.triangulation"}},
      "fd": {"type": "ForceDensity", "inputs": {"dual": "dual.diagram"}},)";
  const std::string hs =
      R"("hs": {"type": "HeightSolve", "inputs": {"densities": "fd.densities"}})";
  Graph given = loadString(graphText(chain + R"(
      "pts": {"type": "PointSet", "params": {"layout": "grid", "nx": 7, "ny": 7,
                                             "domain": {"rectangle": [0, 0, 3, 2]}}},)" +
                                         hs,
                                     R"("vault": "hs.network")"));
  Graph linked = loadString(graphText(chain + R"(
      "a": {"type": "Number", "params": {"value": 3}},
      "r": {"type": "Record", "params": {"template": {"rectangle": [0, 0, "$a", 2]}},
            "inputs": {"a": "a.value"}},
      "pts": {"type": "PointSet", "params": {"layout": "grid", "nx": 7, "ny": 7},
              "inputs": {"domain": "r.record"}},)" +
                                          hs,
                                      R"("vault": "hs.network")"));
  CHECK(linked.spec().findNode("pts")->paramLinks.count("domain") == 1);
  CHECK(linked.evaluate("vault")->toJson() == given.evaluate("vault")->toJson());
  CHECK(loadError(graphText(chain + R"(
      "r": {"type": "Record", "params": {"template": {"rectangle": [0, 0, 1, 1]}}},
      "pts": {"type": "PointSet", "params": {"domain": {"rectangle": [0, 0, 1, 1]}},
              "inputs": {"domain": "r.record"}},)" +
                                hs,
                            R"("vault": "hs.network")"))
            .find("/nodes/pts/inputs/domain") != std::string::npos);
  const std::string pts = R"(
      "pts": {"type": "PointSet", "params": {"layout": "grid", "nx": 7, "ny": 7}},)";
  Graph list = loadString(graphText(chain + pts + R"(
      "l": {"type": "NumberList", "params": {"mode": "range", "start": 1, "stop": 1, "count": 49}},
      "hs": {"type": "HeightSolve", "inputs": {"densities": "fd.densities", "loads": "l.values"}})",
                                    R"("vault": "hs.network")"));
  CHECK(list.spec().findNode("hs")->inputs.count("loads") == 1);
}

TEST_CASE("value nodes: an unknown name on Math suggests its input-and-param b once",
          "[nodes][values]") {
  // Math's b is both an input and a param: the suggestion names it once
  CHECK(loadError(graphText(R"("n": {"type": "Number", "params": {"value": 1}},
      "m": {"type": "Math", "inputs": {"a": "n.value", "bb": "n.value"}})",
                            R"("out": "m.value")")) ==
        "/nodes/m/inputs/bb: unknown input or param 'bb' of Math (did you mean 'b', 'a' or 'op'?)");
}
