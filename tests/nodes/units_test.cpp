// Units in every output's JSON (issue 13 §1, docs/conventions.md "Units in the JSON"): every
// node of every example graph in graphs/ is evaluated, and in the JSON of each output of the
// geometry types (PointSet, Weights, Triangulation, PowerDiagram, ForceDensities, ThrustNetwork,
// Loads) and of every Record a node computes (the ForceDensity summary, the reports of FitWeights,
// QPEdit, WeightsFromReciprocal and ThrustInEnvelope, the logs of CIMCSmooth and ODTRemesh; not
// the Record node's, which is the user's own JSON, nor Envelope's domain) every non-integer number
// must be covered by a `units` entry: the member's name, or its path of member names
// ("segments.a"), in the nearest enclosing object that has `units`.
#include <catch2/catch.hpp>
#include <filesystem>
#include <set>
#include <vaultgraph/vaultgraph.hpp>

using namespace vaultgraph;
using nlohmann::json;

namespace {

const std::string kGraphs = std::string(VAULTGRAPH_SOURCE_DIR) + "/graphs/";

/// The unit of the member path `path` (names below the units' owner) in `units`: the longest
/// dotted prefix listed, or "" when none.
std::string unitOf(const json* units, const std::vector<std::string>& path) {
  if (!units) return "";
  for (std::size_t n = path.size(); n > 0; --n) {
    std::string key;
    for (std::size_t k = 0; k < n; ++k)
      key += (k ? "." : "") + path[k];
    if (units->contains(key)) return units->at(key).get<std::string>();
  }
  return "";
}

/// Paths of the doubles in `j` that no units entry covers.
void uncovered(const json& j, const json* units, std::vector<std::string> path,
               const std::string& where, std::set<std::string>& out) {
  if (j.is_object()) {
    if (j.contains("units")) {
      REQUIRE(j["units"].is_object());
      for (const auto& [k, u] : j["units"].items())
        CHECK(u.is_string());
      units = &j["units"];
      path.clear();
    }
    for (const auto& [key, value] : j.items()) {
      if (key == "units") continue;
      auto p = path;
      p.push_back(key);
      uncovered(value, units, p, where + "/" + key, out);
    }
  } else if (j.is_array()) {
    for (const json& e : j)
      uncovered(e, units, path, where + "/[]", out);
  } else if (j.is_number_float() && unitOf(units, path).empty()) {
    out.insert(where);
  }
}

const std::set<std::string> kTyped = {"PointSet",     "Weights",        "Triangulation",
                                      "PowerDiagram", "ForceDensities", "ThrustNetwork",
                                      "Loads"};

}  // namespace

TEST_CASE("units: every number of every geometry output of the example graphs has its unit",
          "[nodes][units]") {
  std::set<std::string> typesSeen, nodeTypesSeen;
  for (const auto& entry : std::filesystem::directory_iterator(kGraphs)) {
    if (entry.path().extension() != ".json") continue;
    Graph g = Graph::fromFile(entry.path().string(), builtinRegistry());
    for (const NodeSpec& node : g.spec().nodes) {
      nodeTypesSeen.insert(node.type->name);
      for (const PortSpec& port : node.type->outputs) {
        // not the Record node's (the user's JSON) nor Envelope's domain (PointSet's domain
        // param, whose numbers are metres by that param's definition)
        const bool record = port.type == "Record" && node.type->name != "Record" &&
                            !(node.type->name == "Envelope" && port.name == "domain");
        if (!kTyped.count(port.type) && !record) continue;
        const std::string address = node.id + "." + port.name;
        INFO(entry.path().filename().string() << ": " << address << " (" << port.type << ")");
        const json j = g.evaluate(address)->toJson();
        REQUIRE(j.contains("units"));
        std::set<std::string> missing;
        uncovered(j, nullptr, {}, "", missing);
        for (const std::string& m : missing)
          FAIL_CHECK("no unit for " << m);
        typesSeen.insert(record ? node.type->name + "." + port.name : port.type);
      }
    }
  }
  // every geometry type was seen, and the graphs use every node that makes one
  for (const std::string& t : kTyped)
    CHECK(typesSeen.count(t));
  for (const char* r : {"ForceDensity.summary", "FitWeights.report", "QPEdit.report",
                        "WeightsFromReciprocal.report", "CIMCSmooth.log", "ODTRemesh.log",
                        "ThrustInEnvelope.report"})
    CHECK(typesSeen.count(r));
  for (const char* n : {"PointSet", "Weights", "RegularTriangulate", "PowerDual", "ForceDensity",
                        "HeightSolve", "ImportNetwork", "Loads", "CIMCSmooth", "ODTRemesh",
                        "QPEdit", "FitWeights", "WeightsFromReciprocal", "ThrustInEnvelope"})
    CHECK(nodeTypesSeen.count(n));
}

TEST_CASE("units: the network's quantities and the power diagram's", "[nodes][units]") {
  Graph g = Graph::fromFile(kGraphs + "dome.json", builtinRegistry());
  const json net = g.evaluate("vault")->toJson();
  CHECK(net["units"]["force_densities"] == "kN/m");
  CHECK(net["units"]["reaction_vectors"] == "kN");
  CHECK(net["units"]["vertices"] == "m");
  CHECK(net["force_density_summary"]["units"]["median"] == "kN/m");
  const json d = g.evaluate("dual.diagram")->toJson();
  CHECK(d["units"]["circumcenters"] == "kN");  // gradients of Phi (kN m per m)
  CHECK(d["units"]["power_cell_areas"] == "kN^2");
  CHECK(d["units"]["vertices"] == "m");
}
