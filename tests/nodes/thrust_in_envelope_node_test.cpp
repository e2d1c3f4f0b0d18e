// The ThrustInEnvelope node through graphs (issue 15): graphs/dome_assessment.json runs; the
// network it reports lies within the dome's spheres R -+ s t / 2 (computed here), carries
// its loads (residual), and its hinges touch them; the report separates "safe" (GSF >= 1)
// from "solved"; a RhinoVAULT session is assessed inside the envelope of its own heights
// +- t/2 (its force densities as the variables); bad params are located errors.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vaultgraph/engine/graph_description.hpp>
#include <vaultgraph/vaultgraph.hpp>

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
  // t = 0.05 m, a tenth of the example's: t_min is the same 0.42 m (the loads scale with s t,
  // so s_min t does not depend on t), GSF ~ 0.12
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
