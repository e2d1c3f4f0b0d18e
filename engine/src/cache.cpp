// Byte-budgeted LRU cache of node outputs with a history per node (see cache.hpp).
#include "vaultgraph/engine/cache.hpp"

#include <iterator>

namespace vaultgraph {

Cache::Cache(std::size_t budgetBytes, std::size_t history)
    : budget_(budgetBytes), history_(history) {}

std::optional<CacheEntry> Cache::find(NodeKey key) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = slots_.find(key);
  if (it == slots_.end()) return std::nullopt;
  lru_.splice(lru_.begin(), lru_, it->second.lru);
  return it->second.entry;
}

bool Cache::contains(NodeKey key) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return slots_.count(key) != 0;
}

bool Cache::claim(NodeKey key) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (claimed_.find(key) == claimed_.end()) {
    claimed_.emplace(key, 0);
    return true;
  }
  released_.wait(lock, [&] { return claimed_.find(key) == claimed_.end(); });
  return false;
}

void Cache::abandon(NodeKey key) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    claimed_.erase(key);
  }
  released_.notify_all();
}

void Cache::insert(NodeKey key, CacheEntry entry) {
  struct Release {
    Cache& c;
    NodeKey k;
    ~Release() { c.abandon(k); }
  } release{*this, key};  // after the entry is in place, waiters may look it up
  std::lock_guard<std::mutex> lock(mutex_);
  if (auto it = slots_.find(key); it != slots_.end()) eraseLocked(it);
  if (entry.bytes > budget_) {
    ++evictions_;  // too large to keep at all
    return;
  }
  const Hash64 owner = entry.owner;
  lru_.push_front(key);
  bytes_ += entry.bytes;
  slots_.emplace(key, Slot{std::move(entry), lru_.begin()});
  if (owner != 0) ++owned_[owner];
  trimOwnerLocked(owner);
  evictLocked();
}

void Cache::eraseLocked(std::unordered_map<NodeKey, Slot>::iterator it) {
  bytes_ -= it->second.entry.bytes;
  if (const Hash64 owner = it->second.entry.owner; owner != 0)
    if (auto o = owned_.find(owner); o != owned_.end() && --o->second == 0) owned_.erase(o);
  lru_.erase(it->second.lru);
  slots_.erase(it);
}

void Cache::trimOwnerLocked(Hash64 owner) {
  if (owner == 0 || history_ == 0) return;
  auto count = owned_.find(owner);
  // the owner's least recently used entries go first: walk from the back of the list (the
  // entry just inserted is at the front, so with history_ >= 1 it is never the one dropped)
  auto r = lru_.end();
  while (count != owned_.end() && count->second > history_ && r != lru_.begin()) {
    const auto victim = std::prev(r);
    const auto it = slots_.find(*victim);
    if (it->second.entry.owner != owner) {
      r = victim;
      continue;
    }
    eraseLocked(it);  // r (after the victim) stays valid
    ++evictions_;
    count = owned_.find(owner);
  }
}

void Cache::evictLocked() {
  while (bytes_ > budget_ && !lru_.empty()) {
    eraseLocked(slots_.find(lru_.back()));
    ++evictions_;
  }
}

void Cache::clear() {
  std::lock_guard<std::mutex> lock(mutex_);
  slots_.clear();
  lru_.clear();
  owned_.clear();
  bytes_ = 0;
}

void Cache::setBudget(std::size_t budgetBytes) {
  std::lock_guard<std::mutex> lock(mutex_);
  budget_ = budgetBytes;
  evictLocked();
}

CacheStats Cache::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return {slots_.size(), bytes_, budget_, evictions_, history_};
}

}  // namespace vaultgraph
