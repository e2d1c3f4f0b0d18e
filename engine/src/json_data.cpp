// Depth-limited, located parsing of JSON data files (see json_data.hpp).
#include "vaultgraph/engine/json_data.hpp"

namespace vaultgraph {

namespace {

struct TextPosition {
  int line = 1, col = 1;
};

TextPosition positionOf(std::string_view text, std::size_t offset) {
  TextPosition p;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++p.line;
      p.col = 1;
    } else {
      ++p.col;
    }
  }
  return p;
}

[[noreturn]] void fail(std::string_view text, const std::string& file, std::size_t offset,
                       const std::string& message) {
  const TextPosition p = positionOf(text, offset);
  throw JsonDataError(file + ":" + std::to_string(p.line) + ":" + std::to_string(p.col) + ": " +
                      message);
}

/// The offset of the first '[' or '{' (outside strings) opened deeper than kMaxJsonDepth,
/// or npos. One pass, no recursion: nlohmann's own parser is iterative, but copying or
/// comparing a deep value recurses and overflows the stack.
std::size_t firstTooDeep(std::string_view text) {
  int depth = 0;
  bool inString = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) return i;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return std::string_view::npos;
}

}  // namespace

nlohmann::json parseJsonData(std::string_view text, const std::string& fileName) {
  if (std::size_t deep = firstTooDeep(text); deep != std::string_view::npos)
    fail(text, fileName, deep,
         "JSON nested too deeply (more than " + std::to_string(kMaxJsonDepth) + " levels)");
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // e.what() is "[json.exception.parse_error.101] parse error at line L, column C: WHY"
    std::string why = e.what();
    if (std::size_t colon = why.find(": ", why.find("column")); colon != std::string::npos)
      why.erase(0, colon + 2);
    fail(text, fileName, e.byte == 0 ? 0 : e.byte - 1, "JSON syntax error: " + why);
  }
}

}  // namespace vaultgraph
