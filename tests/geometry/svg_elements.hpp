// A small reader of the SVG pictures for tests: the viewBox and every drawn element (line,
// circle, rect, text outside <defs>) with its attributes, and a check that each lies inside the
// viewBox (text by an estimate of its extent: 0.6 em per character).
#pragma once

#include <cctype>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace svg_test {

struct Element {
  std::string tag;
  std::map<std::string, std::string> attr;
  std::string text;   ///< the content of a <text>
  std::string group;  ///< id of the innermost enclosing <g id=...>, "" if none
  double num(const std::string& k) const { return std::stod(attr.at(k)); }
};

struct Picture {
  double width = 0, height = 0;  ///< the viewBox (origin 0 0)
  std::vector<Element> elements;
  std::vector<const Element*> in(const std::string& group, const std::string& tag) const {
    std::vector<const Element*> out;
    for (const Element& e : elements)
      if (e.group == group && e.tag == tag) out.push_back(&e);
    return out;
  }
};

/// name="value" pairs of a tag's attribute text. Scanned by hand: std::regex's recursive
/// matcher overflows the stack (under ASan) on the long `points` of a polyline.
inline std::map<std::string, std::string> attributes(const std::string& s) {
  std::map<std::string, std::string> a;
  auto is_name = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == ':' || c == '-';
  };
  std::size_t i = 0;
  while (i < s.size()) {
    if (!is_name(s[i])) {
      ++i;
      continue;
    }
    const std::size_t name_from = i;
    while (i < s.size() && is_name(s[i]))
      ++i;
    if (i + 1 >= s.size() || s[i] != '=' || s[i + 1] != '"') continue;
    const std::size_t value_from = i + 2, value_to = s.find('"', value_from);
    if (value_to == std::string::npos) break;
    a[s.substr(name_from, i - name_from)] = s.substr(value_from, value_to - value_from);
    i = value_to + 1;
  }
  return a;
}

/// One tag <(/?)(name)(attributes)(/?)>.
struct Tag {
  bool closing = false, self = false;
  std::string name, attributes;
  std::size_t position = 0, length = 0;  ///< of the whole tag in the text
};

/// The tags of the text in order (comments, declarations and processing instructions
/// skipped: their name is not a word).
inline std::vector<Tag> tags(const std::string& svg) {
  std::vector<Tag> out;
  for (std::size_t i = svg.find('<'); i != std::string::npos; i = svg.find('<', i + 1)) {
    const std::size_t end = svg.find('>', i);
    if (end == std::string::npos) break;
    Tag t;
    std::size_t j = i + 1;
    if (j < end && svg[j] == '/') t.closing = true, ++j;
    const std::size_t name_from = j;
    while (j < end && (std::isalnum(static_cast<unsigned char>(svg[j])) || svg[j] == '_'))
      ++j;
    if (j == name_from) continue;
    t.name = svg.substr(name_from, j - name_from);
    std::size_t attr_to = end;
    if (attr_to > j && svg[attr_to - 1] == '/') t.self = true, --attr_to;
    t.attributes = svg.substr(j, attr_to - j);
    t.position = i;
    t.length = end + 1 - i;
    out.push_back(std::move(t));
  }
  return out;
}

inline Picture parse(const std::string& svg) {
  Picture p;
  std::vector<std::string> groups;
  int defs = 0;
  std::size_t text_from = std::string::npos;
  for (const Tag& m : tags(svg)) {
    const bool closing = m.closing, self = m.self;
    const std::string& tag = m.name;
    if (tag == "svg" && !closing) {
      std::istringstream vb(attributes(m.attributes)["viewBox"]);
      double x0, y0;
      vb >> x0 >> y0 >> p.width >> p.height;
    } else if (tag == "defs") {
      defs += closing ? -1 : 1;
    } else if (tag == "g") {
      if (closing)
        groups.pop_back();
      else if (!self)
        groups.push_back(attributes(m.attributes).count("id")
                             ? attributes(m.attributes)["id"]
                             : (groups.empty() ? "" : groups.back()));
    } else if (defs == 0 && !closing &&
               (tag == "line" || tag == "circle" || tag == "rect" || tag == "text" ||
                tag == "path" || tag == "polygon" || tag == "polyline")) {
      Element e{tag, attributes(m.attributes), "", groups.empty() ? "" : groups.back()};
      p.elements.push_back(e);
      if (tag == "text") text_from = m.position + m.length;
    } else if (tag == "text" && closing && text_from != std::string::npos) {
      p.elements.back().text = svg.substr(text_from, m.position - text_from);
      text_from = std::string::npos;
    }
  }
  return p;
}

/// Code points of UTF-8 text, entities counted as their source length (an over-estimate).
inline std::size_t characters(const std::string& s) {
  std::size_t n = 0;
  for (unsigned char c : s)
    n += (c & 0xc0) != 0x80;
  return n;
}

/// The elements that reach outside the viewBox (tolerance 0.01 px), described.
inline std::vector<std::string> outside(const Picture& p) {
  std::vector<std::string> bad;
  const double eps = 0.01;
  auto in = [&](double x, double y) {
    return x >= -eps && x <= p.width + eps && y >= -eps && y <= p.height + eps;
  };
  for (const Element& e : p.elements) {
    bool ok = true;
    if (e.tag == "line") {
      ok = in(e.num("x1"), e.num("y1")) && in(e.num("x2"), e.num("y2"));
    } else if (e.tag == "circle") {
      const double r = e.num("r");
      ok = in(e.num("cx") - r, e.num("cy") - r) && in(e.num("cx") + r, e.num("cy") + r);
    } else if (e.tag == "rect") {
      ok = in(e.num("x"), e.num("y")) &&
           in(e.num("x") + e.num("width"), e.num("y") + e.num("height"));
    } else if (e.tag == "text") {
      const double size = 12, w = 0.6 * size * characters(e.text), x = e.num("x"), y = e.num("y");
      const std::string anchor = e.attr.count("text-anchor") ? e.attr.at("text-anchor") : "start";
      const double x0 = anchor == "end" ? x - w : anchor == "middle" ? x - w / 2 : x;
      ok = in(x0, y - size) && in(x0 + w, y);
    } else {
      ok = false;  // the pictures draw no paths or polygons outside <defs>
    }
    if (!ok) bad.push_back("<" + e.tag + "> in group '" + e.group + "' " + e.text);
  }
  return bad;
}

}  // namespace svg_test
