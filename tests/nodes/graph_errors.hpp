// Helpers of the node tests: the thrust-network pipeline as graph text, and the first
// diagnostic of a graph that fails, as "NODE: MESSAGE".
#pragma once

#include <string>
#include <vaultgraph/vaultgraph.hpp>

namespace vaultgraph::test {

/// PointSet -> Weights -> RegularTriangulate -> PowerDual -> ForceDensity, Loads -> HeightSolve
/// as graph text (nodes pts, w, rt, dual, fd, ld, hs), each given stage's params as JSON text.
inline std::string pipelineGraph(const std::string& points, const std::string& weights,
                                 const std::string& loads, const std::string& heights = "{}",
                                 const std::string& outputs = R"({"vault": "hs.network"})") {
  return R"({"vaultgraph": 1, "nodes": {
    "pts": {"type": "PointSet", "params": )" +
         points + R"(},
    "w": {"type": "Weights", "params": )" +
         weights + R"(, "inputs": {"points": "pts.points"}},
    "rt": {"type": "RegularTriangulate", "inputs": {"points": "pts.points", "weights": "w.weights"}},
    "dual": {"type": "PowerDual", "inputs": {"triangulation": "rt.triangulation"}},
    "fd": {"type": "ForceDensity", "inputs": {"dual": "dual.diagram"}},
    "ld": {"type": "Loads", "params": )" +
         loads + R"(},
    "hs": {"type": "HeightSolve", "params": )" +
         heights + R"(, "inputs": {"densities": "fd.densities", "loads": "ld.loads"}}},
    "outputs": )" +
         outputs + "}";
}

/// "node: message" of the first diagnostic of evaluating `output` of the graph `text`, or
/// "no error".
inline std::string failureOf(const std::string& text, const std::string& output = "vault") {
  Graph g = loadString(text, "bad.json");
  try {
    g.evaluate(output);
  } catch (const EvaluationError& e) {
    return e.diagnostics().at(0).node + ": " + e.diagnostics().at(0).message;
  }
  return "no error";
}

}  // namespace vaultgraph::test
