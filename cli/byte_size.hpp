// Parsing byte sizes given on the command line: "512M", "2G", "1048576".
#pragma once

#include <stdexcept>
#include <string>

namespace vaultgraph::cli {

/// Bytes of "N", "NK", "NM", "NG" (optionally with a trailing B); throws std::invalid_argument.
inline std::size_t parseBytes(const std::string& text) {
  std::size_t pos = 0;
  double v = std::stod(text, &pos);
  std::string unit = text.substr(pos);
  double scale = unit.empty() || unit == "B"   ? 1
                 : unit == "K" || unit == "KB" ? 1024.0
                 : unit == "M" || unit == "MB" ? 1024.0 * 1024
                 : unit == "G" || unit == "GB" ? 1024.0 * 1024 * 1024
                                               : -1;
  if (scale < 0 || v < 0) throw std::invalid_argument(text);
  return std::size_t(v * scale);
}

}  // namespace vaultgraph::cli
