// Parsing JSON data files (COMPAS / RhinoVAULT sessions, domain files, fitted meshes): the
// same nesting limit as graph files, and syntax errors located as FILE:LINE:COL. Unlike
// parseLocatedJson it keeps no positions, so that files of millions of values stay cheap.
#pragma once

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <string_view>

namespace vaultgraph {

/// The nesting limit of every JSON text the project reads: graph files, session lines, --set
/// values and data files. Deeper input is a located error, never a deep recursion.
inline constexpr int kMaxJsonDepth = 256;

/// Thrown by parseJsonData; what() is "FILE:LINE:COL: MESSAGE".
class JsonDataError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parses RFC 8259 JSON text read from `fileName`. Throws JsonDataError at the first syntax
/// error, invalid UTF-8, or array / object opened deeper than kMaxJsonDepth.
nlohmann::json parseJsonData(std::string_view text, const std::string& fileName);

}  // namespace vaultgraph
