// Evaluation semantics, proven with the engine's own counters: demand-driven pulls, exact
// downstream-cone invalidation, early cut-off, cache hits on old keys, the LRU budget,
// failures that stay local, cancellation, reload, determinism.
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

// a -> b -> c (chain) and a separate d -> e; out: c, e, and the floor node f of b.
const char* kChain = R"({
  "vaultgraph": 1,
  "nodes": {
    "a": {"type": "Source", "params": {"value": 1.25}},
    "b": {"type": "Add", "inputs": {"a": "a.value"}, "params": {"offset": 1}},
    "c": {"type": "Add", "inputs": {"a": "b.sum"}},
    "f": {"type": "Floor", "inputs": {"x": "b.sum"}},
    "g": {"type": "Add", "inputs": {"a": "f.value"}},
    "d": {"type": "Source", "params": {"value": 5}},
    "e": {"type": "Add", "inputs": {"a": "d.value", "b": "a.value"}}
  },
  "outputs": {"c": "c.sum", "e": "e.sum", "g": "g.sum"}
})";

}  // namespace

TEST_CASE("evaluator: only the upstream cone of a requested output runs", "[engine]") {
  Graph g = Graph::fromString(kChain, testRegistry());
  CHECK(number(g.evaluate("c")) == Approx(2.25));
  CHECK(evals(g, "a") == 1);
  CHECK(evals(g, "b") == 1);
  CHECK(evals(g, "c") == 1);
  CHECK(evals(g, "d") == 0);
  CHECK(evals(g, "e") == 0);
  CHECK(evals(g, "f") == 0);
}

TEST_CASE("evaluator: a second pull of a clean output runs nothing", "[engine]") {
  Graph g = Graph::fromString(kChain, testRegistry());
  g.evaluateAll();
  g.resetStats();
  auto results = g.evaluateAll();
  for (const auto& [id, s] : g.stats().nodes)
    CHECK(s.evaluations == 0);
  CHECK(number(results[0].value) == Approx(2.25));
}

TEST_CASE("evaluator: changing a param recomputes exactly its downstream cone", "[engine]") {
  Graph g = Graph::fromString(kChain, testRegistry());
  g.evaluateAll();
  g.resetStats();
  g.setParam("d.value", 7);
  g.evaluateAll();
  CHECK(evals(g, "d") == 1);
  CHECK(evals(g, "e") == 1);
  for (const char* id : {"a", "b", "c", "f", "g"})
    CHECK(evals(g, id) == 0);
  CHECK(number(g.evaluate("e")) == Approx(8.25));
}

TEST_CASE("evaluator: early cut-off stops propagation when an output hashes equal", "[engine]") {
  Graph g = Graph::fromString(kChain, testRegistry());
  g.evaluateAll();
  g.resetStats();
  g.setParam("a.value", 1.5);  // b = 2.5: floor unchanged (2)
  g.evaluate("g");
  CHECK(evals(g, "a") == 1);
  CHECK(evals(g, "b") == 1);
  CHECK(evals(g, "f") == 1);
  CHECK(evals(g, "g") == 0);  // f's output hashes equal to before
  CHECK(hits(g, "g") == 1);
  g.setParam("a.value", 3.5);  // floor changes
  CHECK(number(g.evaluate("g")) == Approx(4));
  CHECK(evals(g, "g") == 1);
}

TEST_CASE("evaluator: without a content hash there is no early cut-off", "[engine]") {
  Graph g = Graph::fromString(R"({"vaultgraph": 1, "nodes": {
      "a": {"type": "Source", "params": {"value": 1.25}},
      "o": {"type": "Opaque", "inputs": {"x": "a.value"}},
      "z": {"type": "Add", "inputs": {"a": "o.value"}}},
    "outputs": {"z": "z.sum"}})",
                              testRegistry());
  g.evaluate("z");
  g.setParam("a.value", 1.5);
  g.evaluate("z");
  CHECK(evals(g, "z") == 2);
}

TEST_CASE("evaluator: setting a param back to an old value is a cache hit", "[engine]") {
  Graph g = Graph::fromString(kChain, testRegistry());
  g.evaluate("c");
  g.setParam("a.value", 10);
  CHECK(number(g.evaluate("c")) == Approx(11));
  g.resetStats();
  g.setParam("a.value", 1.25);
  CHECK(number(g.evaluate("c")) == Approx(2.25));
  for (const char* id : {"a", "b", "c"}) {
    CHECK(evals(g, id) == 0);
    CHECK(hits(g, id) >= 1);
  }
}

TEST_CASE("evaluator: setting a param to its current value invalidates nothing", "[engine]") {
  Graph g = Graph::fromString(kChain, testRegistry());
  g.evaluate("c");
  g.resetStats();
  g.setParam("a.value", 1.25);
  g.setParam("b.offset", 1);  // an integer given for a number: same canonical value
  g.evaluate("c");
  for (const auto& [id, s] : g.stats().nodes) {
    CHECK(s.evaluations == 0);
    CHECK(s.cacheHits <= 1);
  }
}

TEST_CASE("evaluator: any node output can be evaluated as node.port", "[engine]") {
  Graph g = Graph::fromString(R"({"vaultgraph": 1, "nodes": {
      "a": {"type": "Source", "params": {"value": 2.75}},
      "s": {"type": "Split", "inputs": {"x": "a.value"}}},
    "outputs": {"i": "s.int_part"}})",
                              testRegistry());
  CHECK(number(g.evaluate("s.frac_part")) == Approx(0.75));
  CHECK(number(g.evaluate("i")) == Approx(2));
  CHECK(evals(g, "s") == 1);  // one compute serves both ports
  CHECK_THROWS_AS(g.evaluate("s.nope"), GraphError);
  CHECK_THROWS_AS(g.evaluate("nope"), GraphError);
  CHECK_THROWS_AS(g.evaluate("zz.value"), GraphError);
}

TEST_CASE("evaluator: the LRU budget evicts least recently used values", "[engine]") {
  auto cache = std::make_shared<Cache>(250);
  Graph g = Graph::fromString(R"({"vaultgraph": 1, "nodes": {
      "x": {"type": "Blob", "params": {"bytes": 100, "tag": 1}},
      "y": {"type": "Blob", "params": {"bytes": 100, "tag": 2}},
      "z": {"type": "Blob", "params": {"bytes": 100, "tag": 3}},
      "huge": {"type": "Blob", "params": {"bytes": 1000}}},
    "outputs": {"x": "x.blob", "y": "y.blob", "z": "z.blob", "huge": "huge.blob"}})",
                              testRegistry(), "<lru>", {cache});
  g.evaluate("x");
  g.evaluate("y");
  CHECK(cache->stats().entries == 2);
  g.evaluate("x");  // x is now the most recently used
  g.evaluate("z");  // over budget: y goes
  CacheStats s = cache->stats();
  CHECK(s.entries == 2);
  CHECK(s.bytes <= 250);
  CHECK(s.evictions == 1);
  g.evaluate("x");
  CHECK(evals(g, "x") == 1);  // still cached
  g.evaluate("y");
  CHECK(evals(g, "y") == 2);  // evicted, recomputed
  g.evaluate("huge");         // larger than the whole budget: returned, never kept
  CHECK(cache->stats().bytes <= 250);
  g.evaluate("huge");
  CHECK(evals(g, "huge") == 2);
}

TEST_CASE("evaluator: the cache keeps the last values of a slider, evicting its least recent",
          "[engine]") {
  // a studio moves x.tag through 12 values: the cache keeps x's last 4 (history 4), by
  // recency of use, and y's one value throughout (another node, not counted in x's history)
  auto cache = std::make_shared<Cache>(std::size_t(1) << 30, 4);
  Graph g = Graph::fromString(R"({"vaultgraph": 1, "nodes": {
      "x": {"type": "Blob", "params": {"bytes": 100, "tag": 0}},
      "y": {"type": "Blob", "params": {"bytes": 100, "tag": 100}}},
    "outputs": {"x": "x.blob", "y": "y.blob"}})",
                              testRegistry(), "<history>", {cache});
  g.evaluate("y");
  for (int tag = 0; tag < 12; ++tag) {
    g.setParam("x.tag", tag);
    g.evaluate("x");
  }
  CHECK(evals(g, "x") == 12);
  CacheStats s = cache->stats();
  CHECK(s.history == 4);
  CHECK(s.entries == 5);  // x's tags 8..11 and y
  CHECK(s.evictions == 8);
  // the last 4 values come back from the cache, y too
  for (int tag : {8, 9, 10, 11}) {
    g.setParam("x.tag", tag);
    g.evaluate("x");
  }
  CHECK(evals(g, "x") == 12);
  g.evaluate("y");
  CHECK(evals(g, "y") == 1);
  // 8, 9, 10, 11 were just used in that order: use 8 again, then a new value (20) evicts the
  // least recently used one, 9 (a FIFO by insertion would evict 8)
  g.setParam("x.tag", 8);
  g.evaluate("x");
  g.setParam("x.tag", 20);
  g.evaluate("x");
  CHECK(evals(g, "x") == 13);
  for (int tag : {8, 10, 11, 20}) {
    g.setParam("x.tag", tag);
    g.evaluate("x");
  }
  CHECK(evals(g, "x") == 13);  // all four kept
  g.setParam("x.tag", 9);
  g.evaluate("x");
  CHECK(evals(g, "x") == 14);  // 9 was evicted: recomputed
  // an older value (3) is recomputed too
  g.setParam("x.tag", 3);
  g.evaluate("x");
  CHECK(evals(g, "x") == 15);
  CHECK(cache->stats().entries == 5);
}

TEST_CASE("evaluator: history 0 keeps every value within the byte budget", "[engine]") {
  auto cache = std::make_shared<Cache>(std::size_t(1) << 30, 0);
  Graph g = Graph::fromString(R"({"vaultgraph": 1, "nodes": {
      "x": {"type": "Blob", "params": {"bytes": 100, "tag": 0}}},
    "outputs": {"x": "x.blob"}})",
                              testRegistry(), "<no history>", {cache});
  for (int tag = 0; tag < 20; ++tag) {
    g.setParam("x.tag", tag);
    g.evaluate("x");
  }
  CHECK(cache->stats().entries == 20);
  CHECK(cache->stats().evictions == 0);
}

TEST_CASE("evaluator: an evicted upstream value is recomputed when a consumer needs it",
          "[engine]") {
  auto cache = std::make_shared<Cache>(0);  // keeps nothing
  Graph g = Graph::fromString(kChain, testRegistry(), "<tiny>", {cache});
  CHECK(number(g.evaluate("c")) == Approx(2.25));
  g.setParam("c.offset", 1);  // c must run again and needs b's value, which is gone
  CHECK(number(g.evaluate("c")) == Approx(3.25));
  CHECK(evals(g, "b") == 2);
  CHECK(cache->stats().entries == 0);
}

TEST_CASE("evaluator: a failing node is a diagnostic, other outputs still evaluate", "[engine]") {
  Graph g = Graph::fromString(R"({"vaultgraph": 1, "nodes": {
      "a": {"type": "Source", "params": {"value": 1}},
      "bad": {"type": "Fail", "inputs": {"x": "a.value"}},
      "below": {"type": "Add", "inputs": {"a": "bad.value"}},
      "ok": {"type": "Add", "inputs": {"a": "a.value"}}},
    "outputs": {"broken": "below.sum", "fine": "ok.sum"}})",
                              testRegistry(), "mem.json");
  auto results = g.evaluateAll();
  REQUIRE(results.size() == 2);
  CHECK(results[0].name == "broken");
  CHECK_FALSE(results[0].value);
  REQUIRE(results[0].diagnostics.size() == 1);
  const Diagnostic& d = results[0].diagnostics[0];
  CHECK(d.node == "bad");
  CHECK(d.at.file == "mem.json");
  CHECK(d.at.line == 3);
  CHECK_THAT(d.message, Catch::Contains("deliberate failure") && Catch::Contains("'broken'"));
  CHECK(results[1].value);
  CHECK(number(results[1].value) == Approx(1));
  try {
    g.evaluate("broken");
    FAIL("expected an EvaluationError");
  } catch (const EvaluationError& e) {
    CHECK(e.diagnostics().at(0).node == "bad");
  }
  CHECK(g.stats().nodes.at("bad").evaluations == 1);  // the failure is remembered
  g.setParam("bad.fail", false);
  CHECK(number(g.evaluate("broken")) == Approx(1));
}

TEST_CASE("evaluator: cancellation stops a long compute, the next pull recomputes", "[engine]") {
  Graph g = Graph::fromString(R"({"vaultgraph": 1, "nodes": {
      "a": {"type": "Source", "params": {"value": 1}},
      "s": {"type": "Spin", "inputs": {"x": "a.value"}, "params": {"steps": 100, "cancel_at": 5}}},
    "outputs": {"s": "s.value"}})",
                              testRegistry());
  std::vector<double> progress;
  g.setProgressHandler([&](const std::string& node, double f, const std::string&) {
    CHECK(node == "s");
    progress.push_back(f);
  });
  test::spinSteps = 0;
  test::spinCancelTarget = &g;
  CHECK_THROWS_WITH(g.evaluate("s"), Catch::Contains("cancelled"));
  CHECK(test::spinSteps == 5);
  CHECK(progress.size() == 5);
  test::spinCancelTarget = nullptr;
  CHECK(number(g.evaluate("s")) == Approx(1));
  CHECK(test::spinSteps == 105);
  CHECK(progress.back() == Approx(1.0));
}

TEST_CASE("evaluator: reload keeps the cache of unchanged nodes", "[engine]") {
  Graph g = Graph::fromString(kChain, testRegistry());
  g.evaluateAll();
  g.resetStats();
  std::string changed = kChain;
  changed.replace(changed.find("\"value\": 5"), 10, "\"value\": 6");
  g.reloadFromString(changed);
  g.evaluateAll();
  CHECK(evals(g, "d") == 1);
  CHECK(evals(g, "e") == 1);
  for (const char* id : {"a", "b", "c", "f", "g"}) {
    CHECK(evals(g, id) == 0);
  }
  CHECK_THROWS_AS(g.reloadFromString("{"), GraphError);
  CHECK(number(g.evaluate("e")) == Approx(7.25));  // the graph is unchanged by a bad reload
}

TEST_CASE("evaluator: graphs sharing a cache share results", "[engine]") {
  auto cache = std::make_shared<Cache>();
  Graph g1 = Graph::fromString(kChain, testRegistry(), "<1>", {cache});
  Graph g2 = Graph::fromString(kChain, testRegistry(), "<2>", {cache});
  g1.evaluate("c");
  g2.evaluate("c");
  CHECK(evals(g2, "c") == 0);
  CHECK(hits(g2, "c") == 1);
}

TEST_CASE("evaluator: two runs give the same values and the same keys", "[engine]") {
  auto run = [] {
    Graph g = Graph::fromString(kChain, testRegistry());
    std::string text;
    for (auto& r : g.evaluateAll())
      text += r.name + "=" + r.value->toJson().dump() + ";";
    return text + std::to_string(*g.evaluate("e")->contentHash());
  };
  CHECK(run() == run());
}

TEST_CASE("evaluator: a 10,000-node chain evaluates without deep recursion", "[engine]") {
  const int n = 10000;
  std::string text =
      R"({"vaultgraph": 1, "nodes": {"n0": {"type": "Source", "params": {"value": 0}})";
  for (int i = 1; i < n; ++i) {
    std::string up = i == 1 ? "n0.value" : "n" + std::to_string(i - 1) + ".sum";
    text += ",\"n" + std::to_string(i) + "\": {\"type\": \"Add\", \"params\": {\"offset\": 1}, " +
            "\"inputs\": {\"a\": \"" + up + "\"}}";
  }
  text += R"(}, "outputs": {"tail": "n9999.sum"}})";
  Graph g = Graph::fromString(text, testRegistry());
  CHECK(number(g.evaluate("tail")) == Approx(n - 1));
  g.setParam("n0.value", 1);
  CHECK(number(g.evaluate("tail")) == Approx(n));
}

TEST_CASE("evaluator: a Path param is relative to the graph file and its bytes are in the key",
          "[engine]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "vaultgraph-path-test";
  fs::remove_all(dir);
  fs::create_directories(dir / "data");
  std::ofstream(dir / "data" / "in.txt") << "first";
  std::ofstream(dir / "g.json") << R"({"vaultgraph": 1, "nodes": {
      "r": {"type": "ReadFile", "params": {"file": "data/in.txt"}}}, "outputs": {"t": "r.text"}})";
  Graph g = Graph::fromFile((dir / "g.json").string(), testRegistry());
  CHECK(g.evaluate("t")->toJson() == "first");
  std::ofstream(dir / "data" / "in.txt") << "second";
  g.reload();  // the file's bytes are hashed when loading: a changed file is a new key
  CHECK(g.evaluate("t")->toJson() == "second");
  CHECK(evals(g, "r") == 2);
  std::ofstream(dir / "data" / "in.txt") << "first";
  g.reload();
  CHECK(g.evaluate("t")->toJson() == "first");
  CHECK(evals(g, "r") == 2);  // the old content's key is still cached
  CHECK_THROWS_WITH(g.setParam("r.file", "data/missing.txt"),
                    Catch::Contains("names a file that does not exist: 'data/missing.txt'"));
  std::ofstream(dir / "bad.json") << R"({"vaultgraph": 1, "nodes": {
      "r": {"type": "ReadFile", "params": {"file": "nope.txt"}}}, "outputs": {"t": "r.text"}})";
  try {
    Graph::fromFile((dir / "bad.json").string(), testRegistry());
    FAIL("a missing file was accepted");
  } catch (const GraphError& e) {
    REQUIRE(e.diagnostics().size() == 1);
    CHECK(e.diagnostics()[0].node == "r");
    CHECK(e.diagnostics()[0].at.line == 2);
    CHECK_THAT(e.diagnostics()[0].message,
               Catch::Contains("param 'file' names a file that does not exist"));
  }
  fs::remove_all(dir);
}
