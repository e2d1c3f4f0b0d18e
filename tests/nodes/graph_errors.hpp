// The first diagnostic of a graph that fails, as "NODE: MESSAGE", for the node tests.
#pragma once

#include <string>
#include <vaultgraph/vaultgraph.hpp>

namespace vaultgraph::test {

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
