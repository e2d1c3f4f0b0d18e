// Graph validation: one bad graph per error kind (tests/data/bad/), each checked for its
// message, line, column and node; plus the located JSON parser on its own.
#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include "test_nodes.hpp"

using namespace vaultgraph;
using vaultgraph::test::testRegistry;

namespace {

std::vector<Diagnostic> diagnosticsOf(const std::string& name) {
  const std::string path = std::string(VAULTGRAPH_TEST_DATA) + "/bad/" + name;
  try {
    Graph::fromFile(path, testRegistry());
  } catch (const GraphError& e) {
    for (const Diagnostic& d : e.diagnostics())
      CHECK(d.at.file == path);
    return e.diagnostics();
  }
  FAIL("graph " << name << " was accepted");
  return {};
}

struct Expected {
  const char* file;
  int line, col;
  const char* node;
  const char* message;
};

}  // namespace

TEST_CASE("validation: each bad graph is rejected with message, position and node",
          "[engine][validation]") {
  const Expected cases[] = {
      {"syntax_error.json", 4, 28, "", "JSON syntax error: expected ',' or '}' in object"},
      {"version_missing.json", 1, 1, "", "missing format version"},
      {"version_unsupported.json", 2, 17, "", "unsupported format version 7"},
      {"duplicate_key.json", 4, 52, "a", "duplicate key 'value'"},
      {"unknown_node_type.json", 4, 19, "a", "unknown node type 'Sorce' (did you mean 'Source'?)"},
      {"unknown_param.json", 4, 49, "a", "unknown param 'valeu' of Source (did you mean 'value'?)"},
      {"unknown_input.json", 5, 58, "b", "unknown input or param 'c' of Add"},
      {"unknown_output_port.json", 5, 42, "b", "has no output 'valu' (did you mean 'value'?)"},
      {"param_wrong_type.json", 4, 49, "a", "param 'value' expects a number, found a string"},
      {"param_out_of_range.json", 4, 49, "a", "param 'count' = 101 is out of range [0, 100]"},
      {"param_not_in_enum.json", 4, 48, "a",
       "is not one of 'plain', 'fancy' (did you mean 'fancy'?)"},
      {"param_non_finite.json", 4, 49, "a", "param 'value' must be finite"},
      {"param_failed_check.json", 4, 48, "a", "param 'spec' must be an object"},
      {"link_missing_node.json", 5, 42, "b",
       "links to missing node 'sorce' (did you mean 'source'?)"},
      {"link_type_mismatch.json", 5, 42, "b",
       "type mismatch: input 'a' expects a Number, but 'blob.blob' is a Blob"},
      {"missing_required_input.json", 5, 10, "b", "missing required input 'a' (a Number)"},
      {"cycle.json", 5, 10, "x", "cycle: "},
      {"graph_output_missing_port.json", 6, 36, "a", "output 'b' links to 'a.sum'"},
  };
  for (const Expected& e : cases) {
    INFO(e.file);
    std::vector<Diagnostic> d = diagnosticsOf(e.file);
    REQUIRE(d.size() == 1);
    CHECK_THAT(d[0].message, Catch::Contains(e.message));
    CHECK(d[0].at.line == e.line);
    CHECK(d[0].at.col == e.col);
    CHECK(d[0].node == e.node);
  }
}

TEST_CASE("validation: a cycle names every node on it", "[engine][validation]") {
  std::vector<Diagnostic> d = diagnosticsOf("cycle.json");
  REQUIRE(d.size() == 1);
  for (const char* id : {"x", "y", "z"})
    CHECK_THAT(d[0].message, Catch::Contains(id));
  CHECK_THAT(d[0].message, !Catch::Contains("a ->"));
}

TEST_CASE("validation: every error of a file is reported at once", "[engine][validation]") {
  std::vector<Diagnostic> d = diagnosticsOf("many_errors.json");
  REQUIRE(d.size() == 3);
  CHECK(d[0].node == "a");
  CHECK(d[1].node == "b");
  CHECK_THAT(d[1].message, Catch::Contains("did you mean 'Add'"));
  CHECK(d[2].node == "c");
  CHECK(d[0].at.line < d[1].at.line);
}

TEST_CASE("validation: diagnostics print as FILE:LINE:COL: error: MESSAGE [node 'ID' at PTR]",
          "[engine][validation]") {
  std::vector<Diagnostic> d = diagnosticsOf("param_wrong_type.json");
  const std::string text = d.at(0).format();
  CHECK_THAT(text, Catch::EndsWith(
                       "/bad/param_wrong_type.json:4:49: error: param 'value' expects a number, "
                       "found a string (\"one\") [node 'a' at /nodes/a/params/value]"));
}

TEST_CASE("validation: setParam is validated like the file", "[engine][validation]") {
  Graph g = Graph::fromString(R"({"vaultgraph": 1, "nodes": {"a": {"type": "Source"}},
                                  "outputs": {"a": "a.value"}})",
                              testRegistry());
  CHECK_THROWS_WITH(g.setParam("a.value", "x"), Catch::Contains("expects a number"));
  CHECK_THROWS_WITH(g.setParam("a.count", 1000), Catch::Contains("out of range"));
  CHECK_THROWS_WITH(g.setParam("a.mode", "odd"), Catch::Contains("is not one of"));
  CHECK_THROWS_WITH(g.setParam("a.vlue", 1), Catch::Contains("did you mean 'value'"));
  CHECK_THROWS_WITH(g.setParam("b.value", 1), Catch::Contains("unknown node 'b'"));
  CHECK_THROWS_WITH(g.setParam("value", 1), Catch::Contains("node.param"));
  g.setParam("a.count", 3.0);  // an integral double is an integer
  CHECK(g.param("a.count") == 3);
  g.setParam("a.count", nullptr);  // null: back to the default
  CHECK(g.param("a.count") == 1);
}

TEST_CASE("json source: values are located by JSON Pointer", "[engine][json]") {
  LocatedJson j = parseLocatedJson("{\n  \"a\": [1, {\"b/c\": true}],\n  \"d\": \"x\"\n}", "f");
  REQUIRE(j.syntaxOk);
  CHECK(j.diagnostics.empty());
  CHECK(j.locate("/a").line == 2);
  CHECK(j.locate("/a").col == 8);
  CHECK(j.locate("/a/1/b~1c").col == 20);
  CHECK(j.locate("/d").line == 3);
  CHECK(j.locate("/d/missing/deeper").line == 3);  // nearest ancestor
  CHECK(j.value["a"][1]["b/c"] == true);
}

TEST_CASE("json source: strings, numbers and escapes parse as RFC 8259 says", "[engine][json]") {
  LocatedJson j = parseLocatedJson(R"({"s": "\u00e9\ud83d\ude00\n\"", "i": -12, "f": 1.5e2,
                                      "big": 123456789012345678901234, "z": 1e-400})",
                                   "f");
  REQUIRE(j.syntaxOk);
  CHECK(j.value["s"] == "\xc3\xa9\xf0\x9f\x98\x80\n\"");
  CHECK(j.value["i"].is_number_integer());
  CHECK(j.value["i"] == -12);
  CHECK(j.value["f"] == 150.0);
  CHECK(j.value["big"].is_number_float());
  CHECK(j.value["z"] == 0.0);
}

TEST_CASE("json source: syntax errors give the position and stop", "[engine][json]") {
  struct Case {
    const char* text;
    int line, col;
    const char* message;
  };
  const Case cases[] = {
      {"", 1, 1, "unexpected end of input"},   {"{\"a\": tru}", 1, 7, "invalid literal"},
      {"[1, 2", 1, 6, "expected ',' or ']'"},  {"{\"a\": 1,}", 1, 9, "expected a string key"},
      {"\"abc", 1, 5, "unterminated string"},  {"\"a\\q\"", 1, 3, "invalid escape"},
      {"01", 1, 2, "after the JSON value"},    {"{} x", 1, 4, "after the JSON value"},
      {"[\n\n  -]", 3, 4, "expected a digit"}, {"\"\\ud800\"", 1, 8, "unpaired UTF-16 surrogate"},
      {"NaN", 1, 1, "expected a value"},
  };
  for (const Case& c : cases) {
    INFO(c.text);
    LocatedJson j = parseLocatedJson(c.text, "f");
    CHECK_FALSE(j.syntaxOk);
    REQUIRE(j.diagnostics.size() == 1);
    CHECK(j.diagnostics[0].at.line == c.line);
    CHECK(j.diagnostics[0].at.col == c.col);
    CHECK_THAT(j.diagnostics[0].message, Catch::Contains(c.message));
  }
}

TEST_CASE("json source: deep nesting is an error, not a stack overflow", "[engine][json]") {
  LocatedJson j = parseLocatedJson(std::string(100000, '['), "f");
  CHECK_FALSE(j.syntaxOk);
  CHECK_THAT(j.diagnostics.at(0).message, Catch::Contains("nesting"));
}

TEST_CASE("registry: inconsistent descriptors are rejected", "[engine]") {
  Registry r;
  NodeType t;
  t.name = "T";
  t.compute = [](ComputeContext&) {};
  t.inputs = {{"x", "Number", true, ""}, {"x", "Number", true, ""}};
  CHECK_THROWS_WITH(r.add(t), Catch::Contains("duplicate port 'x'"));
  t.inputs = {};
  ParamSpec p;
  p.name = "p";
  p.kind = ParamKind::Integer;
  p.defaultValue = 5;
  p.max = 3;
  t.params = {p};
  CHECK_THROWS_WITH(r.add(t), Catch::Contains("default of param 'p'"));
  t.params = {};
  r.add(t);
  CHECK_THROWS_WITH(r.add(t), Catch::Contains("registered twice"));
}

TEST_CASE("suggestions: nearest names are case-insensitive and ranked", "[engine]") {
  CHECK(nearestNames("pointset", {"PointSet", "Weights", "PowerDual"}).at(0) == "PointSet");
  CHECK(nearestNames("HeightSolv", {"HeightSolve", "Weights"}) ==
        std::vector<std::string>{"HeightSolve"});
  CHECK(didYouMean("zzzzzz", {"PointSet"}).empty());
}
