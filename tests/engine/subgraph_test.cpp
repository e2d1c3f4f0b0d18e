// Graphs as nodes ("type": "Graph"): flattening, shared cache entries between instances,
// laziness and early cut-off through sub-graphs (by the engine's counters), settable inputs,
// errors located in both files, recursion, and an edited sub-graph seen on reload.
#include <unistd.h>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "test_nodes.hpp"
#include "vaultgraph/engine/graph_description.hpp"

using namespace vaultgraph;
using vaultgraph::test::testRegistry;
namespace fs = std::filesystem;

namespace {

// The sub-graph: x (Source) -> plus (Add, offset 1) -> down (Floor) -> out (Add);
// input "x" is x.value, outputs "sum" (plus.sum) and "floor" (out.sum).
const char* kSub = R"({
  "vaultgraph": 1,
  "inputs": {"x": {"param": "x.value", "doc": "the input"},
             "offset": {"param": "plus.offset"}},
  "nodes": {
    "x": {"type": "Source", "params": {"value": 1}},
    "plus": {"type": "Add", "inputs": {"a": "x.value"}, "params": {"offset": 1}},
    "down": {"type": "Floor", "inputs": {"x": "plus.sum"}},
    "out": {"type": "Add", "inputs": {"a": "down.value"}}
  },
  "outputs": {"sum": "plus.sum", "floor": "out.sum"}
})";

// Two identical instances p and q, a third r with another x, and a node of the outer graph.
const char* kOuter = R"({
  "vaultgraph": 1,
  "nodes": {
    "p": {"type": "Graph", "params": {"file": "lib/sub.json", "x": 2}},
    "q": {"type": "Graph", "params": {"file": "lib/sub.json", "x": 2}},
    "r": {"type": "Graph", "params": {"file": "lib/sub.json", "x": 5}},
    "total": {"type": "Add", "inputs": {"a": "p.sum", "b": "r.floor"}}
  },
  "outputs": {"total": "total.sum", "q": "q.sum", "r": "r.sum"}
})";

struct Files {
  fs::path dir = fs::temp_directory_path() / ("vaultgraph-subgraph-" + std::to_string(::getpid()));
  Files() { fs::create_directories(dir / "lib"); }
  ~Files() { fs::remove_all(dir); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  }
};

double number(const ValuePtr& v) {
  return dynamic_cast<const NumberValue&>(*v).value;
}
std::size_t evals(const Graph& g, const std::string& id) {
  return g.stats().nodes.at(id).evaluations;
}
std::size_t hits(const Graph& g, const std::string& id) {
  return g.stats().nodes.at(id).cacheHits;
}

std::string errorsOf(const std::string& path) {
  try {
    loadGraphFile(path, testRegistry());
  } catch (const GraphError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("sub-graph: flattened, instance values set, identical instances share the cache",
          "[engine][subgraph]") {
  Files f;
  f.write("lib/sub.json", kSub);
  Graph g = Graph::fromFile(f.write("outer.json", kOuter), testRegistry());
  CHECK(g.spec().findNode("p/plus"));
  CHECK(g.spec().nodes.size() == 13);  // 3 instances x 4 nodes + total
  // p.sum = 2 + 1; r.floor = floor(5 + 1) + 0; total = 3 + 6
  CHECK(number(g.evaluate("total")) == 9);
  CHECK(evals(g, "p/plus") == 1);
  CHECK(number(g.evaluate("q")) == 3);
  // q's nodes have p's keys (same type, params and inputs): cache hits, no compute.
  CHECK(evals(g, "q/x") == 0);
  CHECK(evals(g, "q/plus") == 0);
  CHECK(hits(g, "q/plus") == 1);
  // A sub-graph input is a param under the instance's name.
  CHECK(g.param("r.x") == 5.0);
  CHECK(g.param("r/x.value") == 5.0);
  CHECK(g.spec().resolveParamAddress("r.offset") == "r/plus.offset");
  CHECK(number(g.evaluate("r.sum")) == 6);  // "INSTANCE.OUTPUT" works as a port name
}

TEST_CASE("sub-graph: laziness and early cut-off through a sub-graph, by counters",
          "[engine][subgraph]") {
  Files f;
  f.write("lib/sub.json", kSub);
  Graph g = Graph::fromFile(f.write("outer.json", kOuter), testRegistry());
  g.evaluateAll();
  g.resetStats();

  g.setParam("r.x", 5.5);  // r.floor: floor(6.5) = 6 as before
  CHECK(number(g.evaluate("total")) == 9);
  CHECK(evals(g, "r/x") == 1);
  CHECK(evals(g, "r/plus") == 1);
  CHECK(evals(g, "r/down") == 1);
  CHECK(evals(g, "r/out") == 0);  // early cut-off: down's output hashes as before
  CHECK(hits(g, "r/out") == 1);
  CHECK(evals(g, "total") == 0);
  for (const char* id : {"p/x", "p/plus", "q/x", "q/plus"}) {  // other instances: untouched
    CHECK(evals(g, id) == 0);
    CHECK(hits(g, id) == 0);
  }

  g.setParam("r.x", 7);  // floor(8) = 8: total runs again
  CHECK(number(g.evaluate("total")) == 11);
  CHECK(evals(g, "r/out") == 1);
  CHECK(evals(g, "total") == 1);
  g.setParam("r.x", 5);  // back: every key is cached
  g.resetStats();
  CHECK(number(g.evaluate("total")) == 9);
  CHECK(evals(g, "r/x") == 0);
  CHECK(evals(g, "total") == 0);
}

TEST_CASE("sub-graph: a file that includes itself, directly or not, is an error",
          "[engine][subgraph]") {
  Files f;
  const std::string self = f.write("self.json", R"({"vaultgraph": 1, "nodes": {
    "me": {"type": "Graph", "params": {"file": "self.json"}}}, "outputs": {}})");
  CHECK_THAT(errorsOf(self),
             Catch::Contains("self.json:2:48: error: graph 'self.json' includes itself: "
                             "self.json -> self.json [node 'me' at /nodes/me/params/file]"));
  f.write("b.json", R"({"vaultgraph": 1, "nodes": {
    "a": {"type": "Graph", "params": {"file": "a.json"}}}, "outputs": {}})");
  const std::string a = f.write("a.json", R"({"vaultgraph": 1, "nodes": {
    "b": {"type": "Graph", "params": {"file": "b.json"}}}, "outputs": {}})");
  const std::string message = errorsOf(a);
  CHECK_THAT(message, Catch::Contains("b.json:2:47: error: graph 'a.json' includes itself: "
                                      "a.json -> b.json -> a.json"));
  CHECK_THAT(message, Catch::Contains("in graph included from " + a + ":2:10 [node 'b']"));
}

TEST_CASE("sub-graph: errors inside name both files", "[engine][subgraph]") {
  Files f;
  // a misspelt param (a validation error); once fixed, a node that fails (evaluation)
  std::string bad = R"({
  "vaultgraph": 1,
  "nodes": {
    "x": {"type": "Source", "params": {"valeu": 1}},
    "boom": {"type": "Fail", "inputs": {"x": "x.value"}, "params": {"fail": true}}
  },
  "outputs": {"boom": "boom.value"}
})";
  f.write("lib/bad.json", bad);
  const std::string outer = f.write("outer.json", R"({
  "vaultgraph": 1,
  "nodes": {
    "inst": {"type": "Graph", "params": {"file": "lib/bad.json"}}
  },
  "outputs": {"o": "inst.boom"}
})");
  // validation: the inner FILE:LINE:COL, then where the outer file includes it
  const std::string inner = (f.dir / "lib/bad.json").string();
  CHECK_THAT(errorsOf(outer),
             Catch::Contains(inner +
                             ":4:49: error: unknown param 'valeu' of Source (did you "
                             "mean 'value'?) (in graph included from " +
                             outer + ":4:13 [node 'inst']) [node 'inst/x' at " +
                             "/nodes/x/params/valeu]"));

  // evaluation: the failing inner node at its place in the inner file
  f.write("lib/bad.json", bad.replace(bad.find("valeu"), 5, "value"));
  Graph g = Graph::fromFile(outer, testRegistry());
  try {
    g.evaluate("o");
    FAIL("no error");
  } catch (const EvaluationError& e) {
    const Diagnostic& d = e.diagnostics().front();
    CHECK(d.at.file == inner);
    CHECK(d.at.line == 5);
    CHECK(d.node == "inst/boom");
    CHECK_THAT(d.message,
               Catch::Contains("(in graph included from " + outer + ":4:13 [node 'inst'])"));
  }

  // names the outer file checks: unknown inputs and outputs of the sub-graph
  const std::string names = f.write("names.json", R"({
  "vaultgraph": 1,
  "nodes": {
    "s": {"type": "Graph", "params": {"file": "lib/sub.json", "y": 1}},
    "t": {"type": "Add", "inputs": {"a": "s.summ"}}
  },
  "outputs": {}
})");
  f.write("lib/sub.json", kSub);
  const std::string m = errorsOf(names);
  CHECK_THAT(m, Catch::Contains("names.json:4:68: error: unknown input 'y' of graph "
                                "'lib/sub.json' (did you mean 'x'?)"));
  CHECK_THAT(m, Catch::Contains("names.json:5:42: error: input 'a' links to 's.summ', but graph "
                                "'lib/sub.json' (node 's') has no output 'summ' (did you mean "
                                "'sum'?)"));
}

TEST_CASE("sub-graph: an edited sub-graph is seen on reload", "[engine][subgraph]") {
  Files f;
  f.write("lib/sub.json", kSub);
  Graph g = Graph::fromFile(f.write("outer.json", kOuter), testRegistry());
  CHECK(number(g.evaluate("total")) == 9);
  std::string edited = kSub;
  edited.replace(edited.find("\"offset\": 1}"), 12, "\"offset\": 2}");
  f.write("lib/sub.json", edited);
  g.resetStats();
  g.reload();
  // p.sum = 2 + 2; r.floor = floor(5 + 2) = 7
  CHECK(number(g.evaluate("total")) == 11);
  CHECK(evals(g, "p/x") == 0);  // unchanged nodes of the sub-graph stay cached
  CHECK(evals(g, "p/plus") == 1);
}

TEST_CASE("sub-graph: a sweep varies a sub-graph input", "[engine][subgraph]") {
  Files f;
  f.write("lib/sub.json", kSub);
  GraphSpec spec = loadGraphFile(f.write("outer.json", kOuter), testRegistry());
  SweepSpec s;
  s.axes.push_back(parseAxis("r.x", "[5, 7]", false));
  s.metrics.push_back(parseMetric("total=total.sum"));
  checkSweep(s, spec);
  std::vector<double> totals;
  SweepOptions options;
  options.onResult = [&](const SweepResult& r) { totals.push_back(r.metrics.at(0).get<double>()); };
  runSweep(spec, testRegistry(), s, sweepRows(s), options);
  CHECK(totals == std::vector<double>{9, 11});
}

TEST_CASE("sub-graph: an input linked to an outer output drives the sub-graph's param",
          "[engine][subgraph]") {
  Files f;
  f.write("lib/sub.json", kSub);
  const std::string outer = f.write("linked.json", R"({
  "vaultgraph": 1,
  "nodes": {
    "n": {"type": "Source", "params": {"value": 4}},
    "p": {"type": "Graph", "params": {"file": "lib/sub.json"}, "inputs": {"x": "n.value"}},
    "q": {"type": "Graph", "params": {"file": "lib/sub.json"}, "inputs": {"x": "p.sum"}}
  },
  "outputs": {"p": "p.sum", "q": "q.sum"}
})");
  Graph g = Graph::fromFile(outer, testRegistry());
  CHECK(number(g.evaluate("p")) == 5);  // 4 + 1
  CHECK(number(g.evaluate("q")) == 6);  // (4 + 1) + 1: an instance's output into another's input
  g.resetStats();
  g.setParam("n.value", 10);
  CHECK(number(g.evaluate("q")) == 12);
  CHECK(evals(g, "p/x") == 1);
  bool sawLinked = false;
  const nlohmann::json described = describeGraph(g);
  for (const nlohmann::json& input : described["inputs"])
    if (input["address"] == "p.x") {
      sawLinked = true;
      CHECK(input["linked_from"] == "n.value");  // what a UI needs to grey the control out
      CHECK(input["value"].is_null());
    }
  CHECK(sawLinked);
  CHECK_THROWS_WITH(g.setParam("p.x", 1), Catch::Contains("is driven by the link 'n.value'"));

  const std::string bad = f.write("bad_link.json", R"({
  "vaultgraph": 1,
  "nodes": {
    "p": {"type": "Graph", "params": {"file": "lib/sub.json", "x": 1}, "inputs": {"x": "m.value"}}
  },
  "outputs": {}
})");
  CHECK_THAT(errorsOf(bad), Catch::Contains("bad_link.json:4:88: error: input 'x' is both given in "
                                            "\"params\" and linked in \"inputs\": keep one"));
  f.write("bad_link.json", R"({
  "vaultgraph": 1,
  "nodes": {
    "p": {"type": "Graph", "params": {"file": "lib/sub.json"}, "inputs": {"x": "m.value"}}
  },
  "outputs": {}
})");
  CHECK_THAT(errorsOf(bad), Catch::Contains("bad_link.json:4:80: error: param 'value' links to "
                                            "missing node 'm'"));
}
