// JSON text for files a person may open and a program must read fast: objects indented two
// spaces per level, short arrays of scalars (<= 8, e.g. a vertex [x, y, z]) on one line, every
// longer array one element per line. Written straight to a stream: a 10^6-vertex network is
// never held as one string. Scalars are formatted as nlohmann-json dumps them (shortest
// round-trip doubles, "1.0" for integral ones, null for non-finite).
//
// writeJson() lays out a document; JsonObjectStream writes the same bytes member by member,
// for values too large to build as a document first (a value's streamed "json" export).
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <string_view>

namespace vaultgraph {

/// Writes `value` at nesting depth `indent` (the first line is not indented).
void writeJson(std::ostream& out, const nlohmann::json& value, int indent = 0);

/// Scalars exactly as nlohmann-json's dump() writes them, appended to `text`.
void appendJsonNumber(std::string& text, double x);
void appendJsonNumber(std::string& text, long long x);

/// An object written member by member in writeJson's layout (the same bytes as writeJson of
/// the whole document). The constructor writes nothing; finish() closes the object.
class JsonObjectStream {
 public:
  explicit JsonObjectStream(std::ostream& out, int indent = 0) : out_(out), indent_(indent) {}
  /// "key": value, for small members.
  void member(std::string_view key, const nlohmann::json& value);
  /// "key": an array of `count` elements; element(text, k) appends element k to `text`; it
  /// must be a scalar when `scalars` (then short arrays go on one line) or else a short
  /// inline array. Elements are formatted into a buffer written out every 256 KB.
  template <class AppendElement>
  void array(std::string_view key, std::size_t count, bool scalars, AppendElement&& element) {
    beginMember(key);
    const bool inline_ = count == 0 || (scalars && count <= 8);
    const std::string lineStart = "\n" + std::string(std::size_t(indent_ + 4), ' ');
    std::string text = "[";
    text.reserve(kBufferBytes + 256);
    for (std::size_t k = 0; k < count; ++k) {
      if (inline_) {
        if (k) text += ", ";
      } else {
        if (k) text += ',';
        text += lineStart;
      }
      element(text, k);
      if (text.size() >= kBufferBytes) {
        out_.write(text.data(), std::streamsize(text.size()));
        text.clear();
      }
    }
    if (!inline_) text.append(lineStart, 0, lineStart.size() - 2);
    text += ']';
    out_.write(text.data(), std::streamsize(text.size()));
  }
  /// Writes the closing brace ("{}" when no member was written).
  void finish();

 private:
  void beginMember(std::string_view key);
  void newline(int indent);
  static constexpr std::size_t kBufferBytes = 1 << 18;
  std::ostream& out_;
  int indent_;
  bool empty_ = true;
};

}  // namespace vaultgraph
