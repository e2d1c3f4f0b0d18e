// Exact PLY reading, ASCII and binary (see mesh_read.hpp): the header's elements in order, x y z
// of "vertex" (any scalar type, doubles kept as doubles), the corner list of "face"
// (vertex_indices or vertex_index), every other element and property read and skipped.
#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "geometry/io/mesh_read_soup.hpp"

namespace vaultgraph::geometry::mesh_read {

namespace {

enum class Scalar { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

bool scalar_named(std::string_view s, Scalar& out) {
  static const std::pair<const char*, Scalar> names[] = {
      {"char", Scalar::Int8},      {"int8", Scalar::Int8},       {"uchar", Scalar::UInt8},
      {"uint8", Scalar::UInt8},    {"short", Scalar::Int16},     {"int16", Scalar::Int16},
      {"ushort", Scalar::UInt16},  {"uint16", Scalar::UInt16},   {"int", Scalar::Int32},
      {"int32", Scalar::Int32},    {"uint", Scalar::UInt32},     {"uint32", Scalar::UInt32},
      {"float", Scalar::Float32},  {"float32", Scalar::Float32}, {"double", Scalar::Float64},
      {"float64", Scalar::Float64}};
  for (const auto& [name, type] : names)
    if (s == name) {
      out = type;
      return true;
    }
  return false;
}

std::size_t size_of(Scalar t) {
  switch (t) {
    case Scalar::Int8:
    case Scalar::UInt8:
      return 1;
    case Scalar::Int16:
    case Scalar::UInt16:
      return 2;
    case Scalar::Int32:
    case Scalar::UInt32:
    case Scalar::Float32:
      return 4;
    case Scalar::Float64:
      return 8;
  }
  return 8;
}

bool is_float(Scalar t) {
  return t == Scalar::Float32 || t == Scalar::Float64;
}

struct Property {
  std::string name;
  Scalar type = Scalar::Float64;  // of the items, for a list
  bool list = false;
  Scalar count_type = Scalar::UInt8;
};

struct Element {
  std::string name;
  long long count = 0;
  int line = 0;  // where the header declares it
  std::vector<Property> properties;
};

enum class Format { Ascii, BinaryLittle, BinaryBig };

struct Header {
  Format format = Format::Ascii;
  std::vector<Element> elements;
  std::size_t body = 0;  // offset of the first byte after end_header
  int body_line = 1;     // its line
};

void split(std::string_view line, std::vector<std::string_view>& w) {
  w.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r'))
      ++i;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r')
      ++j;
    if (j > i) w.push_back(line.substr(i, j - i));
    i = j;
  }
}

Header read_header(std::string_view text, const std::string& name) {
  Header h;
  std::size_t pos = 0;
  int line = 0;
  std::vector<std::string_view> w;
  bool format_seen = false;
  while (true) {
    if (pos >= text.size()) fail_at(name, line, "end of file in the header (no end_header)");
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view l = text.substr(pos, end - pos);
    pos = end + 1;
    ++line;
    split(l, w);
    if (line == 1) {
      if (w.size() != 1 || w[0] != "ply") fail_at(name, 1, "expected 'ply' as the first line");
      continue;
    }
    if (w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "end_header") break;
    if (w[0] == "format") {
      if (w.size() != 3 || w[2] != "1.0") fail_at(name, line, "expected 'format TYPE 1.0'");
      if (w[1] == "ascii")
        h.format = Format::Ascii;
      else if (w[1] == "binary_little_endian")
        h.format = Format::BinaryLittle;
      else if (w[1] == "binary_big_endian")
        h.format = Format::BinaryBig;
      else
        fail_at(name, line, "unknown format '" + std::string(w[1]) + "'");
      format_seen = true;
    } else if (w[0] == "element") {
      long long n = 0;
      if (w.size() != 3 || !parse_integer(w[2], n) || n < 0)
        fail_at(name, line, "expected 'element NAME COUNT' with a count of 0 or more");
      h.elements.push_back({std::string(w[1]), n, line, {}});
    } else if (w[0] == "property") {
      if (h.elements.empty()) fail_at(name, line, "a property before any element");
      Property p;
      const bool ok = w.size() == 3   ? scalar_named(w[1], p.type)
                      : w.size() == 5 ? w[1] == "list" && scalar_named(w[2], p.count_type) &&
                                            scalar_named(w[3], p.type) && !is_float(p.count_type)
                                      : false;
      if (!ok)
        fail_at(name, line,
                "expected 'property TYPE NAME' or 'property list COUNT_TYPE TYPE NAME'");
      p.list = w.size() == 5;
      p.name = std::string(w.back());
      h.elements.back().properties.push_back(p);
    } else {
      fail_at(name, line, "unknown header line '" + std::string(w[0]) + "'");
    }
  }
  if (!format_seen) fail_at(name, 2, "no 'format' line in the header");
  h.body = std::min(pos, text.size());
  h.body_line = line + 1;
  return h;
}

/// Reads the values of the body one at a time, as text words or binary scalars; knows where it
/// is for messages.
class Body {
 public:
  Body(std::string_view text, const Header& h)
      : text_(text),
        pos_(h.body),
        line_(h.body_line),
        word_line_(h.body_line - 1),
        format_(h.format) {}

  std::size_t remaining() const { return text_.size() - pos_; }
  bool ascii() const { return format_ == Format::Ascii; }
  /// The line of the last word read (ASCII); before any, the header's last line.
  int line() const { return word_line_; }

  /// The next value as a double; false at the end of the file.
  bool number(Scalar t, double& out, std::string& bad) {
    if (ascii()) {
      std::string_view word;
      if (!next_word(word)) return false;
      long long i = 0;
      const bool ok = is_float(t) ? parse_double(word, out) : parse_integer(word, i);
      if (!is_float(t)) out = double(i);
      if (!ok) bad = std::string(word);
      return true;
    }
    const std::size_t n = size_of(t);
    if (remaining() < n) return false;
    unsigned char b[8];
    std::memcpy(b, text_.data() + pos_, n);
    pos_ += n;
    if (format_ == Format::BinaryBig)
      for (std::size_t k = 0; k < n / 2; ++k)
        std::swap(b[k], b[n - 1 - k]);
    out = decode(t, b);
    if (!std::isfinite(out)) bad = "a non-finite number";
    return true;
  }

 private:
  bool next_word(std::string_view& word) {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == '\n')
        ++line_;
      else if (c != ' ' && c != '\t' && c != '\r')
        break;
      ++pos_;
    }
    if (pos_ >= text_.size()) return false;
    std::size_t end = pos_;
    while (end < text_.size() && text_[end] != ' ' && text_[end] != '\t' && text_[end] != '\r' &&
           text_[end] != '\n')
      ++end;
    word = text_.substr(pos_, end - pos_);
    pos_ = end;
    word_line_ = line_;
    return true;
  }

  template <class T>
  static double load(const unsigned char* b) {
    T v;
    std::memcpy(&v, b, sizeof v);
    return double(v);
  }

  static double decode(Scalar t, const unsigned char* b) {
    switch (t) {
      case Scalar::Int8:
        return load<std::int8_t>(b);
      case Scalar::UInt8:
        return load<std::uint8_t>(b);
      case Scalar::Int16:
        return load<std::int16_t>(b);
      case Scalar::UInt16:
        return load<std::uint16_t>(b);
      case Scalar::Int32:
        return load<std::int32_t>(b);
      case Scalar::UInt32:
        return load<std::uint32_t>(b);
      case Scalar::Float32:
        return load<float>(b);
      case Scalar::Float64:
        return load<double>(b);
    }
    return 0;
  }

  std::string_view text_;
  std::size_t pos_;
  int line_;
  int word_line_;
  Format format_;
};

int find_property(const Element& e, const char* name, bool list) {
  for (std::size_t k = 0; k < e.properties.size(); ++k)
    if (e.properties[k].name == name && e.properties[k].list == list) return int(k);
  return -1;
}

}  // namespace

MeshData read_ply(std::string_view text, const std::string& name) {
  const Header h = read_header(text, name);
  Body body(text, h);
  PolygonSoup soup;
  soup.name = name;
  soup.lines_known = body.ascii();
  bool vertices_seen = false;
  std::vector<int> polygon;
  for (const Element& e : h.elements) {
    const bool is_vertex = e.name == "vertex", is_face = e.name == "face";
    int xyz[3] = {-1, -1, -1}, corners = -1;
    if (is_vertex) {
      const char* axes[3] = {"x", "y", "z"};
      for (int k = 0; k < 3; ++k)
        if ((xyz[k] = find_property(e, axes[k], false)) < 0)
          fail_at(name, e.line, std::string("element 'vertex' has no scalar property ") + axes[k]);
      vertices_seen = true;
    }
    if (is_face) {
      corners = find_property(e, "vertex_indices", true);
      if (corners < 0) corners = find_property(e, "vertex_index", true);
      if (corners < 0) fail_at(name, e.line, "element 'face' has no list property vertex_indices");
    }
    // Each item takes at least its scalars' bytes (binary) or two bytes per property (text): a
    // count the rest of the file cannot hold is refused or not believed, never allocated for.
    std::size_t min_item = 0;
    for (const Property& p : e.properties)
      min_item += body.ascii() ? 2 : size_of(p.list ? p.count_type : p.type);
    if (!body.ascii() && min_item > 0 && std::uint64_t(e.count) > body.remaining() / min_item)
      throw GeometryError(name + ": the file ends before the " + std::to_string(e.count) +
                          " items of element '" + e.name + "' declared at line " +
                          std::to_string(e.line) + " (" + std::to_string(body.remaining()) +
                          " bytes left)");
    const std::size_t believable = min_item > 0 ? body.remaining() / min_item + 1 : 0;
    if (is_vertex) soup.vertices.reserve(std::min<std::size_t>(std::size_t(e.count), believable));
    for (long long i = 0; i < e.count; ++i) {
      if (is_vertex && i == INT_MAX)
        fail_at(name, body.line(), "more than " + std::to_string(INT_MAX) + " vertices");
      auto where = [&]() {
        return body.ascii() ? name + ":" + std::to_string(body.line())
                            : name + ": element '" + e.name + "' item " + std::to_string(i);
      };
      double v = 0;
      std::string bad;
      auto read = [&](Scalar t, const char* what) {
        bad.clear();
        if (!body.number(t, v, bad))
          throw GeometryError(where() + ": end of file in item " + std::to_string(i) + " of the " +
                              std::to_string(e.count) + " '" + e.name +
                              "' items declared at line " + std::to_string(e.line));
        if (!bad.empty() && what != nullptr)
          throw GeometryError(where() + ": " + what + " '" + bad + "' is not valid");
      };
      double c[3] = {0, 0, 0};
      int item_line = 0;
      polygon.clear();
      for (std::size_t k = 0; k < e.properties.size(); ++k) {
        const Property& p = e.properties[k];
        const int pk = int(k);
        if (!p.list) {
          const bool coordinate = pk == xyz[0] || pk == xyz[1] || pk == xyz[2];
          read(p.type, coordinate ? "vertex coordinate" : is_float(p.type) ? nullptr : "integer");
          if (coordinate) c[pk == xyz[0] ? 0 : pk == xyz[1] ? 1 : 2] = v;
        } else {
          read(p.count_type, "list count");
          if (v < 0) throw GeometryError(where() + ": negative list count");
          const long long n = static_cast<long long>(v);
          for (long long j = 0; j < n; ++j) {
            read(p.type, pk == corners ? "face corner" : is_float(p.type) ? nullptr : "integer");
            if (pk == corners)
              polygon.push_back(v < 0 || v > INT_MAX || v != std::floor(v) ? -1 : int(v));
          }
        }
        if (k == 0) item_line = body.line();
      }
      if (is_vertex) soup.vertices.emplace_back(c[0], c[1], c[2]);
      if (is_face) soup.add_polygon(polygon, body.ascii() ? item_line : int(i));
    }
  }
  if (!vertices_seen) fail_at(name, 2, "no element 'vertex' in the header");
  return triangulate(soup);
}

}  // namespace vaultgraph::geometry::mesh_read
