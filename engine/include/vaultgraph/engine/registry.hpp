// The registry of node types a graph may use. All node types are built in: nodes/ fills a
// registry explicitly at start-up (no plugin loading, no static-initialisation tricks).
// Tests build registries of their own test-only types.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "vaultgraph/engine/node_type.hpp"

namespace vaultgraph {

class Registry {
 public:
  /// Adds a type; throws std::logic_error when the name is taken or the descriptor is
  /// inconsistent (duplicate port names, a default outside its range ...).
  void add(NodeType type);
  const NodeType* find(std::string_view name) const;
  /// All types, sorted by name.
  std::vector<const NodeType*> types() const;

 private:
  std::map<std::string, NodeType, std::less<>> types_;
};

/// Names in `candidates` closest to `name` (edit distance, case-insensitive), best first.
std::vector<std::string> nearestNames(std::string_view name,
                                      const std::vector<std::string>& candidates,
                                      std::size_t maxResults = 3);

/// " (did you mean 'A' or 'B'?)" or "" when nothing is close.
std::string didYouMean(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace vaultgraph
