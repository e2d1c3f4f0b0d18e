// ThrustInEnvelope's hinge lists, recomputed from the network it outputs: on the dome example
// (R = 5 m, t = 0.5 m, joint model: every height free) a vertex is an intrados (extrados)
// contact exactly when its height is within 1e-4 of the local thickness of the intrados
// (extrados) sphere R -+ s t / 2 at the answer's s (docs/assessment.md, "Reading the report"),
// the spheres computed here, not by the envelope.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <sstream>
#include <vaultgraph/vaultgraph.hpp>

using namespace vaultgraph;
using nlohmann::json;

TEST_CASE("ThrustInEnvelope: the reported hinges are the vertices on the intrados / extrados",
          "[assessment]") {
  std::ifstream in(std::string(VAULTGRAPH_SOURCE_DIR) + "/graphs/dome_assessment.json");
  std::stringstream text;
  text << in.rdbuf();
  Graph g = loadString(text.str(), "dome_assessment.json");
  const json report = g.evaluate("report")->toJson();
  const json net = g.evaluate("network")->toJson();
  REQUIRE(report["solved"] == true);
  REQUIRE(report["support_model"] == "joint");
  const double s = report["thickness_scale"], R = 5, t = 0.5;
  const double ri = R - s * t / 2, re = R + s * t / 2;
  std::vector<int> intrados, extrados;
  for (std::size_t i = 0; i < net["vertices"].size(); ++i) {
    const json& v = net["vertices"][i];
    const double r = std::hypot(v[0].get<double>(), v[1].get<double>()), z = v[2];
    const double lo = r < ri ? std::sqrt(ri * ri - r * r) : 0.0, hi = std::sqrt(re * re - r * r);
    const double tolerance = 1e-4 * (hi - lo);
    if (z - lo <= tolerance) intrados.push_back(static_cast<int>(i));
    if (hi - z <= tolerance) extrados.push_back(static_cast<int>(i));
  }
  CHECK(report["intrados_contacts"].get<std::vector<int>>() == intrados);
  CHECK(report["extrados_contacts"].get<std::vector<int>>() == extrados);
  // a thinnest envelope touches both sides (the hinge lines of a collapse mechanism)
  CHECK(intrados.size() >= 3);
  CHECK(extrados.size() >= 3);
}
