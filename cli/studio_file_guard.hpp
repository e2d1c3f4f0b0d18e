// What `vaultgraph serve` refuses of the session protocol: the studio reads only the graph
// file and the files it names, so a WebSocket client cannot point a Path param elsewhere.
#pragma once

#include <optional>
#include <string>

#include "vaultgraph/vaultgraph.hpp"

namespace vaultgraph::cli {

/// The error reply (one JSON line) to a request `line` that the studio refuses — a `set` of
/// a Path param (e.g. PointSet's `file`) to another value than the one the graph file gives —
/// or nothing for every other request (handleSessionLine answers it, bad ones included).
std::optional<std::string> refusedByStudio(const Graph& graph, const std::string& line);

}  // namespace vaultgraph::cli
