// describe and metric for hosts (see graph_description.hpp).
#include "vaultgraph/engine/graph_description.hpp"

#include "vaultgraph/engine/node_reference.hpp"
#include "vaultgraph/engine/sweep.hpp"

namespace vaultgraph {

namespace {

bool isValueNode(const NodeType& type) {
  return type.inputs.empty() && type.outputs.size() == 1 && type.outputs.front().name == "value";
}

/// The "node.port" that a graph output name or a sub-graph's "INSTANCE.OUTPUT" stands for.
std::string portOf(const GraphSpec& spec, std::string_view output) {
  auto it = spec.outputs.find(std::string(output));
  return it != spec.outputs.end() ? it->second.str() : spec.resolvePortAddress(output);
}

/// One param of one node as describe lists it, under `address`.
nlohmann::json paramEntry(const NodeSpec& node, const ParamSpec& ps, const std::string& address) {
  nlohmann::json p = paramSpecJson(ps);
  p.erase("name");
  p["address"] = address;
  p["node"] = node.id;
  p["type"] = node.type->name;
  p["param"] = ps.name;
  auto value = node.params.find(ps.name);
  p["value"] = value == node.params.end() ? nlohmann::json() : *value;
  p["value_node"] = isValueNode(*node.type);
  // read by the node's current mode (PointSet's `points` only with layout 'explicit'): a UI
  // shows only the params in use, and describes again after a mode changed
  p["in_use"] = unusedParamMessage(ps, node.params).empty();
  p["used_only_with"] = ps.usedOnlyWith ? nlohmann::json(ps.usedOnlyWith->modes) : nlohmann::json();
  auto link = node.paramLinks.find(ps.name);  // driven by a link: a UI shows it read-only
  p["linked_from"] =
      link == node.paramLinks.end() ? nlohmann::json() : nlohmann::json(link->second.str());
  return p;
}

}  // namespace

nlohmann::json describeGraph(const Graph& graph) {
  const GraphSpec& spec = graph.spec();
  nlohmann::json params = nlohmann::json::array();
  for (const NodeSpec& node : spec.nodes)
    for (const ParamSpec& ps : node.type->params)
      params.push_back(paramEntry(node, ps, node.id + "." + ps.name));
  // The inputs of included sub-graphs, under their instance names ("light.columns").
  nlohmann::json inputs = nlohmann::json::array();
  for (const auto& [alias, target] : spec.paramAliases) {
    const NodeSpec* node = spec.findNode(target.substr(0, target.find('.')));
    const ParamSpec* ps = node->type->findParam(target.substr(target.find('.') + 1));
    nlohmann::json entry = paramEntry(*node, *ps, alias);
    entry["of"] = target;
    inputs.push_back(std::move(entry));
  }
  nlohmann::json declared = nlohmann::json::object();  // this graph's own "inputs"
  for (const auto& [name, input] : spec.inputs)
    declared[name] = {{"param", input.param}, {"doc", input.doc}};
  nlohmann::json outputs = nlohmann::json::array();
  for (const auto& [name, ref] : spec.outputs) {
    const NodeSpec* node = spec.findNode(ref.node);
    outputs.push_back(
        {{"name", name}, {"port", ref.str()}, {"type", node->type->findOutput(ref.port)->type}});
  }
  return {{"params", std::move(params)},
          {"inputs", std::move(inputs)},
          {"graph_inputs", std::move(declared)},
          {"outputs", std::move(outputs)}};
}

MetricValue graphMetric(Graph& graph, std::string_view output, std::string_view metric) {
  const std::string port = portOf(graph.spec(), output);
  SweepSpec check;
  check.metrics = {{std::string(metric), port, std::string(metric)}};
  checkSweep(check, graph.spec());  // node, port and metric name, with "did you mean"
  const NodeSpec* node = graph.spec().findNode(port.substr(0, port.find('.')));
  const MetricSpec* ms = node->type->findMetric(port.substr(port.find('.') + 1), metric);
  if (!ms) throw GraphError({makeDiagnostic("no metric '" + std::string(metric) + "' on " + port)});
  return {ms->extract(*graph.evaluate(output)), ms->integer};
}

}  // namespace vaultgraph
