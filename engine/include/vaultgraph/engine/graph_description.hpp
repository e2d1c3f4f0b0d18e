// What a host asks of a live graph to build its controls and read results, answered once for
// the session protocol, the C API and Python alike:
//   describeGraph  every settable param (kind, value, default, range or choices, doc) and
//                  which nodes are value nodes (sliders, toggles), plus the graph outputs;
//   graphMetric    a scalar metric that the producing node type publishes about an output.
#pragma once

#include <nlohmann/json.hpp>
#include <string_view>

#include "vaultgraph/engine/graph.hpp"

namespace vaultgraph {

/// {"params": [{"address", "node", "type", "param", "kind", "value", "doc", "required",
///              "value_node", "linked_from" ("node.port" driving it, or null), and
///              "default", "min", "max", "choices" when known}, ...],
///  "inputs": [the same entries for the inputs of included sub-graphs, "address" being
///             "INSTANCE.INPUT" and "of" the flattened "INSTANCE/NODE.param" it sets],
///  "graph_inputs": {NAME: {"param", "doc"}} (this graph's own declared inputs),
///  "outputs": [{"name", "port", "type"}, ...]}
/// Params in the graph's node order, then declaration order; inputs and outputs by name. A
/// value node is a node without inputs whose only output is `value` (Number and the like).
nlohmann::json describeGraph(const Graph& graph);

struct MetricValue {
  double value = 0;
  bool integer = false;  ///< a count (MetricSpec::integer): hosts show it as an integer
};

/// Evaluates `output` (a graph output or "node.port") and extracts metric `metric` that its
/// node type publishes. Throws GraphError for an unknown output or metric (naming it),
/// EvaluationError when a node failed.
MetricValue graphMetric(Graph& graph, std::string_view output, std::string_view metric);

}  // namespace vaultgraph
