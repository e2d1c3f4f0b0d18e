// Fuzz harness: `--set node.param=VALUE` assignments (one per input line) applied to a fresh
// small graph, their diagnostics formatted, then the graph's output evaluated, as
// `vaultgraph run --set ...` does.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_graphs.hpp"
#include "fuzz_input.hpp"
#include "set_assignment.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto text = vaultgraph::fuzz::fuzzInput(data, size);
  if (!text) return 0;
  vaultgraph::Graph graph = vaultgraph::loadString(vaultgraph::fuzz::kFuzzGraph, "fuzz.json");
  std::vector<std::string> sets;
  std::istringstream lines(*text);
  for (std::string line; std::getline(lines, line);)
    sets.push_back(line);
  const std::vector<vaultgraph::Diagnostic> errors = vaultgraph::cli::applyAssignments(graph, sets);
  for (const vaultgraph::Diagnostic& d : errors)
    (void)d.format();
  if (!errors.empty()) return 0;
  try {
    (void)graph.evaluate("rise_to_span")->toJson().dump();
  } catch (const vaultgraph::EvaluationError& e) {
    (void)e.diagnostics();  // e.g. a division by zero: reported, not a crash
  }
  return 0;
}
