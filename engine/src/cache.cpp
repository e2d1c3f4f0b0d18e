// Byte-budgeted LRU cache of node outputs (see cache.hpp).
#include "vaultgraph/engine/cache.hpp"

namespace vaultgraph {

Cache::Cache(std::size_t budgetBytes) : budget_(budgetBytes) {}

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
  auto it = slots_.find(key);
  if (it != slots_.end()) {
    bytes_ -= it->second.entry.bytes;
    lru_.erase(it->second.lru);
    slots_.erase(it);
  }
  if (entry.bytes > budget_) {
    ++evictions_;  // too large to keep at all
    return;
  }
  lru_.push_front(key);
  bytes_ += entry.bytes;
  slots_.emplace(key, Slot{std::move(entry), lru_.begin()});
  evictLocked();
}

void Cache::evictLocked() {
  while (bytes_ > budget_ && !lru_.empty()) {
    NodeKey victim = lru_.back();
    auto it = slots_.find(victim);
    bytes_ -= it->second.entry.bytes;
    slots_.erase(it);
    lru_.pop_back();
    ++evictions_;
  }
}

void Cache::clear() {
  std::lock_guard<std::mutex> lock(mutex_);
  slots_.clear();
  lru_.clear();
  bytes_ = 0;
}

void Cache::setBudget(std::size_t budgetBytes) {
  std::lock_guard<std::mutex> lock(mutex_);
  budget_ = budgetBytes;
  evictLocked();
}

CacheStats Cache::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return {slots_.size(), bytes_, budget_, evictions_};
}

}  // namespace vaultgraph
