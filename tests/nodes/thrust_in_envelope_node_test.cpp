// The ThrustInEnvelope node through graphs (issue 15): graphs/dome_assessment.json runs; the
// network it reports lies within the dome's spheres R -+ s t / 2 (computed here), carries
// its loads (residual), and its hinges touch them; the report separates "safe" (GSF >= 1)
// from "solved"; a RhinoVAULT session is assessed inside the envelope of its own heights
// +- t/2 (its force densities as the variables); bad params are located errors.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vaultgraph/engine/graph_description.hpp>
#include <vaultgraph/vaultgraph.hpp>

#include "../geometry/svg_elements.hpp"

using namespace vaultgraph;
using nlohmann::json;

namespace {
std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

TEST_CASE("ThrustInEnvelope: the dome example's network lies within the thickness s t",
          "[assessment]") {
  Graph g =
      loadString(readFile(std::string(VAULTGRAPH_SOURCE_DIR) + "/graphs/dome_assessment.json"),
                 "dome_assessment.json");
  const json report = g.evaluate("report")->toJson();
  const json net = g.evaluate("network")->toJson();
  REQUIRE(report["solved"] == true);
  CHECK(report["safe"] == true);  // GSF > 1
  CHECK_THAT(report["verdict"].get<std::string>(), Catch::Matchers::StartsWith("safe:"));
  CHECK(report["support_model"] == "joint");
  CHECK(report["self_weight"] == "tributary");  // the default
  const double s = report["thickness_scale"], R = 5, t = 0.5;
  CHECK(report["gsf"].get<double>() == Approx(1 / s));
  CHECK(report["t_min"].get<double>() == Approx(s * t));
  CHECK(s < 1);  // the nominal dome is safe (GSF > 1)
  double worst = 0;
  for (std::size_t i = 0; i < net["vertices"].size(); ++i) {
    const json& v = net["vertices"][i];
    const double r = std::hypot(v[0].get<double>(), v[1].get<double>()), z = v[2];
    const double ri = R - s * t / 2, re = R + s * t / 2;
    const double lo = r < ri ? std::sqrt(ri * ri - r * r) : 0.0, hi = std::sqrt(re * re - r * r);
    worst = std::max({worst, lo - z, z - hi});
  }
  CHECK(worst <= 1e-6);
  CHECK(net["residual"]["max"].get<double>() <= 1e-6);
  CHECK(!report["intrados_contacts"].empty());
  CHECK(!report["extrados_contacts"].empty());
}

TEST_CASE("ThrustInEnvelope: the unit weight is the Envelope's unless given", "[assessment]") {
  // the loads of (T1) are linear in the unit weight (best_fit: s = 1), so the envelope's
  // density must reach them: total load 18 / 24 of the param's 24
  Graph g =
      loadString(readFile(std::string(VAULTGRAPH_SOURCE_DIR) + "/graphs/dome_assessment.json"),
                 "dome_assessment.json");
  g.setParam("safe.objective", "best_fit");
  g.setParam("env.density", 18.0);
  const auto totalLoad = [&g] {
    double total = 0;
    const json network = g.evaluate("network")->toJson();  // kept: the loop reads into it
    for (const json& f : network["loads"])
      total += f.get<double>();
    return total;
  };
  const json fromEnvelope = g.evaluate("report")->toJson();
  const double load18 = totalLoad();
  REQUIRE(fromEnvelope["solved"] == true);
  CHECK(fromEnvelope["density"] == 18.0);
  CHECK(fromEnvelope["density_from"] == "envelope");
  CHECK(!fromEnvelope.contains("fill"));
  g.setParam("safe.density", 18.0);
  const json given = g.evaluate("report")->toJson();
  CHECK(given["density_from"] == "param");
  CHECK(given["thrust"].get<double>() == fromEnvelope["thrust"].get<double>());
  CHECK(totalLoad() == load18);
  g.setParam("safe.density", 24.0);
  CHECK(totalLoad() == Approx(load18 * 24 / 18).epsilon(1e-12));
  // a fill on the envelope is not carried by (T1): the report says so
  g.setParam("env.fill_density", 16.0);
  g.setParam("env.fill_level", 2.0);
  CHECK(g.evaluate("report")->toJson().contains("fill"));
}

TEST_CASE(
    "ThrustInEnvelope: self_weight vertex lumps the weight at the vertices (less at the rim and "
    "a thicker t_min than tributary's) and is stated in the report. An unknown one is a "
    "located error",
    "[assessment]") {
  const std::string text =
      readFile(std::string(VAULTGRAPH_SOURCE_DIR) + "/graphs/dome_assessment.json");
  const std::string from = "\"support_model\": \"joint\"";
  const auto with = [&](const std::string& self_weight) {
    std::string changed = text;
    changed.replace(changed.find(from), from.size(),
                    from + ", \"self_weight\": \"" + self_weight + "\"");
    return changed;
  };
  Graph tributary = loadString(text, "dome_assessment.json");
  Graph vertex = loadString(with("vertex"), "vertex.json");
  const json a = tributary.evaluate("report")->toJson(), b = vertex.evaluate("report")->toJson();
  REQUIRE(a["solved"] == true);
  REQUIRE(b["solved"] == true);
  CHECK(b["self_weight"] == "vertex");
  INFO("t_min tributary " << a["t_min"] << ", vertex " << b["t_min"]);
  CHECK(b["t_min"].get<double>() > 1.1 * a["t_min"].get<double>());
  try {
    Graph g = loadString(with("lumped"), "bad.json");
    g.evaluate("report");
    FAIL("no error");
  } catch (const DiagnosticError& e) {
    const Diagnostic& d = e.diagnostics().at(0);
    CHECK(d.node == "safe");
    CHECK(d.pointer == "/nodes/safe/params/self_weight");
    CHECK_THAT(d.format(), Catch::Matchers::StartsWith("bad.json:"));
  }
}

TEST_CASE("ThrustInEnvelope: an unknown objective is a located param error", "[assessment]") {
  std::string text = readFile(std::string(VAULTGRAPH_SOURCE_DIR) + "/graphs/dome_assessment.json");
  const std::string from = "\"objective\": \"min_thickness\"";
  text.replace(text.find(from), from.size(), "\"objective\": \"safest\"");
  try {
    Graph g = loadString(text, "bad.json");
    g.evaluate("report");
    FAIL("no error");
  } catch (const DiagnosticError& e) {
    const Diagnostic& d = e.diagnostics().at(0);
    CHECK(d.node == "safe");
    CHECK(d.pointer == "/nodes/safe/params/objective");
    CHECK_THAT(d.format(), Catch::Matchers::StartsWith("bad.json:"));
  }
}

namespace {
std::string domeAt(double thickness) {
  std::string text = readFile(std::string(VAULTGRAPH_SOURCE_DIR) + "/graphs/dome_assessment.json");
  const std::string from = "\"thickness\": 0.5";
  text.replace(text.find(from), from.size(), "\"thickness\": " + std::to_string(thickness));
  return text;
}
}  // namespace

TEST_CASE("ThrustInEnvelope: a min_thickness solve with GSF < 1 is solved but not safe",
          "[assessment]") {
  // t = 0.05 m, a tenth of the example's: t_min is the same 0.22 m (the loads scale with s t,
  // so s_min t does not depend on t), GSF ~ 0.23
  Graph g = loadString(domeAt(0.05), "thin_dome.json");
  const json report = g.evaluate("report")->toJson();
  INFO(report.dump());
  REQUIRE(report["solved"] == true);
  CHECK(report["gsf"].get<double>() < 1);
  CHECK(report["t_min"].get<double>() > 0.05);
  CHECK(report["safe"] == false);
  CHECK_THAT(report["verdict"].get<std::string>(), Catch::Matchers::StartsWith("not safe:"));
  CHECK(graphMetric(g, "report", "safe").value == 0.0);
  CHECK(graphMetric(g, "report", "solved").value == 1.0);
}

TEST_CASE(
    "ThrustInEnvelope: a RhinoVAULT session fits within its own heights +- t/2, not a much "
    "thinner shell",
    "[assessment]") {
  const std::string session =
      std::string(VAULTGRAPH_SOURCE_DIR) + "/tests/data/rhinovault/examples_barrel_6.json";
  // the session's thrust surface as a middle-surface mesh (OBJ written here from its JSON)
  Graph import = loadString(
      json{{"vaultgraph", 1},
           {"nodes", {{"rv", {{"type", "ImportNetwork"}, {"params", {{"file", session}}}}}}},
           {"outputs", {{"stored", "rv.network"}}}}
          .dump());
  const json stored = import.evaluate("stored")->toJson();
  const std::filesystem::path obj =
      std::filesystem::temp_directory_path() / "vaultgraph_barrel_middle_test.obj";
  {
    std::ofstream out(obj);
    out.precision(17);
    for (const json& v : stored["vertices"])
      out << "v " << v[0].get<double>() << " " << v[1].get<double>() << " " << v[2].get<double>()
          << "\n";
    for (const json& f : stored["faces"])
      out << "f " << f[0].get<int>() + 1 << " " << f[1].get<int>() + 1 << " " << f[2].get<int>() + 1
          << "\n";
  }
  const auto assess = [&](double thickness) {
    const json graph = {
        {"vaultgraph", 1},
        {"nodes",
         {{"rv", {{"type", "ImportNetwork"}, {"params", {{"file", session}}}}},
          {"env",
           {{"type", "Envelope"},
            {"params",
             {{"kind", "middle_mesh"}, {"middle_file", obj.string()}, {"thickness", thickness}}}}},
          {"safe",
           {{"type", "ThrustInEnvelope"},
            {"inputs", {{"densities", "rv.densities"}, {"envelope", "env.envelope"}}}}}}},
        {"outputs", {{"report", "safe.report"}, {"network", "safe.network"}}}};
    Graph g = loadString(graph.dump(), "session_assessment.json");
    return std::make_pair(g.evaluate("report")->toJson(), g.evaluate("network")->toJson());
  };
  const auto [report, network] = assess(0.5);
  INFO(report.dump());
  CHECK(report["safe"] == true);
  CHECK(report["support_model"] == "joint");
  CHECK(network["residual"]["max"].get<double>() <= 1e-6);
  // the network keeps the session's plan and connectivity
  REQUIRE(network["vertices"].size() == stored["vertices"].size());
  CHECK(network["edges"] == stored["edges"]);
  for (std::size_t i = 0; i < stored["vertices"].size(); ++i) {
    CHECK(network["vertices"][i][0] == stored["vertices"][i][0]);
    CHECK(network["vertices"][i][1] == stored["vertices"][i][1]);
  }
  const auto [thin, thin_network] = assess(0.02);
  INFO(thin.dump());
  CHECK(thin["safe"] == false);
  CHECK(thin["solved"] == false);
  CHECK(thin["violation"].get<double>() > 1e-3);
  std::filesystem::remove(obj);
}

TEST_CASE(
    "ThrustInEnvelope: the section output lies in its viewBox and draws the network's heights",
    "[assessment][svg]") {
  Graph g =
      loadString(readFile(std::string(VAULTGRAPH_SOURCE_DIR) + "/graphs/dome_assessment.json"),
                 "dome_assessment.json");
  const ValuePtr section = g.evaluate("section");
  const json cut = section->toJson();
  const json net = g.evaluate("network")->toJson();
  std::string svg;
  for (const ValueExport& e : section->exports())
    if (e.extension == "svg") svg = e.bytes();
  REQUIRE(!svg.empty());
  const svg_test::Picture p = svg_test::parse(svg);
  // inside the viewBox: lines, circles, rects and texts by svg_test::outside (the white
  // background rect aside), every vertex of the polygons and polylines here
  svg_test::Picture simple = p;
  simple.elements.clear();
  int vertices_outside = 0;
  for (const svg_test::Element& e : p.elements) {
    if (e.tag == "polygon" || e.tag == "polyline") {
      std::istringstream in(e.attr.at("points"));
      std::string xy;
      while (in >> xy) {
        const double x = std::stod(xy.substr(0, xy.find(','))),
                     y = std::stod(xy.substr(xy.find(',') + 1));
        vertices_outside += x < -0.01 || x > p.width + 0.01 || y < -0.01 || y > p.height + 0.01;
      }
    } else if (!(e.tag == "rect" && e.attr.at("width") == "100%")) {
      simple.elements.push_back(e);
    }
  }
  INFO(svg_test::outside(simple).size() << " elements outside the viewBox");
  CHECK(svg_test::outside(simple).empty());
  CHECK(vertices_outside == 0);
  CHECK_THAT(svg, Catch::Contains("in m (1:1)"));
  // pixels back to metres: the frame (x = u = 0 at its left edge, 1:1 scale) and the dashed
  // springing line z = 0
  const double ax = cut["from"][0], ay = cut["from"][1], bx = cut["to"][0];
  REQUIRE(cut["to"][1].get<double>() == ay);  // the default cut runs along x
  const svg_test::Element *frame = nullptr, *springing = nullptr, *thrust = nullptr;
  for (const svg_test::Element& e : p.elements) {
    if (e.tag == "rect" && e.attr.count("stroke") && e.attr.at("fill") == "none") frame = &e;
    if (e.tag == "line" && e.attr.count("stroke-dasharray")) springing = &e;
    if (e.tag == "polyline" && e.attr.count("class") && e.attr.at("class") == "thrust") thrust = &e;
  }
  REQUIRE(frame);
  REQUIRE(springing);
  REQUIRE(thrust);
  const double scale = frame->num("width") / (bx - ax), left = frame->num("x");
  const double y_springing = springing->num("y1");
  // the network's crossings of the plane y = ay, computed here from its vertices and edges
  std::vector<std::pair<double, double>> crossings;  // (x, z)
  for (const json& e : net["edges"]) {
    const json &u = net["vertices"][e[0].get<int>()], &v = net["vertices"][e[1].get<int>()];
    const double du = u[1].get<double>() - ay, dv = v[1].get<double>() - ay;
    if (du * dv >= 0) continue;
    const double t = du / (du - dv);
    crossings.push_back({u[0].get<double>() + t * (v[0].get<double>() - u[0].get<double>()),
                         u[2].get<double>() + t * (v[2].get<double>() - u[2].get<double>())});
  }
  for (const json& v : net["vertices"])  // vertices on the plane (the rim supports at y = 0)
    if (v[1].get<double>() == ay) crossings.push_back({v[0].get<double>(), v[2].get<double>()});
  std::sort(crossings.begin(), crossings.end());  // one per point (edges meeting at a support)
  crossings.erase(std::unique(crossings.begin(), crossings.end(),
                              [](const auto& p, const auto& q) {
                                return std::hypot(p.first - q.first, p.second - q.second) < 1e-9;
                              }),
                  crossings.end());
  std::istringstream points(thrust->attr.at("points"));
  std::string pair;
  int drawn = 0;
  double worst = 0;
  while (points >> pair) {
    const double px = std::stod(pair.substr(0, pair.find(','))),
                 py = std::stod(pair.substr(pair.find(',') + 1));
    const double x = ax + (px - left) / scale, z = (y_springing - py) / scale;
    double nearest = INFINITY;
    for (const auto& [cx, cz] : crossings)
      nearest = std::min(nearest, std::hypot(cx - x, cz - z));
    worst = std::max(worst, nearest);
    ++drawn;
  }
  INFO(drawn << " thrust points drawn, " << crossings.size() << " crossings; worst " << worst
             << " m");
  CHECK(drawn == int(crossings.size()));
  CHECK(drawn == cut["crossings"].get<int>());
  CHECK(worst <= 1e-3);
  // hinges marked, both kinds
  int intrados = 0, extrados = 0;
  for (const svg_test::Element& e : p.elements)
    if (e.tag == "circle" && e.attr.count("class")) {
      intrados += e.attr.at("class") == "hinge-intrados";
      extrados += e.attr.at("class") == "hinge-extrados";
    }
  CHECK(intrados > 0);
  CHECK(extrados > 0);
}
