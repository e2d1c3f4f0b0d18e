// A live graph: a validated GraphSpec plus the state that makes re-evaluation lazy.
//
// Worked example. Take   pts(PointSet) -> w(Weights) -> rt(RegularTriangulate) -> hs.
//  1. evaluate("vault") pulls hs; hs needs rt, rt needs w and pts: all four run once.
//  2. evaluate("vault") again: every node is clean, its entry cached: nothing runs.
//  3. setParam("w.value", 2) marks w, rt and hs dirty (the downstream cone of w); pts stays
//     clean. evaluate("vault") recomputes w's key; it is new, so w runs; rt's key (which
//     includes the content hash of w's output) is new too, so rt runs, and so on.
//  4. setParam("w.value", 1): the keys are those of step 1, still in the cache: cache hits,
//     nothing runs.
//  5. Early cut-off: if w's new output hashes equal to its previous one, rt's key is
//     unchanged and rt (and everything below) is a cache hit although w re-ran.
//
// Cost: a pull of a clean, cached output is one lookup; a dirty node costs one key hash and
// one cache lookup before anything runs. The first call validates nothing more: the spec
// was validated when loading.
//
// A node's exception becomes an EvaluationError naming the node and the requested output;
// evaluateAll() collects them per output and keeps evaluating the others. Evaluation is
// single-threaded per Graph and deterministic. A Graph is movable, not copyable; several
// Graphs may share one Cache (also across threads).
#pragma once

#include <atomic>
#include <cstddef>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "vaultgraph/engine/cache.hpp"
#include "vaultgraph/engine/graph_spec.hpp"

namespace vaultgraph {

struct NodeStats {
  std::size_t evaluations = 0;  ///< compute calls
  std::size_t cacheHits = 0;    ///< times the node's outputs came from the cache instead
  std::size_t failures = 0;     ///< compute calls that threw
  double seconds = 0;           ///< time inside compute
  nlohmann::json notes = nlohmann::json::object();  ///< ComputeContext::note of the last compute
};

struct GraphStats {
  std::map<std::string, NodeStats> nodes;  ///< by node id
  CacheStats cache;
  nlohmann::json toJson() const;
};

/// The result of one graph output in evaluateAll().
struct OutputResult {
  std::string name;
  ValuePtr value;                       ///< null when it failed
  std::vector<Diagnostic> diagnostics;  ///< why it failed
};

struct GraphOptions {
  GraphOptions() = default;
  GraphOptions(std::shared_ptr<Cache> c, std::set<std::string> t = {})  // NOLINT: implicit ok
      : cache(std::move(c)), transient(std::move(t)) {}
  std::shared_ptr<Cache> cache;  ///< shared cache; a private 1 GiB one when null
  /// Nodes whose results are kept only in this graph (its latest result per node) instead of
  /// the shared cache. Sweeps use it for the nodes below the varied params: their keys differ
  /// from row to row, so caching them would only fill the cache with values never asked for
  /// again (and make every row write fresh memory).
  std::set<std::string> transient;
};

class Graph {
 public:
  Graph(GraphSpec spec, const Registry& registry, GraphOptions options = {});
  /// Loads and validates; throws GraphError.
  static Graph fromFile(const std::string& path, const Registry& registry,
                        GraphOptions options = {});
  static Graph fromString(std::string_view text, const Registry& registry,
                          const std::string& name = "<string>", GraphOptions options = {});
  ~Graph();
  Graph(Graph&&) noexcept;
  Graph& operator=(Graph&&) noexcept;

  const GraphSpec& spec() const;
  /// Graph output names, sorted.
  std::vector<std::string> outputNames() const;

  /// Sets `node.param` (validated like the file; throws GraphError) and invalidates the
  /// downstream cone of that node. Setting the current value changes nothing.
  void setParam(std::string_view address, const nlohmann::json& value);
  /// Current value of `node.param` (defaults filled in); throws GraphError when unknown.
  nlohmann::json param(std::string_view address) const;

  /// A graph output by name, or any node output as "node.port". Throws GraphError for an
  /// unknown name, EvaluationError when a node failed.
  ValuePtr evaluate(std::string_view outputOrPort);
  /// Every graph output, in name order; failures are reported per output.
  std::vector<OutputResult> evaluateAll();

  /// Re-reads the file the graph came from (or `text` when given), validates it and keeps
  /// the cache: nodes whose type, params and inputs are unchanged are cache hits. Stats of
  /// nodes that still exist are kept. Throws GraphError and leaves the graph as it was.
  void reload();
  void reloadFromString(std::string_view text);

  GraphStats stats() const;
  void resetStats();
  Cache& cache();

  void setProgressHandler(ProgressHandler handler);
  /// Asks running computes to stop (they see ComputeContext::cancelled()); the evaluation
  /// then fails with "cancelled". Cleared at the start of the next evaluate call.
  void cancel();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vaultgraph
