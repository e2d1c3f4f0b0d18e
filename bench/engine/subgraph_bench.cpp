// Loading a graph that instances one sub-graph many times (issue 12 target: 1,000 instances
// of an 8-node sub-graph load and validate in < 100 ms).
//
//   subgraph_bench [INSTANCES=1000] [REPEATS=15]
//
// The sub-graph is a chain of 8 trivial nodes with one input (the first node's offset); the
// outer graph gives every instance its own value, so no two instances share keys. Scenarios,
// each the median of REPEATS runs:
//   load    read the outer file, parse + validate it, include and flatten every instance
//   build   make the live Graph from the flattened spec (node keys of params, links)
//   cold    evaluate one output of every instance (all 8 * INSTANCES nodes run)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "bench_common.hpp"

using namespace vaultgraph;
using namespace vaultgraph::bench;

namespace {

constexpr int kSubgraphNodes = 8;

std::string subgraph() {
  std::string text = R"({"vaultgraph": 1, "inputs": {"start": {"param": "n0.offset"}},
  "nodes": {"n0": {"type": "Inc"})";
  for (int i = 1; i < kSubgraphNodes; ++i)
    text += ",\n\"n" + std::to_string(i) + "\": {\"type\": \"Inc\", \"inputs\": {\"x\": \"n" +
            std::to_string(i - 1) + ".value\"}}";
  return text + "}, \"outputs\": {\"end\": \"n" + std::to_string(kSubgraphNodes - 1) + ".value\"}}";
}

std::string outerGraph(int instances) {
  std::string text = R"({"vaultgraph": 1, "nodes": {)";
  for (int i = 0; i < instances; ++i)
    text += std::string(i ? ",\n" : "") + "\"g" + std::to_string(i) +
            R"(": {"type": "Graph", "params": {"file": "core.json", "start": )" +
            std::to_string(i) + "}}";
  return text + R"(}, "outputs": {"first": "g0.end"}})";
}

}  // namespace

int main(int argc, char** argv) {
  const int instances = argc > 1 ? std::atoi(argv[1]) : 1000;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 15;
  if (instances < 1 || repeats < 1) {
    std::fprintf(stderr, "usage: subgraph_bench [INSTANCES>=1] [REPEATS>=1]\n");
    return 2;
  }
  Registry registry;
  registry.add(incNode());
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("vaultgraph-subgraph-bench-" + std::to_string(instances));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "core.json") << subgraph();
  std::ofstream(dir / "outer.json") << outerGraph(instances);
  const std::string outer = (dir / "outer.json").string();

  std::vector<double> load, build, cold;
  for (int r = 0; r < repeats; ++r) {
    auto t0 = Clock::now();
    GraphSpec spec = loadGraphFile(outer, registry);
    load.push_back(seconds(t0));
    if (spec.nodes.size() != std::size_t(instances) * kSubgraphNodes) {
      std::fprintf(stderr, "unexpected node count %zu\n", spec.nodes.size());
      return 1;
    }
    t0 = Clock::now();
    Graph g(std::move(spec), registry);
    build.push_back(seconds(t0));
    t0 = Clock::now();
    double sum = 0;
    for (int i = 0; i < instances; ++i)
      sum += dynamic_cast<const NumberValue&>(*g.evaluate("g" + std::to_string(i) + ".end")).value;
    cold.push_back(seconds(t0));
    // instance i ends at i + 7 (its start, then 7 nodes adding 1)
    const double expected = double(instances) * (instances - 1) / 2 + 7.0 * instances;
    if (sum != expected) {
      std::fprintf(stderr, "wrong result %g, expected %g\n", sum, expected);
      return 1;
    }
  }
  std::filesystem::remove_all(dir);
  const int nodes = instances * kSubgraphNodes;
  auto row = [&](const char* name, const std::vector<double>& s, const char* what) {
    double m = median(s);
    std::printf("%-6s %10.3f ms total   %8.3f us per flattened node (%s)\n", name, m * 1e3,
                m * 1e6 / nodes, what);
  };
  std::printf(
      "subgraph_bench: %d instances of an %d-node sub-graph (%d nodes), median of %d "
      "runs\n",
      instances, kSubgraphNodes, nodes, repeats);
  row("load", load, "read, parse, validate, flatten");
  row("build", build, "live graph from the spec");
  row("cold", cold, "every node evaluated");
  return 0;
}
