// Test-only node types for the engine tests. They count nothing themselves: the engine's
// statistics are what the tests check.
//
//   Source  param value            -> out value (Number)
//   Add     in a, b (optional)     -> out sum = a + b + param offset
//   Floor   in x                   -> out value = floor(x)   (for early cut-off)
//   Split   in x                   -> out int_part, frac_part (two outputs)
//   Fail    in x, param fail       -> out value = x, or throws when fail is true
//   Blob    param bytes, tag       -> out blob of approxBytes = bytes (for the LRU budget)
//   Spin    in x, param steps      -> out value = x; checks cancellation and reports progress
//   Opaque  in x                   -> out value without a content hash (no early cut-off)
//   ReadFile param file (path)     -> out text (String): the file's bytes
//   Values  params flag, text, list, count, locked (not linkable)
//                                  -> out flag, text, list, record, integer, blob
#pragma once

#include <atomic>

#include "vaultgraph/engine.hpp"

namespace vaultgraph::test {

/// A registry holding the test node types above.
const Registry& testRegistry();

/// The engine's counters of node `id`: compute calls and cache hits.
inline std::size_t evals(const Graph& g, const std::string& id) {
  return g.stats().nodes.at(id).evaluations;
}
inline std::size_t hits(const Graph& g, const std::string& id) {
  return g.stats().nodes.at(id).cacheHits;
}
/// A Number value's double.
inline double number(const ValuePtr& v) {
  return dynamic_cast<const NumberValue&>(*v).value;
}

/// Incremented by every Spin step; the cancellation test cancels from inside.
extern std::atomic<int> spinSteps;
extern std::atomic<Graph*> spinCancelTarget;

struct BlobValue final : Value {
  BlobValue(std::size_t n, std::int64_t t) : bytes(n), tag(t) {}
  std::size_t bytes;
  std::int64_t tag;
  static constexpr std::string_view kTypeName = "Blob";
  std::string_view typeName() const override { return kTypeName; }
  std::size_t approxBytes() const override { return bytes; }
  std::optional<Hash64> contentHash() const override {
    Hasher h;
    h.add(kTypeName).add(bytes).add(tag);
    return h.digest();
  }
  nlohmann::json toJson() const override { return {{"bytes", bytes}, {"tag", tag}}; }
};

}  // namespace vaultgraph::test
