// Diagnostic formatting and the two exception types that carry diagnostics.
#include "vaultgraph/engine/diagnostic.hpp"

#include <sstream>

namespace vaultgraph {

std::string Diagnostic::format() const {
  std::ostringstream out;
  if (!at.file.empty()) {
    out << at.file;
    if (at.line > 0) out << ':' << at.line << ':' << at.col;
    out << ": ";
  }
  out << "error: " << message;
  if (!node.empty() || !pointer.empty()) {
    out << " [";
    if (!node.empty()) out << "node '" << node << "'";
    if (!node.empty() && !pointer.empty()) out << ' ';
    if (!pointer.empty()) out << "at " << pointer;
    out << ']';
  }
  return out.str();
}

nlohmann::json Diagnostic::toJson() const {
  nlohmann::json j = {{"message", message}, {"text", format()}};
  if (!at.file.empty()) j["file"] = at.file;
  if (at.line > 0) {
    j["line"] = at.line;
    j["col"] = at.col;
  }
  if (!node.empty()) j["node"] = node;
  if (!pointer.empty()) j["pointer"] = pointer;
  return j;
}

Diagnostic makeDiagnostic(std::string message, std::string node, std::string pointer) {
  Diagnostic d;
  d.message = std::move(message);
  d.node = std::move(node);
  d.pointer = std::move(pointer);
  return d;
}

std::string formatDiagnostics(const std::vector<Diagnostic>& diagnostics) {
  std::string text;
  for (const Diagnostic& d : diagnostics) {
    if (!text.empty()) text += '\n';
    text += d.format();
  }
  return text;
}

DiagnosticError::DiagnosticError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(formatDiagnostics(diagnostics)), diagnostics_(std::move(diagnostics)) {}

}  // namespace vaultgraph
