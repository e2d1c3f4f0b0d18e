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
#include <memory>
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
  /// param name -> the upstream output driving it; a linked param is absent from `params`
  /// (its value arrives at evaluation, checked by checkLinkedParam)
  std::map<std::string, PortRef> paramLinks;
  std::string pointer;  ///< "/nodes/ID"
  /// Nodes of an included sub-graph (id "INSTANCE/ID", docs/graph-format.md "Graphs as
  /// nodes") keep their own file: `source` to locate `pointer` in, `baseDir` for their Path
  /// params, and the note their diagnostics end with ("in graph included from
  /// OUTER:LINE:COL [node 'INSTANCE']"). Null / empty for the graph's own nodes.
  std::shared_ptr<const LocatedJson> source;
  std::string baseDir;
  std::string includedFrom;

  /// Every link into this node: its inputs, then its param links (each in name order).
  std::vector<const PortRef*> links() const;
};

/// An input that a graph declares for graphs that use it as a node: a name for one param of
/// one of its nodes ("inputs": {"span": {"param": "pts.size", "doc": "..."}}).
struct GraphInput {
  std::string param;  ///< the "node.param" it sets (of a flattened node when nested)
  std::string doc;
};

struct GraphSpec {
  std::string file;                        ///< the name used in diagnostics
  std::string baseDir;                     ///< Path params are relative to it (file's folder)
  std::vector<NodeSpec> nodes;             ///< in a deterministic topological order
  std::map<std::string, PortRef> outputs;  ///< graph output name -> port
  /// graph output name -> the formats its "formats" list chose (absent: the default set)
  std::map<std::string, std::vector<std::string>> outputFormats;
  std::map<std::string, GraphInput> inputs;  ///< the graph's declared inputs, by name
  /// "INSTANCE.INPUT" -> "INSTANCE/NODE.param": the inputs of included sub-graphs, settable
  /// under these names (--set, sessions, sweeps, hosts) like any param.
  std::map<std::string, std::string> paramAliases;
  /// "INSTANCE.OUTPUT" -> the flattened port: the outputs of included sub-graphs.
  std::map<std::string, PortRef> portAliases;
  LocatedJson source;    ///< the parsed file, for locating later errors
  nlohmann::json sweep;  ///< the optional "sweep" block (null if absent)

  const NodeSpec* findNode(std::string_view id) const;
  /// The "node.param" that `address` names: itself, or what a sub-graph input stands for.
  std::string resolveParamAddress(std::string_view address) const;
  /// The "node.port" that `port` names: itself, or the sub-graph output it stands for.
  std::string resolvePortAddress(std::string_view port) const;
  /// Where `node`'s pointer is located (its own file for sub-graph nodes) and its folder.
  const LocatedJson& sourceOf(const NodeSpec& node) const;
  const std::string& baseDirOf(const NodeSpec& node) const;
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
