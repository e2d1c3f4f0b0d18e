// `vaultgraph nodes [--json|--markdown] [TYPE]`: the node reference, from the descriptors.
#include <iomanip>
#include <iostream>

#include "commands.hpp"
#include "vaultgraph/vaultgraph.hpp"

namespace vaultgraph::cli {

int nodesCommand(const NodesOptions& options) {
  const Registry& registry = builtinRegistry();
  if (!options.type.empty()) {
    const NodeType* t = registry.find(options.type);
    if (!t) {
      std::vector<std::string> names;
      for (const NodeType* n : registry.types())
        names.push_back(n->name);
      std::cerr << "error: unknown node type '" << options.type << "'"
                << didYouMean(options.type, names) << '\n';
      return kInvalid;
    }
    if (options.json)
      std::cout << nodeTypeJson(*t).dump(2) << '\n';
    else
      std::cout << nodeTypeMarkdown(*t);
    return kOk;
  }
  if (options.json) {
    nlohmann::json all = nlohmann::json::array();
    for (const NodeType* t : registry.types())
      all.push_back(nodeTypeJson(*t));
    std::cout << all.dump(2) << '\n';
  } else if (options.markdown) {
    std::cout << nodeReferenceMarkdown(registry);
  } else {
    for (const NodeType* t : registry.types())
      std::cout << std::left << std::setw(22) << t->name << t->summary << '\n';
  }
  return kOk;
}

}  // namespace vaultgraph::cli
