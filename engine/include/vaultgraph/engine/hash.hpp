// 64-bit content hashing (xxHash XXH3) for cache keys and value identities.
// Hashes are stable for one build of vaultgraph; they are never written to files that
// another version must read.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string_view>
#include <type_traits>
#include <vector>

namespace vaultgraph {

using Hash64 = std::uint64_t;

/// One-shot hash of a byte range.
Hash64 hashBytes(const void* data, std::size_t size, Hash64 seed = 0);

/// Streaming hasher. Add plain values, strings and vectors of plain values.
class Hasher {
 public:
  Hasher();
  ~Hasher();
  Hasher(const Hasher&) = delete;
  Hasher& operator=(const Hasher&) = delete;

  Hasher& addBytes(const void* data, std::size_t size);
  Hasher& add(std::string_view s) {
    add(static_cast<std::uint64_t>(s.size()));
    return addBytes(s.data(), s.size());
  }
  template <class T, class = std::enable_if_t<std::is_trivially_copyable_v<T>>>
  Hasher& add(const T& v) {
    return addBytes(&v, sizeof(T));
  }
  template <class T>
  Hasher& add(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>, "hash element by element instead");
    add(static_cast<std::uint64_t>(v.size()));
    return addBytes(v.data(), v.size() * sizeof(T));
  }
  Hash64 digest() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace vaultgraph
