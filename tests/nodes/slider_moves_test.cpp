// A studio's slider moves (issue 14): after many moves of HeightSolve params, a value the
// cache's history has dropped is recomputed with the warm solver pool to the same bytes as a
// cold evaluation, and the recent values come back from the cache. Truth: the cold graph's
// network JSON, byte for byte.
#include <catch2/catch.hpp>
#include <string>
#include <vaultgraph/vaultgraph.hpp>
#include <vector>

using namespace vaultgraph;

namespace {

const std::string kDome = std::string(VAULTGRAPH_SOURCE_DIR) + "/graphs/dome.json";

Graph dome(double rise, double density) {
  Graph g = Graph::fromFile(kDome, builtinRegistry());
  g.setParam("pts.nx", 23);  // a size no other test solves: the pool starts cold here
  g.setParam("pts.ny", 23);
  g.setParam("hs.target_rise", rise);
  g.setParam("ld.density", density);
  return g;
}

std::size_t solves(const Graph& g) {
  return g.stats().nodes.at("hs").evaluations;
}

}  // namespace

TEST_CASE("HeightSolve: a value recomputed after many slider moves is the cold value's bytes",
          "[nodes][cache]") {
  const std::string cold = dome(0.7, 20).evaluate("vault")->toJson().dump();
  const double lastRise = 0.7 + 0.05 * 12;
  const std::string coldLast = dome(lastRise, 26).evaluate("vault")->toJson().dump();
  Graph g = dome(0.7, 20);
  CHECK(g.evaluate("vault")->toJson().dump() == cold);
  // 12 moves of target_rise, then 3 of the density: more than the cache keeps per node
  for (int k = 1; k <= 12; ++k) {
    g.setParam("hs.target_rise", 0.7 + 0.05 * k);
    g.evaluate("vault");
  }
  for (double density : {22.0, 24.0, 26.0}) {
    g.setParam("ld.density", density);
    g.evaluate("vault");
  }
  REQUIRE(solves(g) == 16);
  CHECK(g.evaluate("vault")->toJson().dump() == coldLast);
  // a recent value comes back from the cache: no solve
  g.setParam("ld.density", 24.0);
  g.evaluate("vault");
  CHECK(solves(g) == 16);
  // the first value, evicted long ago, is recomputed (warm pool) to the cold bytes
  g.setParam("ld.density", 20.0);
  g.setParam("hs.target_rise", 0.7);
  const std::string again = g.evaluate("vault")->toJson().dump();
  CHECK(solves(g) == 17);
  CHECK(again == cold);
  CHECK(g.stats().cache.evictions > 0);
}
