// Parsing byte sizes given on the command line: "512M", "2G", "1048576".
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace vaultgraph::cli {

/// The largest byte size accepted (2^62 bytes = 4 EiB): far above any real memory, and
/// representable in both double and size_t.
inline constexpr double kMaxBytes = 4611686018427387904.0;

/// Bytes of "N", "NK", "NM", "NG" (optionally with a trailing B), N a finite number >= 0;
/// throws std::invalid_argument for anything else, including sizes above kMaxBytes,
/// "inf" and "nan".
inline std::size_t parseBytes(const std::string& text) {
  std::size_t pos = 0;
  double v = 0;
  try {
    v = std::stod(text, &pos);
  } catch (const std::exception&) {  // not a number, or out of double's range
    throw std::invalid_argument(text);
  }
  std::string unit = text.substr(pos);
  double scale = unit.empty() || unit == "B"   ? 1
                 : unit == "K" || unit == "KB" ? 1024.0
                 : unit == "M" || unit == "MB" ? 1024.0 * 1024
                 : unit == "G" || unit == "GB" ? 1024.0 * 1024 * 1024
                                               : -1;
  const double bytes = v * scale;
  if (scale < 0 || !std::isfinite(v) || !(v >= 0) || !(bytes <= kMaxBytes))
    throw std::invalid_argument(text);
  return std::size_t(bytes);
}

}  // namespace vaultgraph::cli
