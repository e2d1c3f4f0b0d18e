// `vaultgraph run GRAPH [--set node.param=JSON]... [--out DIR] [--stats] [--keep-going]`:
// evaluates every graph output and writes them (or prints them as one JSON object).
#include <algorithm>
#include <iostream>

#include "byte_size.hpp"
#include "commands.hpp"
#include "diagnostics_output.hpp"
#include "json_writer.hpp"
#include "output_files.hpp"
#include "set_assignment.hpp"

namespace vaultgraph::cli {

namespace {

/// Prints each failure once, naming every output that it failed: outputs downstream of one
/// failed node share its diagnostic, which differs only in "(while evaluating 'NAME')".
void printFailures(const std::vector<OutputResult>& results) {
  struct Failure {
    std::vector<Diagnostic> diagnostics;  ///< without the "(while evaluating ...)" suffix
    std::vector<std::string> outputs;
  };
  auto same = [](const Diagnostic& a, const Diagnostic& b) {
    return a.message == b.message && a.pointer == b.pointer && a.node == b.node &&
           a.at.file == b.at.file && a.at.line == b.at.line && a.at.col == b.at.col;
  };
  std::vector<Failure> failures;
  for (const OutputResult& r : results) {
    if (r.value || r.diagnostics.empty()) continue;
    std::vector<Diagnostic> d = r.diagnostics;
    const std::string suffix = " (while evaluating '" + r.name + "')";
    std::string& message = d.front().message;
    if (message.size() >= suffix.size() &&
        message.compare(message.size() - suffix.size(), suffix.size(), suffix) == 0)
      message.erase(message.size() - suffix.size());
    auto known = std::find_if(failures.begin(), failures.end(), [&](const Failure& f) {
      return std::equal(f.diagnostics.begin(), f.diagnostics.end(), d.begin(), d.end(), same);
    });
    if (known != failures.end())
      known->outputs.push_back(r.name);
    else
      failures.push_back({std::move(d), {r.name}});
  }
  for (Failure& f : failures) {
    std::string names;
    for (std::size_t i = 0; i < f.outputs.size(); ++i)
      names += (i ? ", '" : "'") + f.outputs[i] + "'";
    f.diagnostics.front().message += " (while evaluating " + names + ")";
    printDiagnostics(f.diagnostics);
  }
}

}  // namespace

int runCommand(const RunOptions& options) {
  GraphOptions graphOptions;
  // (main's --cache-budget validator has checked the size)
  if (!options.cacheBudget.empty())
    graphOptions.cache = std::make_shared<Cache>(parseBytes(options.cacheBudget));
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
    if (!r.value) failed = true;
  printFailures(results);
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
