// Params driven by links (`"inputs": {"PARAM": "node.port"}`): the type rules as located
// validation errors, the integral / range / choice checks at evaluation, and laziness through
// links proven with the engine's counters (cone re-runs, cache hits, early cut-off).
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "test_nodes.hpp"

using namespace vaultgraph;
using vaultgraph::test::evals;
using vaultgraph::test::hits;
using vaultgraph::test::number;
using vaultgraph::test::testRegistry;

namespace {

/// The graph {"nodes": {NODES}, "outputs": {OUTPUTS}}.
std::string graphText(const std::string& nodes, const std::string& outputs = "") {
  return R"({"vaultgraph": 1, "nodes": {)" + nodes + R"(}, "outputs": {)" + outputs + "}}";
}

std::vector<Diagnostic> loadErrors(const std::string& text) {
  try {
    Graph::fromString(text, testRegistry(), "g.json");
  } catch (const GraphError& e) {
    return e.diagnostics();
  }
  return {};
}

/// The one diagnostic of loading `text`, its position checked: the text at LINE:COL (1-based,
/// columns count bytes) starts with `startsWith`.
Diagnostic oneError(const std::string& text, const std::string& startsWith) {
  std::vector<Diagnostic> d = loadErrors(text);
  REQUIRE(d.size() == 1);
  std::size_t offset = 0;
  for (int line = 1; line < d[0].at.line; ++line)
    offset = text.find('\n', offset) + 1;
  offset += std::size_t(d[0].at.col - 1);
  CHECK(text.substr(offset, startsWith.size()) == startsWith);
  return d[0];
}

}  // namespace

TEST_CASE("param links: each type mismatch is a located validation error", "[engine][links]") {
  struct Case {
    const char* consumer;  // a node "c" linking param P from "v.PORT"
    const char* message;
  };
  const Case cases[] = {
      {R"("c": {"type": "Source", "inputs": {"value": "v.text"}})",
       "type mismatch: param 'value' (number) can be driven by a Number or an Integer, but "
       "'v.text' is a String"},
      {R"("c": {"type": "Source", "inputs": {"count": "v.flag"}})",
       "param 'count' (integer) can be driven by a Number or an Integer, but 'v.flag' is a Bool"},
      {R"("c": {"type": "Values", "inputs": {"flag": "v.integer"}})",
       "param 'flag' (bool) can be driven by a Bool, but 'v.integer' is a Integer"},
      {R"("c": {"type": "Source", "inputs": {"mode": "v.list"}})",
       "param 'mode' (enum) can be driven by a String, but 'v.list' is a NumberList"},
      {R"("c": {"type": "ReadFile", "inputs": {"file": "v.record"}})",
       "param 'file' (path) can be driven by a String, but 'v.record' is a Record"},
      {R"("c": {"type": "Values", "inputs": {"list": "v.text"}})",
       "param 'list' (number list) can be driven by a NumberList, but 'v.text' is a String"},
      {R"("c": {"type": "Source", "inputs": {"spec": "v.blob"}})",
       "param 'spec' (json) can be driven by a Number, an Integer, a Bool, a String, a "
       "NumberList, a Point or a Record, but 'v.blob' is a Blob"},
  };
  for (const Case& c : cases) {
    INFO(c.consumer);
    const std::string text = graphText(R"("v": {"type": "Values"}, )" + std::string(c.consumer));
    const std::string link = text.substr(text.find("\"v.", text.find("\"c\"")));
    Diagnostic d = oneError(text, link.substr(0, link.find('"', 1) + 1));
    CHECK_THAT(d.message, Catch::Contains(c.message));
    CHECK(d.node == "c");
    CHECK(d.pointer.rfind("/nodes/c/inputs/", 0) == 0);
  }
}

TEST_CASE("param links: every JSON-like type drives a json param, numbers drive integers",
          "[engine][links]") {
  for (const char* port : {"flag", "text", "list", "record", "integer"}) {
    INFO(port);
    const std::string text =
        graphText(R"("v": {"type": "Values"}, "c": {"type": "Source", "inputs": {"spec": "v.)" +
                  std::string(port) + R"("}})");
    CHECK(loadErrors(text).empty());
  }
  CHECK(loadErrors(graphText(R"("v": {"type": "Values"},
      "c": {"type": "Source", "inputs": {"count": "v.integer", "value": "v.integer"}})"))
            .empty());
}

TEST_CASE("param links: a name in both params and inputs, a blocked param, unknown names",
          "[engine][links]") {
  Diagnostic both = oneError(graphText(R"("a": {"type": "Source"},
      "c": {"type": "Source", "params": {"value": 1}, "inputs": {"value": "a.value"}})"),
                             "\"a.value\"");
  CHECK_THAT(both.message, Catch::Contains("param 'value' is both given in \"params\" and "
                                           "linked in \"inputs\""));
  CHECK(both.pointer == "/nodes/c/inputs/value");

  Diagnostic locked = oneError(graphText(R"("a": {"type": "Source"},
      "c": {"type": "Values", "inputs": {"locked": "a.value"}})"),
                               "\"a.value\"");
  CHECK_THAT(locked.message,
             Catch::Contains("param 'locked' of Values cannot be linked: it is a test of"));

  Diagnostic unknown = oneError(graphText(R"("a": {"type": "Source"},
      "c": {"type": "Source", "inputs": {"valeu": "a.value"}})"),
                                "\"a.value\"");
  CHECK_THAT(unknown.message, Catch::Contains("unknown input or param 'valeu' of Source (did you "
                                              "mean 'value'?)"));

  Diagnostic port = oneError(graphText(R"("a": {"type": "Source"},
      "c": {"type": "Source", "inputs": {"value": "a.valu"}})"),
                             "\"a.valu\"");
  CHECK_THAT(port.message, Catch::Contains("param 'value' links to 'a.valu', but Source 'a' has "
                                           "no output 'valu'"));
}

TEST_CASE("param links: a cycle through param links is an error", "[engine][links]") {
  std::vector<Diagnostic> d = loadErrors(graphText(R"(
      "x": {"type": "Source", "inputs": {"value": "y.sum"}},
      "y": {"type": "Add", "inputs": {"a": "x.value"}})"));
  REQUIRE(d.size() == 1);
  CHECK_THAT(d[0].message, Catch::Contains("cycle: "));
}

TEST_CASE(
    "param links: a linked value not integral, out of range or not a choice fails "
    "evaluation naming param, link, value and range",
    "[engine][links]") {
  struct Case {
    const char* nodes;
    const char* message;
  };
  const Case cases[] = {
      {R"("a": {"type": "Source", "params": {"value": 2.5}},
          "c": {"type": "Source", "inputs": {"count": "a.value"}})",
       "param 'count' (linked from 'a.value') expects an integer, found a number (2.5) (range "
       "[0, 100])"},
      {R"("a": {"type": "Source", "params": {"value": 101}},
          "c": {"type": "Source", "inputs": {"count": "a.value"}})",
       "param 'count' (linked from 'a.value') = 101 is out of range [0, 100]"},
      {R"("a": {"type": "Values", "params": {"text": "fnacy"}},
          "c": {"type": "Source", "inputs": {"mode": "a.text"}})",
       "param 'mode' (linked from 'a.text') = 'fnacy' is not one of 'plain', 'fancy' (did you "
       "mean 'fancy'?)"},
  };
  for (const Case& c : cases) {
    INFO(c.nodes);
    Graph g = Graph::fromString(graphText(c.nodes, R"("out": "c.value")"), testRegistry());
    try {
      g.evaluate("out");
      FAIL("evaluated");
    } catch (const EvaluationError& e) {
      REQUIRE(e.diagnostics().size() == 1);
      const Diagnostic& d = e.diagnostics()[0];
      CHECK_THAT(d.message, Catch::Contains(c.message));
      CHECK(d.node == "c");
      CHECK(d.pointer.rfind("/nodes/c/inputs/", 0) == 0);
    }
    CHECK(evals(g, "c") == 0);  // the compute never saw the bad value
  }
}

TEST_CASE("param links: a change re-runs the cone, setting it back is all cache hits",
          "[engine][links]") {
  Graph g = Graph::fromString(graphText(R"(
      "a": {"type": "Source", "params": {"value": 2}},
      "b": {"type": "Source", "inputs": {"value": "a.value"}},
      "c": {"type": "Add", "inputs": {"a": "b.value"}, "params": {"offset": 1}},
      "d": {"type": "Source", "params": {"value": 7}})",
                                        R"("c": "c.sum", "d": "d.value")"),
                              testRegistry());
  CHECK(number(g.evaluate("c")) == 3);
  g.evaluate("d");
  g.setParam("a.value", 5.0);
  CHECK(number(g.evaluate("c")) == 6);
  g.evaluate("d");
  CHECK(evals(g, "a") == 2);
  CHECK(evals(g, "b") == 2);
  CHECK(evals(g, "c") == 2);
  CHECK(evals(g, "d") == 1);
  g.setParam("a.value", 2.0);
  CHECK(number(g.evaluate("c")) == 3);
  CHECK(evals(g, "b") == 2);
  CHECK(hits(g, "a") == 1);
  CHECK(hits(g, "b") == 1);
  CHECK(hits(g, "c") == 1);
}

TEST_CASE("param links: early cut-off holds through a link whose value did not change",
          "[engine][links]") {
  Graph g = Graph::fromString(graphText(R"(
      "a": {"type": "Source", "params": {"value": 1.25}},
      "f": {"type": "Floor", "inputs": {"x": "a.value"}},
      "b": {"type": "Source", "inputs": {"count": "f.value"}},
      "c": {"type": "Add", "inputs": {"a": "b.value"}})",
                                        R"("c": "c.sum")"),
                              testRegistry());
  g.evaluate("c");
  g.setParam("a.value", 1.75);  // floor still 1
  g.evaluate("c");
  CHECK(evals(g, "f") == 2);
  CHECK(evals(g, "b") == 1);
  CHECK(evals(g, "c") == 1);
  CHECK(hits(g, "b") == 1);
}

TEST_CASE("param links: the linked value is part of the key (same params, other link value)",
          "[engine][links]") {
  auto cache = std::make_shared<Cache>();
  const std::string nodes = R"("a": {"type": "Source", "params": {"value": A}},
      "b": {"type": "Source", "inputs": {"value": "a.value"}})";
  auto with = [&](const char* a) {
    std::string t = nodes;
    t.replace(t.find('A'), 1, a);
    return Graph::fromString(graphText(t, R"("b": "b.value")"), testRegistry(), "g", {cache});
  };
  Graph g1 = with("1");
  Graph g2 = with("2");
  CHECK(number(g1.evaluate("b")) == 1);
  CHECK(number(g2.evaluate("b")) == 2);
  CHECK(evals(g2, "b") == 1);
}

TEST_CASE("param links: a linked param cannot be set or swept", "[engine][links]") {
  Graph g = Graph::fromString(graphText(R"("a": {"type": "Source"},
      "b": {"type": "Source", "inputs": {"value": "a.value"}})"),
                              testRegistry());
  try {
    g.setParam("b.value", 3.0);
    FAIL("set");
  } catch (const GraphError& e) {
    CHECK_THAT(e.diagnostics()[0].message,
               Catch::Contains("param 'value' is driven by the link 'a.value'"));
    CHECK(e.diagnostics()[0].pointer == "/nodes/b/inputs/value");
  }
  SweepSpec sweep;
  sweep.axes.push_back(parseAxis("b.value", "1:2:2", false));
  CHECK_THROWS_WITH(checkSweep(sweep, g.spec()), Catch::Contains("driven by the link"));
}

TEST_CASE("param links: a linked path's file bytes are part of the key (edit seen on reload)",
          "[engine][links]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "vaultgraph_param_link_path";
  fs::create_directories(dir);
  std::ofstream(dir / "data.txt") << "one";
  std::ofstream(dir / "g.json") << graphText(R"("name": {"type": "Values", "params": {"text":
      "data.txt"}}, "r": {"type": "ReadFile", "inputs": {"file": "name.text"}})",
                                             R"("text": "r.text")");
  Graph g = Graph::fromFile((dir / "g.json").string(), testRegistry());
  CHECK(g.evaluate("text")->toJson() == "one");
  std::ofstream(dir / "data.txt") << "two";
  g.reload();
  CHECK(g.evaluate("text")->toJson() == "two");
  CHECK(evals(g, "r") == 2);
  g.setParam("name.text", "missing.txt");
  CHECK_THROWS_WITH(g.evaluate("text"),
                    Catch::Contains("param 'file' (linked from 'name.text') names a file that"));
  fs::remove_all(dir);
}
