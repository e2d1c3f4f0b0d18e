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

std::string hex(std::uint64_t h) {
  h ^= h >> 29;  // spread the high bits' differences into the printed low ones too
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

}  // namespace

bool isPoints3(const ValueArray& array) {
  return array.element == ValueArray::Element::float64 && array.shape.size() == 2 &&
         array.shape[1] == 3;
}

std::string xyDigest(const ValueArray& array) {
  std::uint64_t h = step(step(kOffsetBasis, ~std::uint64_t(0)), array.shape[0]);  // "xy", n
  const auto* p = static_cast<const unsigned char*>(array.data);
  for (std::size_t row = 0; row < array.shape[0]; ++row)
    for (std::size_t column = 0; column < 2; ++column) {
      std::uint64_t word;
      std::memcpy(&word, p + (3 * row + column) * 8, 8);
      h = step(h, word);
    }
  return hex(h);
}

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
  return hex(h);
}

}  // namespace vaultgraph::server
