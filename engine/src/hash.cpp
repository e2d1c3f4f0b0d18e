// xxHash (XXH3, 64 bit) behind a small interface, so xxhash.h stays out of public headers.
#include "vaultgraph/engine/hash.hpp"

#include <xxhash.h>

namespace vaultgraph {

Hash64 hashBytes(const void* data, std::size_t size, Hash64 seed) {
  return XXH3_64bits_withSeed(data, size, seed);
}

struct Hasher::State {
  XXH3_state_t* xxh = XXH3_createState();
  ~State() { XXH3_freeState(xxh); }
};

Hasher::Hasher() : state_(std::make_unique<State>()) {
  if (!state_->xxh) throw std::bad_alloc();
  XXH3_64bits_reset(state_->xxh);
}
Hasher::~Hasher() = default;

Hasher& Hasher::addBytes(const void* data, std::size_t size) {
  XXH3_64bits_update(state_->xxh, data, size);
  return *this;
}

Hash64 Hasher::digest() const {
  return XXH3_64bits_digest(state_->xxh);
}

}  // namespace vaultgraph
