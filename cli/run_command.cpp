// `vaultgraph run GRAPH [--set node.param=JSON]... [--out DIR] [--stats] [--keep-going]`:
// evaluates every graph output and writes them (or prints them as one JSON object).
#include <iostream>

#include "byte_size.hpp"
#include "commands.hpp"
#include "diagnostics_output.hpp"
#include "json_writer.hpp"
#include "output_files.hpp"
#include "set_assignment.hpp"

namespace vaultgraph::cli {

int runCommand(const RunOptions& options) {
  GraphOptions graphOptions;
  if (!options.cacheBudget.empty()) {
    try {
      graphOptions.cache = std::make_shared<Cache>(parseBytes(options.cacheBudget));
    } catch (const std::exception&) {
      std::cerr << "error: --cache-budget: expected bytes like 512M or 2G, found '"
                << options.cacheBudget << "'\n";
      return kUsage;
    }
  }
  std::optional<Graph> graph;
  try {
    graph.emplace(load(options.graph, graphOptions));
  } catch (const GraphError& e) {
    printDiagnostics(e.diagnostics());
    return kInvalid;
  }
  if (auto errors = applyAssignments(*graph, options.sets); !errors.empty()) {
    printDiagnostics(errors);
    return kInvalid;
  }

  std::vector<OutputResult> results = graph->evaluateAll();
  bool failed = false;
  for (const OutputResult& r : results)
    if (!r.value) {
      failed = true;
      printDiagnostics(r.diagnostics);
    }
  if (options.stats) std::cerr << graph->stats().toJson().dump(2) << '\n';

  if (!failed || options.keepGoing) {
    if (options.outDir.empty()) {
      nlohmann::json all = nlohmann::json::object();
      for (const OutputResult& r : results)
        if (r.value) all[r.name] = r.value->toJson();
      writeJson(std::cout, all);
      std::cout << '\n';
    } else {
      try {
        StagedFiles files(options.outDir);
        for (const OutputResult& r : results)
          if (r.value) files.stageValue(r.name, *r.value);
        files.commit();
      } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << '\n';
        return kInvalid;
      }
    }
  } else if (!options.outDir.empty()) {
    std::cerr << "note: nothing written to " << options.outDir
              << " (an output failed; --keep-going writes the others)\n";
  }
  return failed ? kNodeFailed : kOk;
}

}  // namespace vaultgraph::cli
