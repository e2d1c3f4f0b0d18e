// Printing diagnostics on stderr, one per line.
#pragma once

#include <iostream>
#include <vector>

#include "vaultgraph/vaultgraph.hpp"

namespace vaultgraph::cli {

inline void printDiagnostics(const std::vector<Diagnostic>& diagnostics) {
  for (const Diagnostic& d : diagnostics)
    std::cerr << d.format() << '\n';
}

}  // namespace vaultgraph::cli
