// JSON text for files a person may open and a program must read fast: objects indented two
// spaces per level, short arrays of scalars (<= 8, e.g. a vertex [x, y, z]) on one line, every
// longer array one element per line. Written straight to a stream: a 10^6-vertex network is
// never held as one string. Scalars are formatted by nlohmann-json (shortest round-trip).
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>

namespace vaultgraph::cli {

/// Writes `value` at nesting depth `indent` (the first line is not indented).
void writeJson(std::ostream& out, const nlohmann::json& value, int indent = 0);

}  // namespace vaultgraph::cli
