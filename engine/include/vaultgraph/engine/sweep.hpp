// Parametric sweeps: many evaluations of one graph with some params varied, each reporting
// a few scalar metrics. All points share one cache, so a node whose key is the same across
// points (everything upstream of the varied params) runs once for the whole sweep.
//
//   SweepSpec spec;                                   // or sweepFromGraph(graphSpec)
//   spec.axes.push_back(parseAxis("hs.loads", "[0.5, 1, 2]", false));
//   spec.metrics.push_back(parseMetric("rise=hs.network:rise"));
//   checkSweep(spec, graphSpec, registry);           // every error before any work
//   runSweep(graphSpec, registry, spec, sweepRows(spec), options);
//
// Rows are numbered 0..N-1 in a deterministic order (cartesian product with the first axis
// varying slowest, zipped lists, or seeded random / Latin-hypercube samples); results are
// delivered in that order whatever the number of threads. See docs/sweeps.md.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "vaultgraph/engine/cache.hpp"
#include "vaultgraph/engine/graph.hpp"

namespace vaultgraph {

/// One varied param and its values (or, when sampling, the range to sample from).
struct SweepAxis {
  std::string param;                   ///< "node.param"
  std::string spec;                    ///< as written, for messages
  std::vector<nlohmann::json> values;  ///< listed values (empty for a sampled range)
  bool isRange = false;                ///< a:b range to sample from (sampling only)
  bool log = false;                    ///< log-spaced / log-uniform
  double lo = 0, hi = 0;
};

/// A metric: NAME=node.port[:field] (or NAME=OUTPUT[:field] for a graph output).
struct SweepMetric {
  std::string name;
  std::string target;  ///< "node.port" or a graph output name
  std::string field;   ///< a published metric of the node type, or a path into a Record
};

struct SweepSpec {
  std::vector<SweepAxis> axes;
  bool zip = false;               ///< pair the i-th values of every axis instead of the product
  std::size_t samples = 0;        ///< > 0: sample this many points instead
  std::string method = "random";  ///< "random" or "lhs" (Latin hypercube)
  std::uint64_t seed = 1;
  std::vector<SweepMetric> metrics;
};

/// Parses SPEC: "a:b:n" (n values, linear, ends included), "log:a:b:n" (geometric), or a
/// JSON list. With `sampling`, also "a:b" and "log:a:b" (ranges). Throws GraphError.
SweepAxis parseAxis(const std::string& param, const std::string& spec, bool sampling);
/// Parses "NAME=node.port[:field]". Throws GraphError.
SweepMetric parseMetric(const std::string& text);
/// The graph file's "sweep" block (empty spec when there is none). Throws GraphError with
/// the block's location.
SweepSpec sweepFromGraph(const GraphSpec& graph);

struct SweepRow {
  std::size_t index = 0;
  std::vector<nlohmann::json> values;  ///< one per axis
};
/// Every row of the sweep, in order. Throws GraphError (zip with unequal lengths ...).
std::vector<SweepRow> sweepRows(const SweepSpec& spec);

/// Checks, before any work: every axis names an existing param and all its values are
/// valid for it; every metric names an existing node and port and a field it publishes.
/// Throws GraphError with every problem found.
void checkSweep(const SweepSpec& spec, const GraphSpec& graph);

struct SweepResult {
  std::size_t index = 0;
  std::vector<nlohmann::json> values;   ///< the varied values
  std::vector<nlohmann::json> metrics;  ///< one per metric (null when failed)
  bool ok = true;
  std::string error;  ///< the first diagnostic, formatted, when !ok
  double seconds = 0;
};

struct SweepOptions {
  int jobs = 1;                  ///< worker threads
  std::shared_ptr<Cache> cache;  ///< shared by every point; a fresh one when null
  /// Called once per row, in row order (from whichever thread completes the gap).
  std::function<void(const SweepResult&)> onResult;
  /// Called after each row with (rows done, rows total); from worker threads.
  std::function<void(std::size_t, std::size_t)> progress;
};

struct SweepStats {
  GraphStats graph;  ///< per-node statistics summed over every worker's graph
  std::size_t rows = 0, failed = 0;
  double seconds = 0;
};

/// Evaluates `rows` (any subset of sweepRows(spec), e.g. one shard) on `options.jobs` threads.
SweepStats runSweep(const GraphSpec& graph, const Registry& registry, const SweepSpec& spec,
                    const std::vector<SweepRow>& rows, const SweepOptions& options);

/// The rows of shard k of n (0-based k): every row whose index % n == k.
std::vector<SweepRow> shardRows(const std::vector<SweepRow>& rows, std::size_t k, std::size_t n);

}  // namespace vaultgraph
