// `vaultgraph run GRAPH [--set node.param=JSON]... [--out DIR] [--format LIST] [--stats]
// [--keep-going]`: evaluates every graph output and writes the chosen files of each (or
// prints them as one JSON object).
#include <algorithm>
#include <chrono>
#include <iostream>
#include <set>

#include "byte_size.hpp"
#include "commands.hpp"
#include "diagnostics_output.hpp"
#include "output_files.hpp"
#include "output_formats.hpp"
#include "resident_memory.hpp"
#include "set_assignment.hpp"
#include "vaultgraph/engine/json_text.hpp"

namespace vaultgraph::cli {

namespace {

/// Writes the chosen files of every output that has a value into `dir`, all or nothing.
/// `formats` (from --format) replaces every output's own choice. Returns --stats' "files"
/// record; throws naming the file on failure.
nlohmann::json writeOutputFiles(const std::string& dir, const Graph& graph,
                                const std::vector<OutputResult>& results,
                                const std::optional<std::vector<std::string>>& formats) {
  const auto start = std::chrono::steady_clock::now();
  const std::size_t residentBefore = residentBytes();
  resetPeakResident();
  const std::vector<std::string> defaults = defaultFormats();
  StagedFiles files(dir);
  std::set<std::string> unwritten;  // --format names no value knew
  if (formats) unwritten.insert(formats->begin(), formats->end());
  for (const OutputResult& r : results) {
    if (!r.value) continue;
    const auto chosen = graph.spec().outputFormats.find(r.name);
    const bool perOutput = !formats && chosen != graph.spec().outputFormats.end();
    const std::vector<std::string>& wanted = formats     ? *formats
                                             : perOutput ? chosen->second
                                                         : defaults;
    const std::vector<std::string> missing = files.stageValue(r.name, *r.value, wanted);
    for (const std::string& f : wanted)
      if (std::find(missing.begin(), missing.end(), f) == missing.end()) unwritten.erase(f);
    if (perOutput)
      for (const std::string& f : missing)
        std::cerr << "note: output '" << r.name << "' (a " << r.value->typeName() << ") has no "
                  << f << " format\n";
  }
  for (const std::string& f : unwritten)
    std::cerr << "note: --format " << f << ": no output has that format\n";
  files.commit();
  return {
      {"count", files.fileCount()},
      {"bytes", files.bytes()},
      {"seconds", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()},
      {"resident_bytes_before", residentBefore},
      {"peak_resident_bytes", peakResidentBytes()}};
}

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
  std::optional<std::vector<std::string>> formats;  // --format: replaces every output's choice
  if (options.formatsGiven) {
    std::string error;
    formats = parseFormatList(options.formats, error);
    if (!formats) {
      std::cerr << "error: --format: " << error << '\n';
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
    if (!r.value) failed = true;
  printFailures(results);
  nlohmann::json stats = graph->stats().toJson();
  int exitCode = failed ? kNodeFailed : kOk;

  if (!failed || options.keepGoing) {
    if (options.outDir.empty()) {
      nlohmann::json all = nlohmann::json::object();
      for (const OutputResult& r : results)
        if (r.value) all[r.name] = r.value->toJson();
      writeJson(std::cout, all);
      std::cout << '\n';
    } else {
      try {
        stats["files"] = writeOutputFiles(options.outDir, *graph, results, formats);
      } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << '\n';
        exitCode = kInvalid;
      }
    }
  } else if (!options.outDir.empty()) {
    std::cerr << "note: nothing written to " << options.outDir
              << " (an output failed; --keep-going writes the others)\n";
  }
  if (options.stats) std::cerr << stats.dump(2) << '\n';
  return exitCode;
}

}  // namespace vaultgraph::cli
