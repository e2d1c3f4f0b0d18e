// Fuzz harness: a graph file's text through the located JSON parser and the whole of graph
// validation with the built-in node types (what `vaultgraph validate` does, in process).
#include <cstddef>
#include <cstdint>

#include "fuzz_input.hpp"
#include "vaultgraph/vaultgraph.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto text = vaultgraph::fuzz::fuzzInput(data, size);
  if (!text) return 0;
  const vaultgraph::LocatedJson parsed = vaultgraph::parseLocatedJson(*text, "fuzz.json");
  for (const vaultgraph::Diagnostic& d : parsed.diagnostics)
    (void)d.format();
  try {
    (void)vaultgraph::parseGraph(*text, "fuzz.json", vaultgraph::builtinRegistry());
  } catch (const vaultgraph::GraphError& e) {
    for (const vaultgraph::Diagnostic& d : e.diagnostics())
      (void)d.format();
  }
  return 0;
}
