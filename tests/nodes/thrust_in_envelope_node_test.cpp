// The ThrustInEnvelope node through graphs (issue 15): graphs/dome_assessment.json runs; the
// network it reports lies within the dome's spheres R -+ s t / 2 (computed here), carries
// its loads (residual), and its hinges touch them; bad params are located errors.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <sstream>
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
  REQUIRE(report["feasible"] == true);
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
