// A small recursive-descent JSON parser (RFC 8259) that records the source position of every
// value by JSON Pointer and reports duplicate object keys. See json_source.hpp for why.
#include "vaultgraph/engine/json_source.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>

namespace vaultgraph {

std::string appendPointer(const std::string& pointer, std::string_view token) {
  std::string out = pointer;
  out += '/';
  for (char c : token) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

SourceLoc LocatedJson::locate(std::string_view pointer) const {
  std::string p(pointer);
  while (true) {
    auto it = locations.find(p);
    if (it != locations.end()) return it->second;
    if (p.empty()) return {};
    p.erase(p.rfind('/'));
  }
}

namespace {

struct SyntaxError {
  int line, col;
  std::string message;
};

class Parser {
 public:
  Parser(std::string_view text, const std::string& file, LocatedJson& out)
      : text_(text), file_(file), out_(out) {}

  nlohmann::json parseDocument() {
    skipSpace();
    nlohmann::json v = parseValue("", 0);
    skipSpace();
    if (pos_ < text_.size()) fail("unexpected " + describeHere() + " after the JSON value");
    return v;
  }

 private:
  static constexpr int kMaxDepth = 256;

  [[noreturn]] void fail(const std::string& message) { throw SyntaxError{line_, col_, message}; }

  std::string describeHere() const {
    if (pos_ >= text_.size()) return "end of input";
    unsigned char c = static_cast<unsigned char>(text_[pos_]);
    if (c < 0x20 || c >= 0x7f) return "byte 0x" + hex(c);
    return std::string("'") + char(c) + "'";
  }
  static std::string hex(unsigned c) {
    const char* digits = "0123456789abcdef";
    return {digits[(c >> 4) & 15], digits[c & 15]};
  }

  char peek() const { return pos_ < text_.size() ? text_[pos_] : '\0'; }
  bool atEnd() const { return pos_ >= text_.size(); }
  void advance() {
    if (text_[pos_] == '\n') {
      ++line_;
      col_ = 1;
    } else {
      ++col_;
    }
    ++pos_;
  }
  void skipSpace() {
    while (!atEnd()) {
      char c = text_[pos_];
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r')
        advance();
      else
        break;
    }
  }
  void expect(char c, const char* context) {
    if (peek() != c || atEnd())
      fail(std::string("expected '") + c + "' " + context + ", found " + describeHere());
    advance();
  }

  nlohmann::json parseValue(const std::string& pointer, int depth) {
    if (depth > kMaxDepth) fail("nesting deeper than 256 levels");
    out_.locations[pointer] = SourceLoc{file_, line_, col_};
    if (atEnd()) fail("unexpected end of input, expected a value");
    char c = peek();
    switch (c) {
      case '{':
        return parseObject(pointer, depth);
      case '[':
        return parseArray(pointer, depth);
      case '"':
        return parseString();
      case 't':
        parseLiteral("true");
        return true;
      case 'f':
        parseLiteral("false");
        return false;
      case 'n':
        parseLiteral("null");
        return nullptr;
      default:
        if (c == '-' || (c >= '0' && c <= '9')) return parseNumber();
        fail("unexpected " + describeHere() + ", expected a value");
    }
  }

  void parseLiteral(std::string_view word) {
    if (text_.substr(pos_, word.size()) != word)
      fail("invalid literal, expected '" + std::string(word) + "'");
    for (std::size_t i = 0; i < word.size(); ++i)
      advance();
  }

  nlohmann::json parseObject(const std::string& pointer, int depth) {
    nlohmann::json obj = nlohmann::json::object();
    advance();  // '{'
    skipSpace();
    if (peek() == '}' && !atEnd()) {
      advance();
      return obj;
    }
    while (true) {
      skipSpace();
      if (peek() != '"' || atEnd())
        fail("expected a string key in object, found " + describeHere());
      int keyLine = line_, keyCol = col_;
      std::string key = parseString();
      skipSpace();
      expect(':', "after object key");
      skipSpace();
      std::string child = appendPointer(pointer, key);
      if (obj.contains(key)) {
        out_.diagnostics.push_back({SourceLoc{file_, keyLine, keyCol}, child, "",
                                    "duplicate key '" + key + "' (the first occurrence is kept)"});
        SourceLoc first = out_.locations[child];
        parseValue(child + "#duplicate", depth + 1);  // parse and discard
        out_.locations.erase(child + "#duplicate");
        out_.locations[child] = first;
      } else {
        obj[key] = parseValue(child, depth + 1);
      }
      skipSpace();
      if (peek() == ',' && !atEnd()) {
        advance();
        continue;
      }
      if (peek() == '}' && !atEnd()) {
        advance();
        return obj;
      }
      fail("expected ',' or '}' in object, found " + describeHere());
    }
  }

  nlohmann::json parseArray(const std::string& pointer, int depth) {
    nlohmann::json arr = nlohmann::json::array();
    advance();  // '['
    skipSpace();
    if (peek() == ']' && !atEnd()) {
      advance();
      return arr;
    }
    while (true) {
      skipSpace();
      arr.push_back(parseValue(appendPointer(pointer, std::to_string(arr.size())), depth + 1));
      skipSpace();
      if (peek() == ',' && !atEnd()) {
        advance();
        continue;
      }
      if (peek() == ']' && !atEnd()) {
        advance();
        return arr;
      }
      fail("expected ',' or ']' in array, found " + describeHere());
    }
  }

  unsigned parseHex4() {
    unsigned v = 0;
    for (int i = 0; i < 4; ++i) {
      char c = peek();
      if (atEnd()) fail("unterminated \\u escape");
      v <<= 4;
      if (c >= '0' && c <= '9')
        v |= unsigned(c - '0');
      else if (c >= 'a' && c <= 'f')
        v |= unsigned(c - 'a' + 10);
      else if (c >= 'A' && c <= 'F')
        v |= unsigned(c - 'A' + 10);
      else
        fail("invalid hex digit in \\u escape");
      advance();
    }
    return v;
  }

  static void appendUtf8(std::string& s, unsigned cp) {
    if (cp < 0x80) {
      s += char(cp);
    } else if (cp < 0x800) {
      s += char(0xC0 | (cp >> 6));
      s += char(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      s += char(0xE0 | (cp >> 12));
      s += char(0x80 | ((cp >> 6) & 0x3F));
      s += char(0x80 | (cp & 0x3F));
    } else {
      s += char(0xF0 | (cp >> 18));
      s += char(0x80 | ((cp >> 12) & 0x3F));
      s += char(0x80 | ((cp >> 6) & 0x3F));
      s += char(0x80 | (cp & 0x3F));
    }
  }

  /// Length of the well-formed UTF-8 sequence starting `bytes` (RFC 3629: no overlong
  /// forms, no surrogates, at most U+10FFFF), 0 when it is not one.
  static std::size_t utf8SequenceLength(std::string_view bytes) {
    auto at = [&](std::size_t i) {
      return i < bytes.size() ? unsigned(std::uint8_t(bytes[i])) : 0u;
    };
    const unsigned b0 = at(0);
    std::size_t n = b0 >= 0xC2 && b0 <= 0xDF   ? 2
                    : b0 >= 0xE0 && b0 <= 0xEF ? 3
                    : b0 >= 0xF0 && b0 <= 0xF4 ? 4
                                               : 0;
    if (n == 0) return 0;
    for (std::size_t i = 1; i < n; ++i)
      if ((at(i) & 0xC0) != 0x80) return 0;
    const unsigned b1 = at(1);
    if ((b0 == 0xE0 && b1 < 0xA0) || (b0 == 0xED && b1 > 0x9F) || (b0 == 0xF0 && b1 < 0x90) ||
        (b0 == 0xF4 && b1 > 0x8F))
      return 0;
    return n;
  }

  std::string parseString() {
    advance();  // opening quote
    std::string s;
    while (true) {
      if (atEnd()) fail("unterminated string");
      unsigned char c = static_cast<unsigned char>(text_[pos_]);
      if (c == '"') {
        advance();
        return s;
      }
      if (c < 0x20) fail("control character (byte 0x" + hex(c) + ") in string; use an escape");
      if (c >= 0x80) {  // a multi-byte UTF-8 sequence, copied whole once it is valid
        const std::size_t n = utf8SequenceLength(text_.substr(pos_));
        if (n == 0) fail("invalid UTF-8 (byte 0x" + hex(c) + ") in string");
        s.append(text_.substr(pos_, n));
        for (std::size_t k = 0; k < n; ++k)
          advance();
        continue;
      }
      if (c != '\\') {
        s += char(c);
        advance();
        continue;
      }
      const int escLine = line_, escCol = col_;
      advance();
      if (atEnd()) fail("unterminated string");
      char e = text_[pos_];
      advance();
      switch (e) {
        case '"':
          s += '"';
          break;
        case '\\':
          s += '\\';
          break;
        case '/':
          s += '/';
          break;
        case 'b':
          s += '\b';
          break;
        case 'f':
          s += '\f';
          break;
        case 'n':
          s += '\n';
          break;
        case 'r':
          s += '\r';
          break;
        case 't':
          s += '\t';
          break;
        case 'u': {
          unsigned cp = parseHex4();
          if (cp >= 0xD800 && cp <= 0xDBFF) {
            if (text_.substr(pos_, 2) != "\\u") fail("unpaired UTF-16 surrogate in \\u escape");
            advance();
            advance();
            unsigned lo = parseHex4();
            if (lo < 0xDC00 || lo > 0xDFFF) fail("invalid UTF-16 low surrogate in \\u escape");
            cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
          } else if (cp >= 0xDC00 && cp <= 0xDFFF) {
            fail("unpaired UTF-16 surrogate in \\u escape");
          }
          appendUtf8(s, cp);
          break;
        }
        default:
          throw SyntaxError{escLine, escCol, std::string("invalid escape '\\") + e + "' in string"};
      }
    }
  }

  nlohmann::json parseNumber() {
    std::size_t start = pos_;
    bool isInteger = true;
    if (peek() == '-') advance();
    if (peek() == '0') {
      advance();
    } else if (peek() >= '1' && peek() <= '9') {
      while (!atEnd() && peek() >= '0' && peek() <= '9')
        advance();
    } else {
      fail("invalid number: expected a digit");
    }
    if (!atEnd() && peek() == '.') {
      isInteger = false;
      advance();
      if (atEnd() || peek() < '0' || peek() > '9')
        fail("invalid number: expected a digit after '.'");
      while (!atEnd() && peek() >= '0' && peek() <= '9')
        advance();
    }
    if (!atEnd() && (peek() == 'e' || peek() == 'E')) {
      isInteger = false;
      advance();
      if (!atEnd() && (peek() == '+' || peek() == '-')) advance();
      if (atEnd() || peek() < '0' || peek() > '9')
        fail("invalid number: expected a digit in the exponent");
      while (!atEnd() && peek() >= '0' && peek() <= '9')
        advance();
    }
    const char* first = text_.data() + start;
    const char* last = text_.data() + pos_;
    if (isInteger) {
      std::int64_t i = 0;
      auto [p, ec] = std::from_chars(first, last, i);
      if (ec == std::errc() && p == last) return i;
    }
    double d = 0;
    auto [p, ec] = std::from_chars(first, last, d);
    if (ec == std::errc::result_out_of_range) {
      // Overflow gives +-infinity; underflow gives zero. Validation rejects infinities.
      std::string_view literal(first, std::size_t(last - first));
      std::size_t e = literal.find_first_of("eE");
      bool tiny = e != std::string_view::npos && e + 1 < literal.size() && literal[e + 1] == '-';
      if (tiny) return 0.0;
      return *first == '-' ? -std::numeric_limits<double>::infinity()
                           : std::numeric_limits<double>::infinity();
    }
    return d;
  }

  std::string_view text_;
  const std::string& file_;
  LocatedJson& out_;
  std::size_t pos_ = 0;
  int line_ = 1, col_ = 1;
};

}  // namespace

LocatedJson parseLocatedJson(std::string_view text, const std::string& fileName) {
  LocatedJson out;
  Parser parser(text, fileName, out);
  try {
    out.value = parser.parseDocument();
  } catch (const SyntaxError& e) {
    out.value = nullptr;
    out.syntaxOk = false;
    out.diagnostics.push_back(
        {SourceLoc{fileName, e.line, e.col}, "", "", "JSON syntax error: " + e.message});
  }
  return out;
}

}  // namespace vaultgraph
