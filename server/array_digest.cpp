// The array digest of array_digest.hpp: a word-wise FNV-style hash (xor a 64-bit word, then
// multiply by an odd constant, both bijections of the state, so changing any one word always
// changes the result), ~2 bytes per cycle: ~3 ms for the 12 MB of a 10^5-vertex network.
#include "array_digest.hpp"

#include <cstdint>
#include <cstdio>
#include <cstring>

namespace vaultgraph::server {

namespace {

constexpr std::uint64_t kOffsetBasis = 0xcbf29ce484222325ull;  // FNV-1a 64-bit
constexpr std::uint64_t kPrime = 0x100000001b3ull;

std::uint64_t step(std::uint64_t h, std::uint64_t word) {
  return (h ^ word) * kPrime;
}

}  // namespace

std::string arrayDigest(const ValueArray& array, std::size_t bytes) {
  std::uint64_t h = step(kOffsetBasis, std::uint64_t(array.element));
  for (std::size_t s : array.shape)
    h = step(h, s);
  h = step(h, bytes);
  const auto* p = static_cast<const unsigned char*>(array.data);
  std::size_t i = 0;
  for (; i + 8 <= bytes; i += 8) {
    std::uint64_t word;
    std::memcpy(&word, p + i, 8);
    h = step(h, word);
  }
  if (i < bytes) {  // the last partial word, zero-padded (the length is already in h)
    std::uint64_t word = 0;
    std::memcpy(&word, p + i, bytes - i);
    h = step(h, word);
  }
  h ^= h >> 29;  // spread the high bits' differences into the printed low ones too
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

}  // namespace vaultgraph::server
