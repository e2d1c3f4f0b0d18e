// The SVG pictures through graphs (issue 14 "Also (the SVGs)", issue 13 §3): on graphs/dome.json,
// the oculus of graphs/vault_with_hole.json and an imported RhinoVAULT network, the network's,
// the triangulation's and the power diagram's SVGs are three different pictures, every element
// lies inside the viewBox, the histogram's bars add up to the count of the summary the graph
// reports, and there is one reaction arrow per support that the network JSON gives a reaction.
#include <catch2/catch.hpp>
#include <vaultgraph/vaultgraph.hpp>

#include "../geometry/svg_elements.hpp"

using namespace vaultgraph;
using nlohmann::json;

namespace {

const std::string kGraphs = std::string(VAULTGRAPH_SOURCE_DIR) + "/graphs/";

std::string svgOf(const Value& v) {
  for (const ValueExport& e : v.exports())
    if (e.extension == "svg") return e.bytes();
  FAIL("no svg export");
  return "";
}

bool hasNode(const Graph& g, const std::string& id) {
  for (const auto& n : g.spec().nodes)
    if (n.id == id) return true;
  return false;
}

/// Supports of a network JSON, and those with a non-zero reaction vector.
std::pair<int, int> supports(const json& net) {
  int all = 0, loaded = 0;
  for (std::size_t i = 0; i < net["supported"].size(); ++i) {
    if (!net["supported"][i].get<bool>()) continue;
    ++all;
    const json& R = net["reaction_vectors"][i];
    loaded += R[0].get<double>() != 0 || R[1].get<double>() != 0 || R[2].get<double>() != 0;
  }
  return {all, loaded};
}

void checkGraph(const std::string& file, const std::string& networkPort) {
  INFO(file);
  Graph g = Graph::fromFile(kGraphs + file, builtinRegistry());
  const ValuePtr network = g.evaluate(networkPort);
  const std::string vault = svgOf(*network);
  const svg_test::Picture pv = svg_test::parse(vault);
  CHECK(svg_test::outside(pv).empty());
  const json net = network->toJson();
  const auto [all, loaded] = supports(net);
  CHECK(int(pv.in("reactions", "line").size()) == loaded);
  CHECK(int(pv.in("supports", "circle").size()) == all);
  CHECK(loaded > 0);
  if (!hasNode(g, "rt")) return;  // an imported network has no triangulation or dual
  const std::string tri = svgOf(*g.evaluate("rt.triangulation"));
  const std::string diagram = svgOf(*g.evaluate("dual.diagram"));
  const std::string densities = svgOf(*g.evaluate("fd.densities"));
  CHECK(vault != tri);
  CHECK(tri != diagram);
  CHECK(vault != diagram);
  for (const std::string* s : {&tri, &diagram, &densities}) {
    const svg_test::Picture p = svg_test::parse(*s);
    INFO(svg_test::outside(p).size() << " elements outside");
    CHECK(svg_test::outside(p).empty());
  }
  // the histogram counts exactly the summary's edges (703 drawn vs 575 counted before)
  const json summary = g.evaluate("fd.summary")->toJson();
  int bars = 0, total = 0;
  const svg_test::Picture histogram = svg_test::parse(densities);  // named: in() points into it
  for (const auto* b : histogram.in("histogram", "rect"))
    ++bars, total += std::stoi(b->attr.at("data-count"));
  CHECK(bars == int(summary["histogram"].size()));
  CHECK(total == summary["count"].get<int>());
  CHECK_THAT(densities, Catch::Contains(std::to_string(summary["count"].get<int>()) + " edges"));
}

}  // namespace

TEST_CASE("svg pictures: dome.json", "[nodes][svg]") {
  checkGraph("dome.json", "hs.network");
  // under its self-weight every support of the dome carries a reaction, the corners too
  // (their own tributary load, though no edge force reaches three of them)
  Graph g = Graph::fromFile(kGraphs + "dome.json", builtinRegistry());
  const auto [all, loaded] = supports(g.evaluate("vault")->toJson());
  CHECK(all == 64);
  CHECK(loaded == 64);
}

TEST_CASE("svg pictures: an oculus (vault_with_hole.json)", "[nodes][svg]") {
  checkGraph("vault_with_hole.json", "hs.network");
}

TEST_CASE("svg pictures: an imported RhinoVAULT network", "[nodes][svg]") {
  checkGraph("rhinovault_barrel.json", "hs.network");
  checkGraph("rhinovault_barrel.json", "rv.network");
}
