// Filters that keep a harness useful while a known defect is being fixed on another branch:
// without them the fuzzer would stop at the same crash every run. Delete a filter (and its
// use) once its fix is merged; its crashing input waits in fuzz/pending/.
#pragma once

#include <cstddef>
#include <string_view>

namespace vaultgraph::fuzz {

/// Non-UTF-8 session lines crash the reply (fuzz/pending/session_line/non_utf8_op.txt).
/// Strict UTF-8 (RFC 3629: no overlong forms, surrogates or code points above U+10FFFF), as
/// nlohmann-json checks it when it writes a string.
inline bool isValidUtf8(std::string_view s) {
  auto byte = [&](std::size_t i) { return static_cast<unsigned char>(s[i]); };
  for (std::size_t i = 0; i < s.size();) {
    const unsigned c = byte(i);
    std::size_t length = 0;
    unsigned low = 0x80, high = 0xBF;  // the allowed range of the second byte
    if (c < 0x80)
      length = 1;
    else if (c >= 0xC2 && c <= 0xDF)
      length = 2;
    else if (c >= 0xE0 && c <= 0xEF)
      length = 3, low = c == 0xE0 ? 0xA0 : 0x80, high = c == 0xED ? 0x9F : 0xBF;
    else if (c >= 0xF0 && c <= 0xF4)
      length = 4, low = c == 0xF0 ? 0x90 : 0x80, high = c == 0xF4 ? 0x8F : 0xBF;
    if (length == 0 || i + length > s.size()) return false;
    for (std::size_t k = 1; k < length; ++k) {
      const unsigned b = byte(i + k);
      if (k == 1 ? (b < low || b > high) : (b >> 6) != 0x2) return false;
    }
    i += length;
  }
  return true;
}

}  // namespace vaultgraph::fuzz
