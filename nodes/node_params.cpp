// JSON param unpacking for the thrust-network nodes (see node_params.hpp).
#include "node_params.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "geometry/input/expression.hpp"
#include "vaultgraph/engine/input_file.hpp"
#include "vaultgraph/engine/json_data.hpp"

namespace vaultgraph::nodes {

namespace g = geometry;
using nlohmann::json;

namespace {
bool isPoint(const json& p) {
  return p.is_array() && p.size() == 2 && p[0].is_number() && p[1].is_number();
}
}  // namespace

std::string checkPointList(const json& v) {
  if (!v.is_array()) return "must be a list of [x, y] points";
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!isPoint(v[i])) return "element " + std::to_string(i) + " is not an [x, y] point";
  return "";
}

std::string checkNumberListOrExpression(const json& v) {
  if (v.is_number()) return "";
  if (v.is_string()) return checkExpression(v);
  if (v.is_array()) {
    for (std::size_t i = 0; i < v.size(); ++i)
      if (!v[i].is_number()) return "element " + std::to_string(i) + " is not a number";
    return "";
  }
  return "must be a number, a list of numbers (one per point) or an expression in x, y";
}

std::string checkExpression(const json& v) {
  if (!v.is_string()) return "must be an expression in x, y";
  try {
    g::Expression(v.get<std::string>());
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

std::vector<g::Point2> pointsFromJson(const json& v, const std::string& what) {
  if (std::string e = checkPointList(v); !e.empty()) throw std::runtime_error(what + " " + e);
  std::vector<g::Point2> p;
  for (const json& q : v)
    p.emplace_back(q[0].get<double>(), q[1].get<double>());
  return p;
}

g::MeshData readMeshFile(const std::string& path) {
  return g::read_mesh_text(readInputFile(path), path, path);
}

namespace {

/// `s` without the blanks (space, tab, CR) at its ends.
std::string_view trimmed(std::string_view s) {
  const std::size_t first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

/// The whole cell as a finite double (a leading '+' allowed, as strtod does), or false.
bool parseCell(std::string_view cell, double& out) {
  cell = trimmed(cell);
  if (!cell.empty() && cell[0] == '+') cell.remove_prefix(1);
  if (cell.empty()) return false;
  const auto r = std::from_chars(cell.data(), cell.data() + cell.size(), out);
  return r.ec == std::errc() && r.ptr == cell.data() + cell.size() && std::isfinite(out);
}

/// Cell `col` of a comma-separated line (empty when the line has fewer cells).
std::string_view cellAt(std::string_view line, int col) {
  std::size_t start = 0;
  for (int c = 0; c < col; ++c) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) return {};
    start = comma + 1;
  }
  return line.substr(start, line.find(',', start) - start);
}

}  // namespace

std::vector<g::Point2> readPointsCsv(const std::string& path) {
  // One pass over the file's bytes with std::from_chars: 10^6 points in well under 0.1 s
  // (a string stream and strtod per cell took 1.2 s).
  const std::string text = readInputFile(path);
  std::vector<g::Point2> points;
  points.reserve(text.size() / 24);
  int xCol = 0, yCol = 1, lineNo = 0;
  bool first = true;
  for (std::size_t start = 0; start < text.size();) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string_view line(text.data() + start, end - start);
    start = end + 1;
    ++lineNo;
    if (trimmed(line).empty() || line[0] == '#') continue;
    double x = 0, y = 0;
    const bool numbers = parseCell(cellAt(line, xCol), x) && parseCell(cellAt(line, yCol), y);
    if (first && !numbers) {  // a header row?
      xCol = yCol = -1;
      const int cells = int(std::count(line.begin(), line.end(), ',')) + 1;
      for (int c = 0; c < cells; ++c) {
        const std::string_view cell = trimmed(cellAt(line, c));
        if (cell == "x" || cell == "X") xCol = c;
        if (cell == "y" || cell == "Y") yCol = c;
      }
      if (xCol < 0 || yCol < 0)
        throw std::runtime_error(path + ":" + std::to_string(lineNo) +
                                 ": expected numbers or a header naming columns x and y");
      first = false;
      continue;
    }
    first = false;
    if (!numbers)
      throw std::runtime_error(path + ":" + std::to_string(lineNo) +
                               ": expected finite numbers x, y");
    points.emplace_back(x, y);
  }
  return points;
}

g::VertexData<double> perVertexField(const json& v, const g::VertexData<g::Point2>& points,
                                     const std::string& what) {
  if (v.is_number()) return g::VertexData<double>(points.size(), v.get<double>());
  if (v.is_array()) {
    if (v.size() != points.size())
      throw std::runtime_error(what + " has " + std::to_string(v.size()) + " values for " +
                               std::to_string(points.size()) + " points");
    return v.get<std::vector<double>>();
  }
  if (v.is_string()) {
    try {
      return g::evaluate(g::Expression(v.get<std::string>()), points);
    } catch (const std::exception& e) {
      throw std::runtime_error(what + ": " + e.what());
    }
  }
  throw std::runtime_error(what + " " + checkNumberListOrExpression(v));
}

}  // namespace vaultgraph::nodes
