// `--set node.param=JSON` (see set_assignment.hpp).
#include "set_assignment.hpp"

namespace vaultgraph::cli {

nlohmann::json parseAssignedValue(const std::string& text) {
  LocatedJson parsed = parseLocatedJson(text, "--set");
  if (!parsed.syntaxOk || !parsed.diagnostics.empty()) return text;
  return parsed.value;
}

std::vector<Diagnostic> applyAssignments(Graph& graph, const std::vector<std::string>& sets) {
  std::vector<Diagnostic> errors;
  for (const std::string& set : sets) {
    auto eq = set.find('=');
    if (eq == std::string::npos) {
      errors.push_back({{"--set " + set, 0, 0}, "", "", "expected node.param=VALUE"});
      continue;
    }
    try {
      graph.setParam(set.substr(0, eq), parseAssignedValue(set.substr(eq + 1)));
    } catch (const GraphError& e) {
      for (Diagnostic d : e.diagnostics()) {
        // The error is the assignment's; where the graph (or the sub-graph file an instance
        // comes from) declares the param goes into the message, not into the location.
        if (d.at.line > 0)
          d.message += " (declared at " + d.at.file + ":" + std::to_string(d.at.line) + ":" +
                       std::to_string(d.at.col) + ")";
        d.at = {"--set " + set, 0, 0};
        errors.push_back(std::move(d));
      }
    }
  }
  return errors;
}

}  // namespace vaultgraph::cli
