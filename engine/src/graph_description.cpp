// describe and metric for hosts (see graph_description.hpp).
#include "vaultgraph/engine/graph_description.hpp"

#include "vaultgraph/engine/node_reference.hpp"
#include "vaultgraph/engine/sweep.hpp"

namespace vaultgraph {

namespace {

bool isValueNode(const NodeType& type) {
  return type.inputs.empty() && type.outputs.size() == 1 && type.outputs.front().name == "value";
}

/// The "node.port" that a graph output name stands for (other names are returned as given).
std::string portOf(const GraphSpec& spec, std::string_view output) {
  auto it = spec.outputs.find(std::string(output));
  return it != spec.outputs.end() ? it->second.str() : std::string(output);
}

}  // namespace

nlohmann::json describeGraph(const Graph& graph) {
  const GraphSpec& spec = graph.spec();
  nlohmann::json params = nlohmann::json::array();
  for (const NodeSpec& node : spec.nodes)
    for (const ParamSpec& ps : node.type->params) {
      nlohmann::json p = paramSpecJson(ps);
      p.erase("name");
      p["address"] = node.id + "." + ps.name;
      p["node"] = node.id;
      p["type"] = node.type->name;
      p["param"] = ps.name;
      auto value = node.params.find(ps.name);
      p["value"] = value == node.params.end() ? nlohmann::json() : *value;
      p["value_node"] = isValueNode(*node.type);
      params.push_back(std::move(p));
    }
  nlohmann::json outputs = nlohmann::json::array();
  for (const auto& [name, ref] : spec.outputs) {
    const NodeSpec* node = spec.findNode(ref.node);
    outputs.push_back(
        {{"name", name}, {"port", ref.str()}, {"type", node->type->findOutput(ref.port)->type}});
  }
  return {{"params", std::move(params)}, {"outputs", std::move(outputs)}};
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
