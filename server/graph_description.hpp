// What the studio page needs to draw a graph's controls and its graph panel: the nodes (id,
// type, complete params, input and param links), the graph outputs, and the descriptor of each node
// type used (params with kinds, ranges, enum choices, docs; `vaultgraph nodes --json`).
#pragma once

#include <nlohmann/json.hpp>

#include "vaultgraph/vaultgraph.hpp"

namespace vaultgraph::server {

/// {"file", "nodes": [{"id", "type", "params", "inputs": {name: "node.port"},
///                     "param_links": {param: "node.port"}}],
///  "outputs": {name: "node.port"}, "types": {TYPE: nodeTypeJson}}
nlohmann::json describeGraph(const GraphSpec& spec);

}  // namespace vaultgraph::server
