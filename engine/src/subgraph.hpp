// Graphs as nodes: a node {"type": "Graph", "params": {"file": "lib/core.json", INPUT: VALUE},
// "inputs": {INPUT: "node.port"}} stands for the graph in that file. Loading flattens it:
// the sub-graph's nodes join the outer graph as "INSTANCE/ID" (ids of the outer file cannot
// contain '/', so they never clash), its outputs are reached as "INSTANCE.OUTPUT", its
// declared inputs are set as "INSTANCE.INPUT". The evaluator then sees one plain graph, so
// the cache, laziness and early cut-off work through sub-graphs unchanged, and identical
// sub-graph nodes of two instances (same type, params and inputs) share cache entries.
//
// Internal to the engine: graph_spec.cpp calls it while validating a file.
#pragma once

#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "vaultgraph/engine/graph_spec.hpp"

namespace vaultgraph {

/// The node type name that stands for a sub-graph (not a registered NodeType).
inline constexpr const char* kGraphNodeType = "Graph";

/// State shared by one load and every file it includes.
struct IncludeContext {
  std::vector<std::string> chain;  ///< files being loaded, outermost first (canonical paths)
  /// Sub-graphs already parsed in this load, by canonical path (a graph instancing one
  /// sub-graph 1,000 times reads and validates it once).
  std::map<std::string, std::shared_ptr<const GraphSpec>> parsed;
  /// Resolved path -> canonical path of the sub-graph files read so far (no file-system
  /// calls for the next instance of the same file).
  std::map<std::string, std::string> canonicalOf;
};

/// parseGraph with the include chain of the file (graph_spec.cpp).
GraphSpec parseGraphIncluded(std::string_view text, const std::string& fileName,
                             const Registry& registry, IncludeContext& context);

struct SubgraphExpansion {
  std::vector<NodeSpec> nodes;                      ///< flattened: ids "INSTANCE/ID"
  std::map<std::string, PortRef> outputs;           ///< OUTPUT -> flattened port
  std::map<std::string, std::string> paramAliases;  ///< "INSTANCE.INPUT" -> flattened param
  /// "INSTANCE/NODE.param" -> where the outer file links it ("/nodes/INSTANCE/inputs/IN"):
  /// inputs linked to outer outputs become param links of the flattened nodes
  std::map<std::string, std::string> linkPointers;
  std::vector<Diagnostic> errors;  ///< located in the outer file, or in the sub-graph's file
                                   ///< with "in graph included from" the outer node
};

/// Expands node `id` (JSON `node` at `pointer` of `outer`, whose source and baseDir are set).
SubgraphExpansion expandSubgraph(const std::string& id, const nlohmann::json& node,
                                 const std::string& pointer, const GraphSpec& outer,
                                 const Registry& registry, IncludeContext& context);

}  // namespace vaultgraph
