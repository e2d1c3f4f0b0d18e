// Diagnostics: every error the engine reports carries a place (file, line, column, JSON
// Pointer) and, when it belongs to one, the node id. Printed as
//   FILE:LINE:COL: error: MESSAGE [node 'ID' at /json/pointer]
#pragma once

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace vaultgraph {

/// A position in a source text; line and column are 1-based, 0 when unknown.
struct SourceLoc {
  std::string file;
  int line = 0;
  int col = 0;
};

struct Diagnostic {
  SourceLoc at;
  std::string pointer;  ///< JSON Pointer into the graph file, "" when not applicable
  std::string node;     ///< node id, "" when the error is not about one node
  std::string message;

  /// `FILE:LINE:COL: error: MESSAGE [node 'ID' at /pointer]` (parts that are unknown omitted).
  std::string format() const;
  nlohmann::json toJson() const;
};

/// A diagnostic without a source position (errors in requests rather than files).
Diagnostic makeDiagnostic(std::string message, std::string node = {}, std::string pointer = {});

/// Formats one diagnostic per line.
std::string formatDiagnostics(const std::vector<Diagnostic>& diagnostics);

/// Base of the engine's exceptions: carries every diagnostic found, not only the first;
/// what() is their formatted text, one per line.
class DiagnosticError : public std::runtime_error {
 public:
  explicit DiagnosticError(std::vector<Diagnostic> diagnostics);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

/// Thrown for an invalid graph or an invalid request (bad param, unknown output ...).
class GraphError : public DiagnosticError {
 public:
  using DiagnosticError::DiagnosticError;
};

/// Thrown when a node's compute failed (or an input it needs failed) while evaluating an
/// output. The diagnostics name the node and the output that was asked for.
class EvaluationError : public DiagnosticError {
 public:
  using DiagnosticError::DiagnosticError;
};

}  // namespace vaultgraph
