// The vaultgraph subcommands. Each returns the process exit code (see docs/cli.md):
//   0 ok, 1 invalid graph or input, 2 usage, 3 a node failed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace vaultgraph::cli {

enum ExitCode { kOk = 0, kInvalid = 1, kUsage = 2, kNodeFailed = 3 };

struct RunOptions {
  std::string graph;
  std::vector<std::string> sets;  ///< "node.param=JSON"
  std::string outDir;             ///< empty: print the outputs as one JSON object on stdout
  std::string formats;            ///< --format "json,ply" / "all"
  bool formatsGiven = false;      ///< false: each output's "formats", else the default set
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

struct ServeOptions {
  std::string graph;
  std::string host = "127.0.0.1";
  unsigned short port = 8080;  ///< 0: a free port
  std::string webRoot;         ///< empty: the page installed beside the binary
  bool open = false;           ///< open the URL in the desktop's browser
};
int serveCommand(const ServeOptions& options);

struct SweepOptionsCli {
  std::string graph;
  std::vector<std::string> vary;     ///< "node.param=SPEC"
  std::vector<std::string> metrics;  ///< "NAME=node.port[:field]"
  std::vector<std::string> sets;     ///< "node.param=JSON" applied to every row
  bool zip = false;
  std::size_t samples = 0;
  std::string method;
  std::uint64_t seed = 1;
  bool seedGiven = false;
  std::string out;
  int jobs = 1;
  std::string shard;  ///< "K/N"
  bool resume = false;
  bool stats = false;
  std::string cacheBudget;  ///< e.g. "512M"
};
int sweepCommand(const SweepOptionsCli& options);
int mergeCommand(const std::vector<std::string>& inputs, const std::string& out);

}  // namespace vaultgraph::cli
