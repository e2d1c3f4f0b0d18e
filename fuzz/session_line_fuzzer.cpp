// Fuzz harness: session request lines (`vaultgraph session`), handled in process on a fresh
// small graph. Each line of the input is one request, as on the session's stdin.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "fuzz_graphs.hpp"
#include "fuzz_input.hpp"
#include "session_line.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto text = vaultgraph::fuzz::fuzzInput(data, size);
  if (!text) return 0;
  vaultgraph::Graph graph = vaultgraph::loadString(vaultgraph::fuzz::kFuzzGraph, "fuzz.json");
  std::istringstream lines(*text);
  std::string line;
  bool more = true;
  while (more && std::getline(lines, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos)
      (void)vaultgraph::cli::handleSessionLine(graph, line, more);
  return 0;
}
