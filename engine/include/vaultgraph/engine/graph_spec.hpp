// A graph file, parsed and validated: what the file says, in a form the evaluator can run.
//
// Loading checks everything it can before any node runs and reports every error at once
// (see docs/graph-format.md): JSON syntax, duplicate keys, the format version, unknown node
// types / params / inputs / outputs (with "did you mean"), param types, ranges, enums and
// finiteness, links to missing nodes or ports, type mismatches across links, missing
// required inputs, cycles, and graph outputs that name missing ports.
#pragma once

#include <array>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "vaultgraph/engine/diagnostic.hpp"
#include "vaultgraph/engine/json_source.hpp"
#include "vaultgraph/engine/registry.hpp"

namespace vaultgraph {

/// The graph format version this build reads and writes.
inline constexpr int kGraphFormatVersion = 1;

/// The file formats a graph output may ask for with "formats" (docs/formats.md). The engine
/// only checks the names; a value writes those of them it knows (every value knows "json").
inline constexpr std::array<std::string_view, 6> kOutputFormats = {"json", "obj", "ply", "svg",
                                                                   "compas", "glb"};

/// "node.port": an output port of a node.
struct PortRef {
  std::string node;
  std::string port;
  std::string str() const { return node + "." + port; }
  bool operator==(const PortRef& o) const { return node == o.node && port == o.port; }
};

struct NodeSpec {
  std::string id;
  const NodeType* type = nullptr;
  nlohmann::json params;                  ///< complete: defaults filled in, numbers canonical
  std::map<std::string, PortRef> inputs;  ///< input name -> upstream output
  std::string pointer;                    ///< "/nodes/ID"
};

struct GraphSpec {
  std::string file;                        ///< the name used in diagnostics
  std::string baseDir;                     ///< Path params are relative to it (file's folder)
  std::vector<NodeSpec> nodes;             ///< in a deterministic topological order
  std::map<std::string, PortRef> outputs;  ///< graph output name -> port
  /// graph output name -> the formats its "formats" list chose (absent: the default set)
  std::map<std::string, std::vector<std::string>> outputFormats;
  LocatedJson source;    ///< the parsed file, for locating later errors
  nlohmann::json sweep;  ///< the optional "sweep" block (null if absent)

  const NodeSpec* findNode(std::string_view id) const;
};

/// Parses and validates a graph. Throws GraphError carrying every diagnostic found.
GraphSpec parseGraph(std::string_view text, const std::string& fileName, const Registry& registry);

/// Reads `path` and parses it; an unreadable file is a GraphError too.
GraphSpec loadGraphFile(const std::string& path, const Registry& registry);

/// `path` resolved against `baseDir` (absolute paths are kept).
std::string resolveGraphPath(const std::string& baseDir, const std::string& path);

/// Why a Path param `path` (resolved against `baseDir`) cannot be read, as the end of a
/// "param 'file' ..." message ("names a file that is a directory: ..."), or "" when it can.
std::string pathProblem(const std::string& baseDir, const std::string& path);

/// Checks one param value against its spec and returns it in canonical form (Number as
/// double, Integer as int64). Returns "" in `error` on success.
nlohmann::json canonicalParam(const ParamSpec& spec, const nlohmann::json& value,
                              std::string& error);

}  // namespace vaultgraph
