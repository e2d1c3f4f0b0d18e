// What every harness does first: the fuzzer's bytes as a string, or nothing when they are
// longer than the harness's cap (see fuzz/README.md, "Input size").
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace vaultgraph::fuzz {

/// Inputs above this are skipped: the known huge-input defects (deep nesting, headers that
/// claim huge counts) are fixed elsewhere, and small inputs keep the fuzzer fast.
constexpr std::size_t kDefaultMaxInput = std::size_t(64) << 10;

inline std::optional<std::string> fuzzInput(const std::uint8_t* data, std::size_t size,
                                            std::size_t maxSize = kDefaultMaxInput) {
  if (size > maxSize) return std::nullopt;
  return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace vaultgraph::fuzz
