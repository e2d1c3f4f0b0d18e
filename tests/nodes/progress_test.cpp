// The long nodes report progress and stop when the host cancels (the studio's progress bar
// and cancel button): CIMCSmooth (graphs/fig5_cimc.json), ODTRemesh (graphs/fig6_odt.json)
// and HeightSolve's self-weight fixed point (graphs/dome.json). A cancel from the progress
// handler at the first report must stop the node inside its loop (the engine alone only
// checks before a compute starts), and the next evaluation runs to the uncancelled result.
#include <catch2/catch.hpp>
#include <string>
#include <vaultgraph/vaultgraph.hpp>
#include <vector>

using namespace vaultgraph;
using nlohmann::json;

namespace {

const std::string kGraphs = std::string(VAULTGRAPH_SOURCE_DIR) + "/graphs/";

struct Report {
  double fraction;
  std::string message;
};

/// Evaluates `port` of graph `file`, collecting node `node`'s progress reports.
std::vector<Report> reportsOf(Graph& g, const std::string& node, const std::string& port,
                              bool cancelAtFirst) {
  std::vector<Report> reports;
  g.setProgressHandler([&](const std::string& from, double fraction, const std::string& message) {
    if (from != node) return;
    reports.push_back({fraction, message});
    if (cancelAtFirst && reports.size() == 1) g.cancel();
  });
  g.evaluate(port);
  return reports;
}

void checkLongNode(const std::string& file, const std::string& node, const std::string& port,
                   const std::string& firstMessage) {
  Graph reference = Graph::fromFile(kGraphs + file, builtinRegistry());
  const json expected = reference.evaluate(port)->toJson();
  const std::vector<Report> reports = reportsOf(reference, node, port, false);
  CHECK(reports.empty());  // cached: the node does not run again

  Graph g = Graph::fromFile(kGraphs + file, builtinRegistry());
  try {
    reportsOf(g, node, port, true);
    FAIL("the evaluation was not cancelled");
  } catch (const EvaluationError& e) {
    REQUIRE(!e.diagnostics().empty());
    CHECK(e.diagnostics().front().node == node);
    CHECK_THAT(e.diagnostics().front().message, Catch::Contains("evaluation cancelled"));
  }
  // not cached as a failure: the next evaluation runs the node to its end
  const std::vector<Report> again = reportsOf(g, node, port, false);
  REQUIRE(!again.empty());
  CHECK(again.front().fraction == 0.0);
  CHECK_THAT(again.front().message, Catch::StartsWith(firstMessage));
  for (std::size_t k = 1; k < again.size(); ++k) {
    CHECK(again[k].fraction >= again[k - 1].fraction);
    CHECK(again[k].fraction <= 1.0);
  }
  CHECK(g.evaluate(port)->toJson() == expected);
}

}  // namespace

TEST_CASE("progress and cancel: CIMCSmooth reports its iterations and stops inside its loop",
          "[progress]") {
  checkLongNode("fig5_cimc.json", "smooth", "smooth.log", "iteration 0 of at most 35, spread ");
}

TEST_CASE("progress and cancel: ODTRemesh reports its iterations and stops inside its loop",
          "[progress]") {
  checkLongNode("fig6_odt.json", "odt", "odt.log", "iteration 0 of at most 300, energy ");
}

TEST_CASE("progress and cancel: HeightSolve's self-weight fixed point reports its solves and stops",
          "[progress]") {
  checkLongNode("dome.json", "hs", "hs.network", "iteration 0 of at most 100, load fixed point");
}
