// The graph as the studio page sees it (see graph_description.hpp).
#include "graph_description.hpp"

namespace vaultgraph::server {

nlohmann::json describeGraph(const GraphSpec& spec) {
  nlohmann::json nodes = nlohmann::json::array();
  nlohmann::json types = nlohmann::json::object();
  for (const NodeSpec& n : spec.nodes) {
    nlohmann::json inputs = nlohmann::json::object();
    for (const auto& [name, ref] : n.inputs)
      inputs[name] = ref.str();
    nlohmann::json paramLinks = nlohmann::json::object();
    for (const auto& [name, ref] : n.paramLinks)
      paramLinks[name] = ref.str();
    nodes.push_back({{"id", n.id},
                     {"type", n.type->name},
                     {"params", n.params},
                     {"inputs", inputs},
                     {"param_links", paramLinks}});
    if (!types.contains(n.type->name)) types[n.type->name] = nodeTypeJson(*n.type);
  }
  nlohmann::json outputs = nlohmann::json::object();
  for (const auto& [name, ref] : spec.outputs)
    outputs[name] = ref.str();
  return {{"file", spec.file}, {"nodes", nodes}, {"outputs", outputs}, {"types", types}};
}

}  // namespace vaultgraph::server
