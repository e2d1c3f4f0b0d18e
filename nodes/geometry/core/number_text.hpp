// Doubles as text through std::to_chars, for the file writers: far faster than a stream's
// printf path (whose multiprecision digit generation at %.17g dominated writing 10^6-vertex
// files) and independent of the locale.
//   os << Shortest{x}    the shortest text that reads back to the same double (PLY, JSON)
//   os << G6{x}          printf's %.6g (SVG coordinates)
//   os << JsonNumber{x}  Shortest, with ".0" kept on integral values as nlohmann-json writes
#pragma once

#include <charconv>
#include <ostream>
#include <string_view>

namespace vaultgraph::geometry {

struct Shortest {
  double v;
};
struct G6 {
  double v;
};
struct JsonNumber {
  double v;
};

inline std::ostream& operator<<(std::ostream& os, Shortest x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x.v);
  return os.write(buf, r.ptr - buf);
}
inline std::ostream& operator<<(std::ostream& os, G6 x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x.v, std::chars_format::general, 6);
  return os.write(buf, r.ptr - buf);
}
inline std::ostream& operator<<(std::ostream& os, JsonNumber x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x.v);
  os.write(buf, r.ptr - buf);
  if (std::string_view(buf, r.ptr - buf).find_first_of(".en") == std::string_view::npos) os << ".0";
  return os;
}

}  // namespace vaultgraph::geometry
