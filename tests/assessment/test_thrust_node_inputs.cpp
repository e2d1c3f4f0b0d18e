// ThrustInEnvelope through graphs: inputs it must refuse or flag. A plan beside the envelope
// is an evaluation error located at the node (no report: there is no masonry there); a
// min_thickness search that stops at its lower limit s = 0.001 says t_min is only an upper
// bound (a shallow cap, whose middle surface the triangulation's weights reach exactly).
#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>
#include <vaultgraph/vaultgraph.hpp>

using namespace vaultgraph;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using nlohmann::json;

namespace {
json domeAssessment() {
  std::ifstream in(std::string(VAULTGRAPH_SOURCE_DIR) + "/graphs/dome_assessment.json");
  std::stringstream s;
  s << in.rdbuf();
  return json::parse(s.str());
}
}  // namespace

TEST_CASE("ThrustInEnvelope: a plan beside the envelope is a located error, no report",
          "[assessment]") {
  json graph = domeAssessment();
  // the points' own square, 10 m beside the dome of radius 5 m about the origin
  graph["nodes"]["pts"]["inputs"] = json::object();
  graph["nodes"]["pts"]["params"]["domain"] = {{"outer", {{10, 10}, {20, 10}, {20, 20}, {10, 20}}}};
  Graph g = loadString(graph.dump(1), "beside.json");
  try {
    g.evaluate("report");
    FAIL("no error");
  } catch (const EvaluationError& e) {
    const Diagnostic& d = e.diagnostics().at(0);
    CHECK(d.node == "safe");
    CHECK(d.pointer == "/nodes/safe");
    CHECK_THAT(d.message, Contains("lies outside the envelope's plan"));
    CHECK_THAT(d.format(), StartsWith("beside.json:"));
  }
}

TEST_CASE("ThrustInEnvelope: min_thickness at the search's lower limit is flagged",
          "[assessment]") {
  json graph = domeAssessment();
  graph["nodes"]["env"]["params"]["rise"] = 2.5;  // a shallow cap, opening angle 60 degrees
  graph["nodes"]["safe"]["params"]["support_model"] = "fixed";
  Graph g = loadString(graph.dump(1), "cap.json");
  const json report = g.evaluate("report")->toJson();
  INFO(report.dump());
  REQUIRE(report["solved"] == true);
  CHECK(report["thickness_scale"].get<double>() == Approx(0.001));
  CHECK(report["at_lower_scale_limit"] == true);
  CHECK_THAT(report["verdict"].get<std::string>(),
             StartsWith("safe:") && Contains("t_min <= 0.0005 m") &&
                 Contains("the lower limit of the search") && Contains("GSF >= 1e+03"));
  // the hemisphere's t_min lies well inside the search: not flagged
  Graph hemisphere = loadString(domeAssessment().dump(1), "dome.json");
  const json full = hemisphere.evaluate("report")->toJson();
  CHECK(full["at_lower_scale_limit"] == false);
  CHECK_THAT(full["verdict"].get<std::string>(), Contains("t_min = 0.221 m"));
}

TEST_CASE("ThrustInEnvelope: on a barrel the joint model treats the gable ends as walls",
          "[assessment]") {
  // the gable ends' supports lie above the springing, where (T4)'s half joint is 0 at the
  // crown: (T4) applies only at supports on the springing (envelope_rows.hpp,
  // support_on_springing); before, the default joint model was infeasible even at s = 10
  json graph = domeAssessment();
  graph["nodes"]["env"]["params"]["kind"] = "barrel";
  graph["nodes"]["env"]["params"].erase("radius");  // the barrel's defaults: span and rise 5 m
  Graph g = loadString(graph.dump(1), "barrel.json");
  const json report = g.evaluate("report")->toJson();
  INFO(report.dump());
  REQUIRE(report["solved"] == true);
  CHECK(report["support_model"] == "joint");
  // measured 0.334 (133 vertices); the free model gives 0.204, which the joint model, with
  // more constraints, cannot undercut
  CHECK(report["thickness_scale"].get<double>() > 0.204 - 1e-3);
  CHECK(report["thickness_scale"].get<double>() < 1.0);
}

TEST_CASE("ThrustInEnvelope: Ipopt's acceptable point is a result with a notice, not 'solved'",
          "[assessment]") {
  json graph = domeAssessment();
  graph["nodes"]["safe"]["params"]["support_model"] = "fixed";
  graph["nodes"]["safe"]["params"]["tolerance"] = 1e-30;  // unreachable: stops acceptable
  Graph g = loadString(graph.dump(1), "acceptable.json");
  const json report = g.evaluate("report")->toJson();
  INFO(report.dump());
  CHECK(report["status"] == "solved_to_acceptable_level");
  CHECK(report["solved"] == false);
  // its network meets the constraints as a solved one (to Ipopt's bound relaxation, 1e-8)
  CHECK(report["violation"].get<double>() <= 2e-8);
  CHECK(report["safe"] == true);
  CHECK(report["dual_infeasibility"].is_number());
  CHECK(report["complementarity"].is_number());
  CHECK_THAT(report["notice"].get<std::string>(),
             Contains("acceptable point") && Contains("upper bound"));
  CHECK_THAT(report["verdict"].get<std::string>(), StartsWith("safe:") && Contains("notice"));
  // a solve to tolerance has no notice and is solved
  Graph solved = loadString(domeAssessment().dump(1), "dome.json");
  const json full = solved.evaluate("report")->toJson();
  CHECK(full["solved"] == true);
  CHECK_FALSE(full.contains("notice"));
}
