// Sweeps in the engine: row generation (product, zip, random, Latin hypercube), SPEC parsing,
// up-front checks, and one shared cache across points and threads.
#include <catch2/catch.hpp>
#include <set>

#include "test_nodes.hpp"

using namespace vaultgraph;
using nlohmann::json;
using vaultgraph::test::testRegistry;

namespace {
const char* kGraph = R"({"vaultgraph": 1, "nodes": {
    "a": {"type": "Source", "params": {"value": 1}},
    "b": {"type": "Add", "inputs": {"a": "a.value"}, "params": {"offset": 1}},
    "c": {"type": "Add", "inputs": {"a": "b.sum"}},
    "s": {"type": "Split", "inputs": {"x": "c.sum"}}},
  "outputs": {"c": "c.sum"}})";
}

TEST_CASE("sweep: SPECs a:b:n, log:a:b:n and JSON lists", "[engine][sweep]") {
  SweepAxis lin = parseAxis("a.value", "0:1:5", false);
  CHECK(lin.values == std::vector<json>{0.0, 0.25, 0.5, 0.75, 1.0});
  SweepAxis ints = parseAxis("a.count", "1:4:4", false);
  CHECK(ints.values == std::vector<json>{1, 2, 3, 4});
  CHECK(ints.values[0].is_number_integer());
  SweepAxis lg = parseAxis("a.value", "log:1:100:3", false);
  CHECK(lg.values[1].get<double>() == Approx(10.0));
  CHECK(lg.values[2].get<double>() == 100.0);
  SweepAxis list = parseAxis("a.mode", R"(["plain", "fancy"])", false);
  CHECK(list.values == std::vector<json>{"plain", "fancy"});
  CHECK(parseAxis("a.value", "2:3", true).isRange);
  for (const char* bad : {"1:2", "a:b:3", "1:2:0", "1:2:2.5", "log:0:1:3", "[]", "[1,", "7"})
    CHECK_THROWS_AS(parseAxis("a.value", bad, false), GraphError);
  CHECK_THROWS_WITH(parseAxis("a.value", "1:2", false), Catch::Contains("needs a count"));
}

TEST_CASE("sweep: the cartesian product varies the first axis slowest, zip pairs",
          "[engine][sweep]") {
  SweepSpec s;
  s.axes = {parseAxis("a.value", "[1, 2]", false), parseAxis("b.offset", "[10, 20, 30]", false)};
  std::vector<SweepRow> rows = sweepRows(s);
  REQUIRE(rows.size() == 6);
  CHECK(rows[0].values == std::vector<json>{1, 10});
  CHECK(rows[2].values == std::vector<json>{1, 30});
  CHECK(rows[3].values == std::vector<json>{2, 10});
  CHECK(rows[5].index == 5);
  s.zip = true;
  CHECK_THROWS_WITH(sweepRows(s), Catch::Contains("equal length"));
  s.axes[1] = parseAxis("b.offset", "[10, 20]", false);
  rows = sweepRows(s);
  REQUIRE(rows.size() == 2);
  CHECK(rows[1].values == std::vector<json>{2, 20});
}

TEST_CASE("sweep: Latin hypercube samples hit every stratum of every axis once",
          "[engine][sweep]") {
  SweepSpec s;
  s.samples = 50;
  s.method = "lhs";
  s.seed = 9;
  s.axes = {parseAxis("a.value", "0:1", true), parseAxis("b.offset", "-5:5", true)};
  std::vector<SweepRow> rows = sweepRows(s);
  REQUIRE(rows.size() == 50);
  std::set<int> strata0, strata1;
  for (const SweepRow& r : rows) {
    double u0 = r.values[0].get<double>(), u1 = (r.values[1].get<double>() + 5) / 10;
    REQUIRE((u0 >= 0 && u0 < 1 && u1 >= 0 && u1 < 1));
    strata0.insert(int(u0 * 50));
    strata1.insert(int(u1 * 50));
  }
  CHECK(strata0.size() == 50);
  CHECK(strata1.size() == 50);
  CHECK(sweepRows(s)[17].values == rows[17].values);  // seeded: the same every time
  s.seed = 10;
  CHECK(sweepRows(s)[17].values != rows[17].values);
  s.method = "random";
  std::vector<SweepRow> random = sweepRows(s);
  std::set<int> rstrata;
  for (const SweepRow& r : random)
    rstrata.insert(int(r.values[0].get<double>() * 50));
  CHECK(rstrata.size() < 50);  // plain random sampling leaves strata empty (with this seed)
}

TEST_CASE("sweep: unknown params, invalid values and unknown metrics fail up front",
          "[engine][sweep]") {
  GraphSpec g = parseGraph(kGraph, "g.json", testRegistry());
  SweepSpec s;
  s.axes = {parseAxis("a.valeu", "[1]", false), parseAxis("a.count", "[1000]", false),
            parseAxis("zz.value", "[1]", false)};
  s.metrics = {parseMetric("x=c.summ"), parseMetric("y=s.int_part"), parseMetric("z=nowhere")};
  try {
    checkSweep(s, g);
    FAIL("accepted");
  } catch (const GraphError& e) {
    const std::string all = e.what();
    CHECK_THAT(all, Catch::Contains("has no param 'valeu' (did you mean 'value'?)"));
    CHECK_THAT(all, Catch::Contains("out of range"));
    CHECK_THAT(all, Catch::Contains("unknown node"));
    CHECK_THAT(all, Catch::Contains("has no output 'summ' (did you mean 'sum'?)"));
    CHECK_THAT(all, Catch::Contains("'nowhere' is neither a graph output nor node.port"));
    CHECK(e.diagnostics().size() == 5);
  }
}

TEST_CASE(
    "sweep: points share one cache, upstream of the varied param runs once, on any "
    "number of threads",
    "[engine][sweep]") {
  GraphSpec g = parseGraph(kGraph, "g.json", testRegistry());
  SweepSpec s;
  s.axes = {parseAxis("c.offset", "0:9:40", false)};
  s.metrics = {parseMetric("c=c"), parseMetric("frac=s.frac_part")};
  for (int jobs : {1, 2}) {
    INFO("jobs " << jobs);
    std::vector<SweepResult> results;
    SweepOptions o;
    o.jobs = jobs;
    o.onResult = [&](const SweepResult& r) { results.push_back(r); };
    SweepStats st = runSweep(g, testRegistry(), s, sweepRows(s), o);
    REQUIRE(results.size() == 40);
    for (std::size_t i = 0; i < results.size(); ++i) {
      CHECK(results[i].index == i);  // delivered in row order
      CHECK(results[i].ok);
      CHECK(results[i].metrics[0].get<double>() == Approx(2 + 9.0 * double(i) / 39));
    }
    CHECK(st.graph.nodes.at("a").evaluations == 1);
    CHECK(st.graph.nodes.at("b").evaluations == 1);
    CHECK(st.graph.nodes.at("c").evaluations == 40);
    CHECK(st.graph.nodes.at("s").evaluations == 40);
  }
}

TEST_CASE(
    "sweep: a node on the fastest axis runs once per value however many values it has (no "
    "per-node history in a sweep's cache)",
    "[engine][sweep]") {
  // b depends on the fast axis only: 12 values, revisited in the slow axis's second pass. A
  // cache keeping a node's last 8 outputs (Cache's history, for the studio) would evict them
  // before that pass and run b 24 times.
  GraphSpec g = parseGraph(kGraph, "g.json", testRegistry());
  SweepSpec s;
  s.axes = {parseAxis("c.offset", "[0, 1]", false), parseAxis("b.offset", "0:11:12", false)};
  s.metrics = {parseMetric("c=c")};
  SweepOptions o;
  o.jobs = 1;
  SweepStats st = runSweep(g, testRegistry(), s, sweepRows(s), o);
  CHECK(st.graph.nodes.at("a").evaluations == 1);
  CHECK(st.graph.nodes.at("b").evaluations == 12);
  // the same sweep on a cache with a studio's history of 8 outputs per node: b is evicted
  // before the second pass and runs again (what the sweep's own cache must not do)
  o.cache = std::make_shared<Cache>(std::size_t(1) << 30, 8);
  st = runSweep(g, testRegistry(), s, sweepRows(s), o);
  CHECK(st.graph.nodes.at("b").evaluations == 24);
}

TEST_CASE("sweep: a failing row is reported in its row, the others run", "[engine][sweep]") {
  GraphSpec g = parseGraph(R"({"vaultgraph": 1, "nodes": {
      "a": {"type": "Source"}, "f": {"type": "Fail", "inputs": {"x": "a.value"}}},
    "outputs": {"f": "f.value"}})",
                           "g.json", testRegistry());
  SweepSpec s;
  s.axes = {parseAxis("f.fail", "[false, true, false]", false)};
  s.metrics = {parseMetric("v=f")};
  std::vector<SweepResult> results;
  SweepOptions o;
  o.jobs = 2;
  o.onResult = [&](const SweepResult& r) { results.push_back(r); };
  SweepStats st = runSweep(g, testRegistry(), s, sweepRows(s), o);
  REQUIRE(results.size() == 3);
  CHECK(results[0].ok);
  CHECK_FALSE(results[1].ok);
  CHECK_THAT(results[1].error,
             Catch::Contains("deliberate failure") && Catch::Contains("node 'f'"));
  CHECK(results[2].ok);
  CHECK(st.failed == 1);
  CHECK(shardRows(sweepRows(s), 1, 2).size() == 1);
}

TEST_CASE("sweep: values unique to one row stay out of the shared cache", "[engine][sweep]") {
  GraphSpec g = parseGraph(kGraph, "g.json", testRegistry());
  SweepSpec s;
  s.axes = {parseAxis("c.offset", "0:9:40", false)};
  s.metrics = {parseMetric("frac=s.frac_part")};
  SweepOptions o;
  o.jobs = 2;
  o.cache = std::make_shared<Cache>();
  runSweep(g, testRegistry(), s, sweepRows(s), o);
  // a and b (upstream of c.offset) are shared; c and s change key every row: not cached
  CHECK(o.cache->stats().entries == 2);
  // two axes in a product: nodes depending on one axis only repeat, and stay cached
  s.axes = {parseAxis("a.value", "[1, 2]", false), parseAxis("c.offset", "[0, 1, 2]", false)};
  o.cache = std::make_shared<Cache>();
  SweepStats st = runSweep(g, testRegistry(), s, sweepRows(s), o);
  CHECK(st.graph.nodes.at("a").evaluations == 2);
  CHECK(st.graph.nodes.at("b").evaluations == 2);
  CHECK(o.cache->stats().entries == 4);  // a and b for both values of a.value
}
