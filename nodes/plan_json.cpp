// The PointSet node's domain JSON and its plan (see plan_json.hpp).
#include "plan_json.hpp"

#include <stdexcept>

#include "node_params.hpp"
#include "vaultgraph/engine/input_file.hpp"
#include "vaultgraph/engine/json_data.hpp"

namespace vaultgraph::nodes {

namespace g = geometry;
using nlohmann::json;

namespace {

bool isNumber(const json& v) {
  return v.is_number();
}
bool isPoint(const json& p) {
  return p.is_array() && p.size() == 2 && isNumber(p[0]) && isNumber(p[1]);
}
g::Point2 point(const json& p) {
  return {p[0].get<double>(), p[1].get<double>()};
}

std::string checkPolygon(const json& v) {
  if (std::string e = checkPointList(v); !e.empty()) return e;
  return v.size() < 3 ? "needs at least 3 points" : "";
}

std::string checkCircle(const json& c) {
  if (!c.is_object() || !c.contains("centre") || !isPoint(c["centre"]) || !c.contains("radius") ||
      !isNumber(c["radius"]) || c.size() != 2)
    return "circle must be {\"centre\": [x, y], \"radius\": r}";
  return c["radius"].get<double>() > 0 ? "" : "circle radius must be > 0";
}

std::string checkArc(const json& a) {
  if (a.is_object() && a.contains("points") && a.size() == 1) {
    const json& p = a["points"];
    if (!p.is_array() || p.size() != 3 || !isPoint(p[0]) || !isPoint(p[1]) || !isPoint(p[2]))
      return "arc points must be three [x, y] points: start, one on the arc, end";
    return "";
  }
  if (!a.is_object() || !a.contains("centre") || !isPoint(a["centre"]) || !a.contains("radius") ||
      !isNumber(a["radius"]) || !a.contains("degrees") || !a["degrees"].is_array() ||
      a["degrees"].size() != 2 || !isNumber(a["degrees"][0]) || !isNumber(a["degrees"][1]) ||
      a.size() != 3)
    return "arc must be {\"centre\": [x, y], \"radius\": r, \"degrees\": [from, to]} or "
           "{\"points\": [[x, y], [x, y], [x, y]]}";
  if (!(a["radius"].get<double>() > 0)) return "arc radius must be > 0";
  const double span = a["degrees"][1].get<double>() - a["degrees"][0].get<double>();
  return span > 0 && span < 360 ? "" : "arc degrees [from, to] need 0 < to - from < 360";
}

const char* const kShapes[] = {"polygon", "circle", "arc"};

// a loop: a point list, or {"polygon" | "circle" | "arc": ..., "spacing", "support", "sag"}
std::string checkLoop(const json& v) {
  if (v.is_array()) return checkPolygon(v);
  if (!v.is_object())
    return "must be a list of [x, y] points or {\"polygon\" | \"circle\" | \"arc\": ...}";
  int shapes = 0;
  for (const char* s : kShapes)
    shapes += v.contains(s);
  if (shapes != 1) return "needs exactly one of \"polygon\", \"circle\", \"arc\"";
  if (v.contains("polygon"))
    if (std::string e = checkPolygon(v["polygon"]); !e.empty()) return "polygon " + e;
  if (v.contains("circle"))
    if (std::string e = checkCircle(v["circle"]); !e.empty()) return e;
  if (v.contains("arc"))
    if (std::string e = checkArc(v["arc"]); !e.empty()) return e;
  if (v.contains("spacing") && !(isNumber(v["spacing"]) && v["spacing"].get<double>() > 0))
    return "spacing must be a number > 0 (m)";
  if (v.contains("support") && v["support"] != "supported" && v["support"] != "unsupported")
    return "support must be \"supported\" or \"unsupported\"";
  if (v.contains("sag")) {
    if (!isNumber(v["sag"]) || !(v["sag"].get<double>() >= 0))
      return "sag must be a number >= 0 (arc height / chord)";
    if (v.value("support", "supported") != "unsupported")
      return "sag shapes a free edge: it needs \"support\": \"unsupported\"";
  }
  for (auto it = v.begin(); it != v.end(); ++it) {
    const std::string& k = it.key();
    if (k != "polygon" && k != "circle" && k != "arc" && k != "spacing" && k != "support" &&
        k != "sag")
      return "unknown key '" + k + "' (a loop takes polygon, circle or arc, spacing, support, sag)";
  }
  return "";
}

g::PlanLoop loopFromJson(const json& v) {
  if (v.is_array()) return g::polygon_loop(pointsFromJson(v, "loop"));
  g::PlanLoop L;
  if (v.contains("polygon")) L = g::polygon_loop(pointsFromJson(v["polygon"], "polygon"));
  if (v.contains("circle")) L = g::circle_loop(point(v["circle"]["centre"]), v["circle"]["radius"]);
  if (v.contains("arc")) {
    const json& a = v["arc"];
    L = a.contains("points")
            ? g::arc_loop(point(a["points"][0]), point(a["points"][1]), point(a["points"][2]))
            : g::arc_loop(point(a["centre"]), a["radius"], a["degrees"][0], a["degrees"][1]);
  }
  L.spacing = v.value("spacing", 0.0);
  L.supported = v.value("support", "supported") == "supported";
  if (v.contains("sag")) L.sag = v["sag"];
  return L;
}

}  // namespace

std::string checkPlanDomain(const json& v) {
  if (!v.is_object())
    return "must be {\"rectangle\": [xmin, ymin, xmax, ymax]} or {\"outer\": loop, \"holes\": "
           "[loop, ...]}";
  if (v.contains("rectangle")) {
    const json& r = v["rectangle"];
    if (!r.is_array() || r.size() != 4 || !isNumber(r[0]) || !isNumber(r[1]) || !isNumber(r[2]) ||
        !isNumber(r[3]))
      return "rectangle must be [xmin, ymin, xmax, ymax]";
    if (!(r[0].get<double>() < r[2].get<double>() && r[1].get<double>() < r[3].get<double>()))
      return "rectangle must have xmin < xmax and ymin < ymax";
    return v.size() == 1 ? "" : "a rectangle domain takes no other keys";
  }
  if (!v.contains("outer")) return "needs \"rectangle\" or \"outer\"";
  if (std::string e = checkLoop(v["outer"]); !e.empty()) return "outer " + e;
  if (v.contains("holes")) {
    if (!v["holes"].is_array()) return "holes must be a list of loops";
    for (std::size_t k = 0; k < v["holes"].size(); ++k)
      if (std::string e = checkLoop(v["holes"][k]); !e.empty())
        return "hole " + std::to_string(k) + " " + e;
  }
  for (auto it = v.begin(); it != v.end(); ++it)
    if (it.key() != "outer" && it.key() != "holes") return "unknown key '" + it.key() + "'";
  return "";
}

g::Plan planFromJson(const json& v) {
  if (std::string e = checkPlanDomain(v); !e.empty()) throw std::runtime_error("domain " + e);
  if (v.contains("rectangle")) {
    const json& r = v["rectangle"];
    return g::plan_from_domain(g::Domain::rectangle(r[0], r[1], r[2], r[3]));
  }
  g::Plan plan;
  plan.loops.push_back(loopFromJson(v["outer"]));
  if (v.contains("holes"))
    for (const json& h : v["holes"])
      plan.loops.push_back(loopFromJson(h));
  return plan;
}

g::Plan readPlanFile(const std::string& path) {
  const bool csv = path.size() > 4 && path.substr(path.size() - 4) == ".csv";
  if (csv) {
    g::Plan plan;
    plan.loops.push_back(g::polygon_loop(readPointsCsv(path)));
    return plan;
  }
  const json v = parseJsonData(readInputFile(path), path);
  try {
    return planFromJson(v);
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

}  // namespace vaultgraph::nodes
