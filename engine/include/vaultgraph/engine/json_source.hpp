// A JSON parser that remembers where every value came from.
//
// nlohmann::json neither reports positions of values nor detects duplicate object keys (it
// keeps the last one silently). Graph files are written by hand, so every diagnostic must
// point at a line and column: this parser builds the same nlohmann::json value and, beside
// it, a map from JSON Pointer to source position. Duplicate keys are reported (the first
// occurrence is kept). A syntax error stops parsing and is the only diagnostic.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "vaultgraph/engine/diagnostic.hpp"

namespace vaultgraph {

struct LocatedJson {
  nlohmann::json value;                                  ///< null when a syntax error occurred
  std::unordered_map<std::string, SourceLoc> locations;  ///< JSON Pointer -> where its value starts
  std::vector<Diagnostic> diagnostics;                   ///< syntax errors and duplicate keys
  bool syntaxOk = true;

  /// Location of `pointer`, or of its nearest ancestor that has one.
  SourceLoc locate(std::string_view pointer) const;
};

/// Parses RFC 8259 JSON. Numbers without fraction or exponent that fit become integers;
/// numbers too large for a double become +-infinity (validation reports them as non-finite).
LocatedJson parseLocatedJson(std::string_view text, const std::string& fileName);

/// The offset of the first byte of `text` that does not belong to a well-formed UTF-8
/// sequence (overlong forms, surrogates and code points above U+10FFFF included), or npos.
std::size_t invalidUtf8Offset(std::string_view text);

/// Appends one reference token to a JSON Pointer, escaping '~' and '/'.
std::string appendPointer(const std::string& pointer, std::string_view token);

}  // namespace vaultgraph
