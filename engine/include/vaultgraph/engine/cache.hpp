// The value cache: node key -> that node's output values, with a byte budget (LRU) and a
// history per node (LRU too).
//
// What a live studio keeps (issue 14): every slider move of a node's param gives that node,
// and the cone below it, outputs under new keys. With the byte budget alone all of them stay
// until 1 GiB is full (a 10^5-vertex thrust network is ~17 MB: ~60 moves), so every move's
// outputs are fresh memory that the kernel zeroes on first touch (clear_page: 12 % of a move
// at 10^5 here). The history keeps the last `history` (default 8) outputs of each node, by
// recency of use: the last 8 values of a slider come back from the cache, an older one is
// recomputed, and the memory of the evicted one is reused by the next move (the heap never
// shrinks, process_memory.hpp). An entry's node is CacheEntry::owner (the evaluator sets it
// from the node id and type); entries without an owner count only against the byte budget.
// Sweeps make their cache with history 0 (sweep.cpp): a node on the fastest axis is revisited
// on every pass of the slower ones and must stay cached.
//
// Keys are 64-bit hashes (see node_type.hpp for what goes into them); the cache never holds
// descriptors or graph references, so one cache can serve several graphs (reload, sweeps).
// Keys do not survive a change of a node type's version. Values are shared, not copied:
// evicting an entry only drops the cache's reference. Thread-safe.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <list>
#include <mutex>
#include <optional>
#include <unordered_map>
#include <vector>

#include "vaultgraph/engine/hash.hpp"
#include "vaultgraph/engine/value.hpp"

namespace vaultgraph {

using NodeKey = Hash64;

struct CacheEntry {
  std::vector<ValuePtr> outputs;     ///< one per output port, in declaration order
  std::vector<Hash64> outputHashes;  ///< content identity of each output
  std::size_t bytes = 0;
  /// the node that produced it (Graph: its id and type hashed; 0: none, no history limit)
  Hash64 owner = 0;
};

struct CacheStats {
  std::size_t entries = 0;
  std::size_t bytes = 0;
  std::size_t budgetBytes = 0;
  std::size_t evictions = 0;
  std::size_t history = 0;  ///< outputs kept per owner (0: no limit)
};

class Cache {
 public:
  /// Outputs kept per node by default (header): the last 8 values of a slider.
  static constexpr std::size_t kDefaultHistory = 8;
  /// Default budget: 1 GiB; `history` outputs per owner at most (0: no limit).
  explicit Cache(std::size_t budgetBytes = std::size_t(1) << 30,
                 std::size_t history = kDefaultHistory);

  /// The entry for `key` (marking it most recently used), or nullopt.
  std::optional<CacheEntry> find(NodeKey key);
  bool contains(NodeKey key) const;
  /// Inserts (or replaces) an entry, then evicts the least recently used entry of the same
  /// owner while it has more than `history`, and least recently used entries until the
  /// total is within budget. An entry larger than the whole budget is not kept.
  void insert(NodeKey key, CacheEntry entry);
  /// Claims the right to compute `key`, so that graphs sharing this cache on several threads
  /// compute each key once. Returns true: the caller computes and must then insert() or
  /// abandon(). Returns false: another thread held the claim and has finished; look the key
  /// up again (it may be absent if that compute failed or was too large to keep).
  /// Blocks while another thread holds the claim. Callers must not claim a second key while
  /// holding one (the evaluator claims only when a node's inputs are ready).
  bool claim(NodeKey key);
  /// Releases a claim without a result (the compute failed).
  void abandon(NodeKey key);
  void clear();
  void setBudget(std::size_t budgetBytes);
  CacheStats stats() const;

 private:
  struct Slot {
    CacheEntry entry;
    std::list<NodeKey>::iterator lru;
  };
  void evictLocked();
  void eraseLocked(std::unordered_map<NodeKey, Slot>::iterator it);
  void trimOwnerLocked(Hash64 owner);
  mutable std::mutex mutex_;
  std::condition_variable released_;
  std::unordered_map<NodeKey, int> claimed_;  ///< keys being computed -> waiting threads
  std::unordered_map<NodeKey, Slot> slots_;
  std::list<NodeKey> lru_;  ///< front = most recently used
  std::size_t bytes_ = 0;
  std::size_t budget_;
  std::size_t history_;
  std::unordered_map<Hash64, std::size_t> owned_;  ///< owner -> its entries (owner != 0)
  std::size_t evictions_ = 0;
};

}  // namespace vaultgraph
