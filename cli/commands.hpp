// The vaultgraph subcommands. Each returns the process exit code (see docs/cli.md):
//   0 ok, 1 invalid graph or input, 2 usage, 3 a node failed.
#pragma once

#include <string>
#include <vector>

namespace vaultgraph::cli {

enum ExitCode { kOk = 0, kInvalid = 1, kUsage = 2, kNodeFailed = 3 };

struct RunOptions {
  std::string graph;
  std::vector<std::string> sets;  ///< "node.param=JSON"
  std::string outDir;             ///< empty: print the outputs as one JSON object on stdout
  bool stats = false;
  bool keepGoing = false;   ///< write the outputs that succeeded even when others failed
  std::string cacheBudget;  ///< e.g. "512M"; empty = default
};
int runCommand(const RunOptions& options);

int validateCommand(const std::vector<std::string>& graphs);

struct NodesOptions {
  std::string type;  ///< empty: all types
  bool json = false;
  bool markdown = false;
};
int nodesCommand(const NodesOptions& options);

int sessionCommand(const std::string& graph);

}  // namespace vaultgraph::cli
