// Exact OBJ / OFF reading, the checks every format shares and the dispatch by extension (see
// mesh_read.hpp; PLY is in mesh_read_ply.cpp).
#include "geometry/io/mesh_read.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <climits>
#include <cmath>
#include <fstream>
#include <sstream>

#include "geometry/input/polygon.hpp"
#include "geometry/io/mesh_read_soup.hpp"

namespace vaultgraph::geometry {

namespace mesh_read {

void fail_at(const std::string& name, int line, const std::string& message) {
  throw GeometryError(name + ":" + std::to_string(line) + ": " + message);
}

void PolygonSoup::add_polygon(const std::vector<int>& polygon, int at) {
  corners.insert(corners.end(), polygon.begin(), polygon.end());
  polygon_start.push_back(int(corners.size()));
  origin.push_back(at);
}

std::string PolygonSoup::label(int polygon) const {
  return (lines_known ? "line " : "face ") + std::to_string(origin[polygon]);
}

std::string PolygonSoup::where(int polygon) const {
  return lines_known ? name + ":" + std::to_string(origin[polygon])
                     : name + ": face " + std::to_string(origin[polygon]);
}

bool parse_double(std::string_view token, double& out) {
  const char* first = token.data();
  const char* last = first + token.size();
  if (first != last && *first == '+') ++first;  // from_chars takes no '+'
  auto [p, ec] = std::from_chars(first, last, out);
  return ec == std::errc() && p == last && std::isfinite(out);
}

bool parse_integer(std::string_view token, long long& out) {
  const char* first = token.data();
  const char* last = first + token.size();
  if (first != last && *first == '+') ++first;
  auto [p, ec] = std::from_chars(first, last, out);
  return ec == std::errc() && p == last && first != last;
}

namespace {

struct DirectedEdge {
  int lo, hi;    // the edge's ends, lo < hi
  bool forward;  // the polygon runs lo -> hi
  int polygon;
  bool operator<(const DirectedEdge& o) const {
    return lo != o.lo ? lo < o.lo : hi != o.hi ? hi < o.hi : polygon < o.polygon;
  }
};

void check_polygons(const PolygonSoup& s) {
  const int n = int(s.vertices.size());
  const int polygons = int(s.origin.size());
  std::vector<DirectedEdge> edges;
  edges.reserve(s.corners.size());
  std::vector<int> sorted;  // one polygon's corners, to find one named twice
  for (int f = 0; f < polygons; ++f) {
    const int begin = s.polygon_start[f], end = s.polygon_start[f + 1];
    if (end - begin < 3)
      throw GeometryError(s.where(f) + ": a face needs at least 3 corners, this one has " +
                          std::to_string(end - begin));
    for (int k = begin; k < end; ++k)
      if (s.corners[k] < 0 || s.corners[k] >= n)
        throw GeometryError(s.where(f) + ": face corner " + std::to_string(s.corners[k]) +
                            " is not a vertex (the file has " + std::to_string(n) + ")");
    sorted.assign(s.corners.begin() + begin, s.corners.begin() + end);
    std::sort(sorted.begin(), sorted.end());
    if (auto twice = std::adjacent_find(sorted.begin(), sorted.end()); twice != sorted.end())
      throw GeometryError(s.where(f) + ": face names vertex " + std::to_string(*twice) + " twice");
    for (int k = begin; k < end; ++k) {
      const int v = s.corners[k];
      const int w = s.corners[k + 1 < end ? k + 1 : begin];
      edges.push_back({std::min(v, w), std::max(v, w), v < w, f});
    }
  }
  std::sort(edges.begin(), edges.end());
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j].lo == edges[i].lo && edges[j].hi == edges[i].hi)
      ++j;
    const std::string edge = "edge (" + std::to_string(edges[i].lo) + ", " +
                             std::to_string(edges[i].hi) + ") (vertices numbered from 0)";
    if (j - i > 2) {
      std::string faces;
      for (std::size_t k = i; k < j; ++k)
        faces += (k > i ? ", " : "") + s.label(edges[k].polygon);
      throw GeometryError(s.name + ": " + edge + " is shared by " + std::to_string(j - i) +
                          " faces (" + faces + "): the mesh is not manifold");
    }
    if (j - i == 2 && edges[i].forward == edges[i + 1].forward)
      throw GeometryError(s.where(edges[i + 1].polygon) + ": " + edge +
                          " runs the same way as in the face at " + s.label(edges[i].polygon) +
                          ": the faces are not consistently oriented");
    i = j;
  }
}

}  // namespace

MeshData triangulate(const PolygonSoup& s) {
  check_polygons(s);
  MeshData out;
  out.vertices = s.vertices;
  const int polygons = int(s.origin.size());
  out.faces.reserve(s.corners.size() - 2 * std::size_t(polygons));
  for (int f = 0; f < polygons; ++f)
    for (int k = s.polygon_start[f] + 1; k + 1 < s.polygon_start[f + 1]; ++k)
      out.faces.push_back({s.corners[s.polygon_start[f]], s.corners[k], s.corners[k + 1]});
  if (out.faces.empty()) throw GeometryError(s.name + ": mesh has no faces");
  // orient CCW in xy by majority (a mesh may overlap itself in xy, Fig. 9)
  long long ccw = 0;
  for (const auto& F : out.faces) {
    const Point2 a = out.vertices[F[0]].head<2>(), b = out.vertices[F[1]].head<2>(),
                 c = out.vertices[F[2]].head<2>();
    ccw += cross(a, b, c) > 0 ? 1 : -1;
  }
  if (ccw < 0)
    for (auto& F : out.faces)
      std::swap(F[1], F[2]);
  return out;
}

}  // namespace mesh_read

namespace {

using namespace mesh_read;

/// The lines of a text, numbered from 1, without their line ending.
class Lines {
 public:
  explicit Lines(std::string_view text) : text_(text) {}
  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    std::size_t end = text_.find('\n', pos_);
    if (end == std::string_view::npos) end = text_.size();
    line = text_.substr(pos_, end - pos_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos_ = end + 1;
    ++number_;
    return true;
  }
  int number() const { return number_; }
  std::size_t remaining() const { return pos_ < text_.size() ? text_.size() - pos_ : 0; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  int number_ = 0;
};

/// The whitespace-separated words of `line`, up to a '#' comment.
void split_words(std::string_view line, std::vector<std::string_view>& words) {
  words.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i])))
      ++i;
    if (i >= line.size() || line[i] == '#') break;
    std::size_t j = i;
    while (j < line.size() && !std::isspace(static_cast<unsigned char>(line[j])) && line[j] != '#')
      ++j;
    words.push_back(line.substr(i, j - i));
    i = j;
  }
}

Point3 parse_vertex(const std::vector<std::string_view>& w, std::size_t first,
                    const std::string& name, int line) {
  if (w.size() < first + 3) fail_at(name, line, "a vertex needs three coordinates x y z");
  double c[3];
  for (int k = 0; k < 3; ++k)
    if (!parse_double(w[first + k], c[k]))
      fail_at(name, line,
              "vertex coordinate '" + std::string(w[first + k]) + "' is not a finite number");
  return {c[0], c[1], c[2]};
}

MeshData read_obj(std::string_view text, const std::string& name) {
  PolygonSoup soup;
  soup.name = name;
  Lines lines(text);
  std::string_view line;
  std::vector<std::string_view> w;
  std::vector<int> polygon;
  while (lines.next(line)) {
    split_words(line, w);
    if (w.empty()) continue;
    if (w[0] == "v") {
      soup.vertices.push_back(parse_vertex(w, 1, name, lines.number()));
    } else if (w[0] == "f") {
      polygon.clear();
      for (std::size_t k = 1; k < w.size(); ++k) {
        long long i = 0;  // "i", "i/t", "i//n" or "i/t/n"; negative counts back from the last
        const std::string_view index = w[k].substr(0, w[k].find('/'));
        if (!parse_integer(index, i) || i == 0)
          fail_at(name, lines.number(),
                  "face corner '" + std::string(w[k]) +
                      "' is not a vertex number (1, 2, ... or -1, -2, ...)");
        const long long v = i > 0 ? i - 1 : static_cast<long long>(soup.vertices.size()) + i;
        polygon.push_back(v < 0 || v > INT_MAX ? -1 : int(v));
        if (polygon.back() < 0 || polygon.back() >= int(soup.vertices.size()))
          fail_at(name, lines.number(),
                  "face corner " + std::string(w[k]) + " names no vertex read so far (" +
                      std::to_string(soup.vertices.size()) + ")");
      }
      soup.add_polygon(polygon, lines.number());
    }
    // vt, vn, g, o, s, usemtl, mtllib, l, ...: not part of the mesh
  }
  return triangulate(soup);
}

/// The next line that has words (comments and blank lines skipped), or false at the end.
bool next_words(Lines& lines, std::vector<std::string_view>& w) {
  std::string_view line;
  while (lines.next(line)) {
    split_words(line, w);
    if (!w.empty()) return true;
  }
  return false;
}

int parse_count(std::string_view token, const char* what, const std::string& name, int line) {
  long long n = 0;
  if (!parse_integer(token, n) || n < 0 || n > INT_MAX)
    fail_at(name, line,
            std::string(what) + " count '" + std::string(token) + "' is not a number from 0 to " +
                std::to_string(INT_MAX));
  return int(n);
}

MeshData read_off(std::string_view text, const std::string& name) {
  PolygonSoup soup;
  soup.name = name;
  Lines lines(text);
  std::vector<std::string_view> w;
  if (!next_words(lines, w)) fail_at(name, 1, "empty file, expected an OFF header");
  const std::string_view magic = w[0];
  const bool off =
      magic.size() >= 3 && magic.substr(magic.size() - 3) == "OFF" &&
      magic.substr(0, magic.size() - 3).find_first_not_of("STCN") == std::string_view::npos;
  if (!off)
    fail_at(
        name, lines.number(),
        "expected an OFF header (OFF, COFF, NOFF, STOFF, ...), found '" + std::string(magic) + "'");
  std::size_t first = 1;
  if (w.size() > 1 && w[1] == "BINARY")
    fail_at(name, lines.number(), "binary OFF is not supported");
  if (w.size() == 1) {
    if (!next_words(lines, w))
      fail_at(name, lines.number() + 1, "end of file, expected the counts");
    first = 0;
  }
  const int header = lines.number();
  if (w.size() < first + 2)
    fail_at(name, header, "expected the vertex and face counts (and edge count)");
  const int nv = parse_count(w[first], "vertex", name, header);
  const int nf = parse_count(w[first + 1], "face", name, header);
  // Believe the counts only as far as the rest of the file can hold them ("0 0 0\n", "3 0 1 2\n").
  soup.vertices.reserve(std::min<std::size_t>(nv, lines.remaining() / 6));
  for (int i = 0; i < nv; ++i) {
    if (!next_words(lines, w))
      fail_at(name, lines.number(),
              "end of file after " + std::to_string(i) + " of the " + std::to_string(nv) +
                  " vertices declared at line " + std::to_string(header));
    soup.vertices.push_back(parse_vertex(w, 0, name, lines.number()));
  }
  std::vector<int> polygon;
  for (int f = 0; f < nf; ++f) {
    if (!next_words(lines, w))
      fail_at(name, lines.number(),
              "end of file after " + std::to_string(f) + " of the " + std::to_string(nf) +
                  " faces declared at line " + std::to_string(header));
    long long k = 0;
    if (!parse_integer(w[0], k) || k < 0 || std::size_t(k) + 1 > w.size())
      fail_at(name, lines.number(),
              "expected a corner count and that many vertex numbers, found '" + std::string(w[0]) +
                  "'");
    polygon.clear();
    for (long long c = 1; c <= k; ++c) {
      long long v = 0;
      if (!parse_integer(w[c], v))
        fail_at(name, lines.number(), "face corner '" + std::string(w[c]) + "' is not a number");
      polygon.push_back(v < 0 || v > INT_MAX ? -1 : int(v));
    }
    soup.add_polygon(polygon, lines.number());
  }
  return triangulate(soup);
}

std::string lower_extension(const std::string& path) {
  const std::size_t dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

}  // namespace

MeshData read_mesh_text(const std::string& text, const std::string& ext, const std::string& name) {
  const std::string e = lower_extension(ext);
  if (e == ".obj") return read_obj(text, name);
  if (e == ".off") return read_off(text, name);
  if (e == ".ply") return read_ply(text, name);
  throw GeometryError(name + ": unknown mesh format '" + ext + "' (expected .obj, .off or .ply)");
}

MeshData read_mesh(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw GeometryError("cannot read mesh '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return read_mesh_text(text.str(), lower_extension(path), path);
}

}  // namespace vaultgraph::geometry
