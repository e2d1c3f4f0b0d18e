// Data files the nodes read (COMPAS / RhinoVAULT JSON, domain files, CSV points): the nesting
// limit of graph files, syntax errors located in the data file, non-finite CSV numbers refused;
// the crafted inputs are in tests/data/bad_inputs.
#include <catch2/catch.hpp>
#include <fstream>
#include <vaultgraph/vaultgraph.hpp>

using namespace vaultgraph;
using Catch::Matchers::Contains;

namespace {
const std::string kBad = std::string(VAULTGRAPH_SOURCE_DIR) + "/tests/data/bad_inputs/";

/// The message of the first diagnostic of evaluating output `out` of `graph`.
std::string failure(const std::string& graph, const std::string& out) {
  Graph g = loadString(graph);
  try {
    g.evaluate(out);
  } catch (const EvaluationError& e) {
    return e.diagnostics()[0].message;
  }
  return "";
}

std::string pointSetGraph(const std::string& params) {
  return R"({"vaultgraph": 1, "nodes": {"pts": {"type": "PointSet", "params": )" + params +
         R"(}}, "outputs": {"points": "pts.points"}})";
}
}  // namespace

TEST_CASE("ImportNetwork: COMPAS JSON nested deeper than graph files allow is a located error",
          "[nodes][input]") {
  const std::string file = kBad + "compas_deep_edgedata.json";
  const std::string graph = R"({"vaultgraph": 1, "nodes": {"rv": {"type": "ImportNetwork",
      "params": {"file": ")" +
                            file + R"("}}}, "outputs": {"net": "rv.network"}})";
  CHECK_THAT(failure(graph, "net"),
             Contains(file + ":1:") && Contains("JSON nested too deeply (more than 256 levels)"));
}

TEST_CASE("ImportNetwork: a COMPAS syntax error names the data file's line and column",
          "[nodes][input]") {
  const std::string file = std::string(VAULTGRAPH_BUILD_DIR) + "/broken-compas.json";
  std::ofstream(file) << "{\"vertex\": {},\n \"face\": {]}\n";
  const std::string graph = R"({"vaultgraph": 1, "nodes": {"rv": {"type": "ImportNetwork",
      "params": {"file": ")" +
                            file + R"("}}}, "outputs": {"net": "rv.network"}})";
  const std::string why = failure(graph, "net");
  CHECK_THAT(why, Contains(file + ":2:11: JSON syntax error: "));
  CHECK_THAT(why, !Contains("json.exception"));
}

TEST_CASE("PointSet: a domain file nested too deeply and CSV points that are nan are errors",
          "[nodes][input]") {
  CHECK_THAT(
      failure(pointSetGraph(R"({"domain_file": ")" + kBad + R"(domain_deep.json"})"), "points"),
      Contains(kBad + "domain_deep.json:1:") && Contains("nested too deeply"));
  CHECK_THAT(failure(pointSetGraph(R"({"layout": "explicit", "file": ")" + kBad +
                                   R"(csv_nan_point.csv"})"),
                     "points"),
             Contains(kBad + "csv_nan_point.csv:4: expected finite numbers x, y"));
}
