// JSON param unpacking for the thrust-network nodes (see node_params.hpp).
#include "node_params.hpp"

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

std::string checkDomain(const json& v) {
  if (!v.is_object())
    return "must be {\"rectangle\": [xmin, ymin, xmax, ymax]} or {\"outer\": [...], \"holes\": "
           "[...]}";
  if (v.contains("rectangle")) {
    const json& r = v["rectangle"];
    if (!r.is_array() || r.size() != 4 || !r[0].is_number() || !r[1].is_number() ||
        !r[2].is_number() || !r[3].is_number())
      return "rectangle must be [xmin, ymin, xmax, ymax]";
    if (!(r[0].get<double>() < r[2].get<double>() && r[1].get<double>() < r[3].get<double>()))
      return "rectangle must have xmin < xmax and ymin < ymax";
    return v.size() == 1 ? "" : "a rectangle domain takes no other keys";
  }
  if (!v.contains("outer")) return "needs \"rectangle\" or \"outer\"";
  if (std::string e = checkPointList(v["outer"]); !e.empty()) return "outer " + e;
  if (v["outer"].size() < 3) return "outer needs at least 3 points";
  if (v.contains("holes")) {
    if (!v["holes"].is_array()) return "holes must be a list of loops";
    for (std::size_t k = 0; k < v["holes"].size(); ++k) {
      if (std::string e = checkPointList(v["holes"][k]); !e.empty())
        return "hole " + std::to_string(k) + " " + e;
      if (v["holes"][k].size() < 3) return "hole " + std::to_string(k) + " needs at least 3 points";
    }
  }
  for (auto it = v.begin(); it != v.end(); ++it)
    if (it.key() != "outer" && it.key() != "holes") return "unknown key '" + it.key() + "'";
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

g::Domain domainFromJson(const json& v) {
  if (std::string e = checkDomain(v); !e.empty()) throw std::runtime_error("domain " + e);
  if (v.contains("rectangle")) {
    const json& r = v["rectangle"];
    return g::Domain::rectangle(r[0], r[1], r[2], r[3]);
  }
  g::Domain d;
  d.outer = pointsFromJson(v["outer"], "outer");
  if (v.contains("holes"))
    for (const json& h : v["holes"])
      d.holes.push_back(pointsFromJson(h, "hole"));
  return d;
}

g::Domain readDomainFile(const std::string& path) {
  const bool csv = path.size() > 4 && path.substr(path.size() - 4) == ".csv";
  if (csv) {
    g::Domain d;
    d.outer = readPointsCsv(path);
    return d;
  }
  const json v = parseJsonData(readInputFile(path), path);
  try {
    return domainFromJson(v);
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

g::MeshData readMeshFile(const std::string& path) {
  return g::read_mesh_text(readInputFile(path), path, path);
}

std::vector<g::Point2> readPointsCsv(const std::string& path) {
  std::istringstream in(readInputFile(path));
  std::string line;
  std::vector<g::Point2> points;
  int xCol = 0, yCol = 1, lineNo = 0;
  auto split = [](const std::string& s) {
    std::vector<std::string> cells;
    std::stringstream ss(s);
    std::string c;
    while (std::getline(ss, c, ',')) {
      c.erase(0, c.find_first_not_of(" \t\r"));
      c.erase(c.find_last_not_of(" \t\r") + 1);
      cells.push_back(c);
    }
    return cells;
  };
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    std::vector<std::string> cells = split(line);
    auto number = [&](int col, double& out) {
      if (col >= int(cells.size())) return false;
      char* end = nullptr;
      out = std::strtod(cells[col].c_str(), &end);
      return !cells[col].empty() && end && *end == '\0' && std::isfinite(out);
    };
    double x = 0, y = 0;
    if (points.empty() && (!number(xCol, x) || !number(yCol, y))) {  // a header row?
      xCol = yCol = -1;
      for (int c = 0; c < int(cells.size()); ++c) {
        if (cells[c] == "x" || cells[c] == "X") xCol = c;
        if (cells[c] == "y" || cells[c] == "Y") yCol = c;
      }
      if (xCol < 0 || yCol < 0)
        throw std::runtime_error(path + ":" + std::to_string(lineNo) +
                                 ": expected numbers or a header naming columns x and y");
      continue;
    }
    if (!number(xCol, x) || !number(yCol, y))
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
