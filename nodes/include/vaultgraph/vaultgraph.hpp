// The embedding API: everything a C++ host needs to load a graph, change its params,
// evaluate its outputs and read statistics. See docs/embedding.md.
//
//   auto g = vaultgraph::load("graphs/dome.json");      // throws vaultgraph::GraphError
//   g.setParam("w.value", 0.5);                          // invalidates w's downstream cone
//   vaultgraph::ValuePtr v = g.evaluate("vault");        // throws EvaluationError
//   std::cout << v->toJson() << g.stats().toJson();
#pragma once

#include <string>
#include <string_view>

#include "vaultgraph/engine.hpp"

namespace vaultgraph {

/// The library version, "MAJOR.MINOR.PATCH".
std::string version();

/// Adds every built-in node type to `registry`.
void registerBuiltinNodes(Registry& registry);

/// A registry holding every built-in node type (created on first use; thread-safe).
const Registry& builtinRegistry();

/// Frees the height solvers that HeightSolve keeps for re-evaluations on an unchanged
/// connectivity and the QP editors QPEdit keeps for re-evaluations on an unchanged
/// triangulation (see docs/embedding.md, "Kept solvers"); those in use stay. Thread-safe.
void releaseKeptSolvers();

/// Loads a graph file with the built-in node types. Throws GraphError.
inline Graph load(const std::string& path, GraphOptions options = {}) {
  return Graph::fromFile(path, builtinRegistry(), std::move(options));
}

/// Loads a graph from JSON text; `name` is used in diagnostics. Throws GraphError.
inline Graph loadString(std::string_view text, const std::string& name = "<string>",
                        GraphOptions options = {}) {
  return Graph::fromString(text, builtinRegistry(), name, std::move(options));
}

}  // namespace vaultgraph
