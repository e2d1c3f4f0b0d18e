// `vaultgraph validate GRAPH...`: checks graph files without running any node.
#include <iostream>

#include "commands.hpp"
#include "diagnostics_output.hpp"

namespace vaultgraph::cli {

int validateCommand(const std::vector<std::string>& graphs) {
  int code = kOk;
  for (const std::string& path : graphs) {
    try {
      Graph g = load(path);
      std::cout << path << ": ok (" << g.spec().nodes.size() << " nodes, "
                << g.spec().outputs.size() << " outputs)\n";
    } catch (const GraphError& e) {
      printDiagnostics(e.diagnostics());
      code = kInvalid;
    }
  }
  return code;
}

}  // namespace vaultgraph::cli
