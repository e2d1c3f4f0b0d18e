// `--set node.param=JSON`: parsing the assignment and applying it to a graph.
#pragma once

#include <string>
#include <vector>

#include "vaultgraph/vaultgraph.hpp"

namespace vaultgraph::cli {

/// Applies every assignment; returns the diagnostics of those that failed (each prefixed
/// with the assignment). A value that is not valid JSON is taken as a string, so
/// `--set pts.layout=grid` works without quotes.
std::vector<Diagnostic> applyAssignments(Graph& graph, const std::vector<std::string>& sets);

/// The JSON value of an assignment's right-hand side (see above).
nlohmann::json parseAssignedValue(const std::string& text);

}  // namespace vaultgraph::cli
