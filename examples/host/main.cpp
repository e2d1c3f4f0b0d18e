// A minimal embedding host: load a graph, evaluate an output, change a parameter, evaluate
// again (only the changed cone runs), print per-node statistics.
//
//   vaultgraph_host GRAPH NODE.PARAM JSON-VALUE OUTPUT
#include <iostream>
#include <vaultgraph/vaultgraph.hpp>

int main(int argc, char** argv) {
  if (argc != 5) {
    std::cerr << "usage: vaultgraph_host GRAPH NODE.PARAM JSON-VALUE OUTPUT\n";
    return 2;
  }
  try {
    vaultgraph::Graph graph = vaultgraph::load(argv[1]);
    std::cout << argv[4] << " = " << graph.evaluate(argv[4])->toJson().dump() << '\n';
    graph.setParam(argv[2], nlohmann::json::parse(argv[3]));
    std::cout << "after " << argv[2] << " = " << argv[3] << ": " << argv[4] << " = "
              << graph.evaluate(argv[4])->toJson().dump() << '\n';
    for (const auto& [id, s] : graph.stats().nodes)
      std::cout << id << ": " << s.evaluations << " evaluation(s), " << s.cacheHits
                << " cache hit(s)\n";
  } catch (const vaultgraph::GraphError& e) {
    std::cerr << e.what() << '\n';
    return 1;
  } catch (const vaultgraph::EvaluationError& e) {
    std::cerr << e.what() << '\n';
    return 3;
  }
  return 0;
}
