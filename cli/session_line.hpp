// One request line of `vaultgraph session`, handled in process (the session command's loop
// and the fuzz harness both go through it).
#pragma once

#include <string>

#include "vaultgraph/vaultgraph.hpp"

namespace vaultgraph::cli {

/// Handles one request line on `graph` as `vaultgraph session` does for each line of stdin;
/// returns the reply as one line of JSON. `more` is set false after {"op":"quit"}.
std::string handleSessionLine(Graph& graph, const std::string& line, bool& more);

}  // namespace vaultgraph::cli
