// Engine hardening: no node output is ever non-finite, strings in JSON sources are UTF-8,
// Integer params beyond int64 are out of range (not wrapped), and ranges of Integer params
// print as integers.
#include <catch2/catch.hpp>

#include "test_nodes.hpp"

using namespace vaultgraph;
using vaultgraph::test::testRegistry;

TEST_CASE("evaluator: a non-finite output fails its node, naming the output and the number",
          "[engine][hardening]") {
  // b.sum = 1.7e308 is finite; c.sum = b.sum + b.sum overflows to inf
  Graph g = Graph::fromString(R"({"vaultgraph": 1, "nodes": {
      "a": {"type": "Source", "params": {"value": 0}},
      "b": {"type": "Add", "inputs": {"a": "a.value"}, "params": {"offset": 1.7e308}},
      "c": {"type": "Add", "inputs": {"a": "b.sum", "b": "b.sum"}},
      "d": {"type": "Add", "inputs": {"a": "c.sum"}}},
    "outputs": {"fine": "b.sum", "overflow": "d.sum"}})",
                              testRegistry(), "mem.json");
  auto results = g.evaluateAll();
  REQUIRE(results.size() == 2);
  CHECK(results[0].value);
  CHECK_FALSE(results[1].value);
  REQUIRE(results[1].diagnostics.size() == 1);
  const Diagnostic& d = results[1].diagnostics[0];
  CHECK(d.node == "c");  // the node that made it, not the one downstream
  CHECK(d.at.line == 4);
  CHECK_THAT(d.message, Catch::StartsWith("Add failed: output 'sum' is not finite: value = inf"));
  CHECK(g.stats().nodes.at("d").evaluations == 0);
}

TEST_CASE("values: firstNonFinite names the first non-finite number", "[engine][hardening]") {
  CHECK_FALSE(NumberValue(1.5).firstNonFinite());
  CHECK(NumberValue(-HUGE_VAL).firstNonFinite() == "value = -inf");
  CHECK(NumberListValue({1, 2, std::nan(""), HUGE_VAL}).firstNonFinite() == "element 2 = nan");
  // the default for any value type searches its JSON form
  nlohmann::json record = {{"a", {1.0, 2.0}}, {"b", {{"c", HUGE_VAL}}}};
  CHECK(RecordValue(record).firstNonFinite() == "/b/c = inf");
  CHECK_FALSE(RecordValue(nlohmann::json{{"a", 1}}).firstNonFinite());
}

TEST_CASE("json source: a string that is not UTF-8 is a located syntax error",
          "[engine][json][hardening]") {
  struct Case {
    std::string text;
    int col;
  };
  const Case cases[] = {
      {"{\"a\": \"x\xff\"}", 9},          // a byte that starts nothing
      {"[\"\xc3\"]", 3},                  // a truncated 2-byte sequence
      {"[\"\xc0\xaf\"]", 3},              // an overlong form of '/'
      {"[\"\xed\xa0\x80\"]", 3},          // an encoded UTF-16 surrogate
      {"[\"\xf4\x90\x80\x80\"]", 3},      // above U+10FFFF
      {"{\"ok\": 1, \"k\xfe\": 2}", 13},  // in a key
  };
  for (const Case& c : cases) {
    INFO(c.text);
    LocatedJson j = parseLocatedJson(c.text, "f");
    CHECK_FALSE(j.syntaxOk);
    REQUIRE(j.diagnostics.size() == 1);
    CHECK(j.diagnostics[0].at.line == 1);
    CHECK(j.diagnostics[0].at.col == c.col);
    CHECK_THAT(j.diagnostics[0].message, Catch::Contains("invalid UTF-8"));
  }
  // well-formed multi-byte text is kept byte for byte
  LocatedJson ok = parseLocatedJson("[\"\xc3\xa9\xe2\x82\xac\xf0\x9f\x98\x80\"]", "f");
  REQUIRE(ok.syntaxOk);
  CHECK(ok.value[0] == "\xc3\xa9\xe2\x82\xac\xf0\x9f\x98\x80");
}

TEST_CASE("validation: Integer params beyond int64 are out of range, not wrapped",
          "[engine][validation][hardening]") {
  try {
    Graph::fromString(R"({"vaultgraph": 1, "nodes": {
        "a": {"type": "Source", "params": {"count": 18446744073709551615}}},
      "outputs": {"a": "a.value"}})",
                      testRegistry(), "mem.json");
    FAIL("expected a GraphError");
  } catch (const GraphError& e) {
    CHECK(e.diagnostics().at(0).message == "param 'count' = 1.84467e+19 is out of range [0, 100]");
    CHECK(e.diagnostics().at(0).pointer == "/nodes/a/params/count");
  }
  // the same value from a host (nlohmann's unsigned integer), and 2^63 as a double
  Graph g = Graph::fromString(R"({"vaultgraph": 1, "nodes": {"a": {"type": "Source"}},
                                  "outputs": {"a": "a.value"}})",
                              testRegistry(), "mem.json");
  CHECK_THROWS_WITH(g.setParam("a.count", nlohmann::json(std::uint64_t(18446744073709551615u))),
                    Catch::Contains("= 18446744073709551615 is out of range [0, 100]"));
  CHECK_THROWS_WITH(g.setParam("a.count", 9223372036854775808.0),
                    Catch::Contains("= 9.22337e+18 is out of range [0, 100]"));
}

TEST_CASE("node reference: metric descriptors mark counts as integers", "[engine][hardening]") {
  NodeType t;
  t.name = "Counted";
  t.metrics = {MetricSpec{"faces", "mesh", "number of triangles", nullptr, true},
               MetricSpec{"area", "mesh", "total area", nullptr, false}};
  const nlohmann::json j = nodeTypeJson(t);
  REQUIRE(j["metrics"].size() == 2);
  CHECK(j["metrics"][0]["integer"] == true);
  CHECK(j["metrics"][1]["integer"] == false);
}

TEST_CASE("node reference: Integer ranges are integers", "[engine][hardening]") {
  const NodeType* source = testRegistry().find("Source");
  REQUIRE(source);
  const nlohmann::json j = nodeTypeJson(*source);
  for (const auto& p : j["params"])
    if (p["name"] == "count") {
      CHECK(p["min"].is_number_integer());
      CHECK(p["max"].dump() == "100");
    }
  CHECK_THAT(nodeTypeMarkdown(*source), Catch::Contains("| 0 … 100 |"));
}
