// The JSON-lines session protocol end to end through the real binary: each request gets one
// reply with its id and "ok"; a bad request gets an error reply and the session goes on.
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "process.hpp"

using namespace vaultgraph::test;
using nlohmann::json;

namespace {
json ask(SessionProcess& s, const json& request) {
  return json::parse(s.request(request.dump()));
}
}  // namespace

TEST_CASE("session: get, set, stats, errors and reload over stdin/stdout", "[cli][session]") {
  const std::string dir = makeTempDir();
  const std::string graph = dir + "/g.json";
  const std::string original =
      readFile(std::string(VAULTGRAPH_SOURCE_DIR) + "/tests/data/cli/two_outputs.json");
  writeFile(graph, original);
  SessionProcess s(graph);

  json r = ask(s, {{"id", 1}, {"op", "get"}, {"output", "ratio"}});
  CHECK(r == json{{"id", 1}, {"ok", true}, {"type", "Number"}, {"value", 0.25}});

  r = ask(s, {{"id", 2}, {"op", "set"}, {"param", "span.value"}, {"value", 6}});
  CHECK(r == json{{"id", 2}, {"ok", true}});
  r = ask(s, {{"id", 3}, {"op", "get"}, {"output", "ratio"}});
  CHECK(r["value"] == 0.5);
  r = ask(s, {{"id", "four"}, {"op", "get"}, {"output", "span.value"}});  // node.port works too
  CHECK(r["id"] == "four");
  CHECK(r["value"] == 6.0);

  r = ask(s, {{"id", 5}, {"op", "stats"}});
  CHECK(r["ok"] == true);
  CHECK(r["value"]["nodes"]["ratio"]["evaluations"] == 2);
  CHECK(r["value"]["nodes"]["rise"]["evaluations"] == 1);
  CHECK(r["value"]["nodes"]["area"]["evaluations"] == 0);

  // Bad requests: each gets an error reply; the session goes on.
  CHECK(json::parse(s.request("{not json"))["ok"] == false);
  r = ask(s, {{"id", 6}, {"op", "gte"}});
  CHECK(r["ok"] == false);
  CHECK_THAT(r["error"][0]["message"].get<std::string>(), Catch::Contains("did you mean 'get'"));
  r = ask(s, {{"id", 7}, {"op", "get"}, {"output", "ratoi"}});
  CHECK(r["ok"] == false);
  CHECK_THAT(r["error"][0]["message"].get<std::string>(), Catch::Contains("did you mean 'ratio'"));
  r = ask(s, {{"id", 8}, {"op", "set"}, {"param", "span.value"}, {"value", "x"}});
  CHECK(r["ok"] == false);
  CHECK(r["error"][0]["node"] == "span");
  r = ask(s, {{"id", 9}, {"op", "set"}, {"param", "span.value"}, {"value", 0}});
  CHECK(r["ok"] == true);
  r = ask(s, {{"id", 10}, {"op", "get"}, {"output", "ratio"}});
  CHECK(r["ok"] == false);
  CHECK(r["error"][0]["node"] == "ratio");
  CHECK(r["error"][0]["line"] == 6);
  CHECK_THAT(r["error"][0]["message"].get<std::string>(), Catch::Contains("division by zero"));

  // Reload re-reads the file and keeps the caches of unchanged nodes.
  std::string edited = original;
  edited.replace(edited.find("\"value\": 3.0"), 12, "\"value\": 4.0");
  writeFile(graph, edited);
  r = ask(s, {{"id", 11}, {"op", "reload"}});
  CHECK(r["ok"] == true);
  r = ask(s, {{"id", 12}, {"op", "get"}, {"output", "ratio"}});
  CHECK(r["value"] == Approx(4.0 / 12.0));
  r = ask(s, {{"id", 13}, {"op", "stats"}});
  CHECK(r["value"]["nodes"]["span"]["evaluations"] == 3);  // 12, 6, 0: the reload's 12 is a hit
  CHECK(r["value"]["nodes"]["span"]["cache_hits"].get<int>() >= 1);
  writeFile(graph, "{ broken");
  r = ask(s, {{"id", 14}, {"op", "reload"}});
  CHECK(r["ok"] == false);
  CHECK(r["error"][0]["line"] == 1);
  r = ask(s, {{"id", 15}, {"op", "get"}, {"output", "ratio"}});  // still the last good graph
  CHECK(r["value"] == Approx(4.0 / 12.0));

  r = ask(s, {{"id", 16}, {"op", "quit"}});
  CHECK(r == json{{"id", 16}, {"ok", true}});
  CHECK(s.finish() == 0);
  std::filesystem::remove_all(dir);
}

TEST_CASE("session: an invalid graph ends the session with exit 1", "[cli][session]") {
  ProcessResult r =
      runCli({"session", std::string(VAULTGRAPH_SOURCE_DIR) + "/tests/data/cli/invalid.json"});
  CHECK(r.exitCode == 1);
  CHECK_THAT(r.err, Catch::Contains("unknown node type 'Numbr'"));
}

TEST_CASE(
    "session: graphs/span_vault.json, one Number linked into params: a change re-runs "
    "its cone, setting it back is all cache hits, an unchanged link stops the cascade",
    "[cli][session][links]") {
  SessionProcess s(kRoot + "/graphs/span_vault.json");
  auto evaluations = [&](const std::string& node) {
    return ask(s, {{"op", "stats"}})["value"]["nodes"][node]["evaluations"].get<int>();
  };
  auto hits = [&](const std::string& node) {
    return ask(s, {{"op", "stats"}})["value"]["nodes"][node]["cache_hits"].get<int>();
  };
  const std::vector<std::string> all = {"span", "rise", "thickness", "cells", "domain", "pts",
                                        "w",    "rt",   "dual",      "fd",    "loads",  "hs"};
  auto getAll = [&] {
    for (const char* out : {"vault", "rise", "thickness", "cells"})
      REQUIRE(ask(s, {{"op", "get"}, {"output", out}})["ok"] == true);
  };
  getAll();
  CHECK(ask(s, {{"op", "get"}, {"output", "rise"}})["value"] == Approx(0.4));
  CHECK(ask(s, {{"op", "get"}, {"output", "thickness"}})["value"] == Approx(0.05));
  json vault = ask(s, {{"op", "get"}, {"output", "vault"}})["value"];
  CHECK(vault["vertices"].size() == 17u * 17u);  // cells = 8 * 2 + 1 columns and rows
  for (const std::string& n : all)
    CHECK(evaluations(n) == 1);

  REQUIRE(ask(s, {{"op", "set"}, {"param", "span.value"}, {"value", 3.0}})["ok"] == true);
  getAll();
  CHECK(ask(s, {{"op", "get"}, {"output", "rise"}})["value"] == Approx(0.6));
  CHECK(ask(s, {{"op", "get"}, {"output", "vault"}})["value"]["vertices"].size() == 25u * 25u);
  for (const std::string& n : all)
    CHECK(evaluations(n) == 2);  // every node is below span: the whole graph is its cone

  REQUIRE(ask(s, {{"op", "set"}, {"param", "span.value"}, {"value", 2.0}})["ok"] == true);
  getAll();
  for (const std::string& n : all) {
    INFO(n);
    CHECK(evaluations(n) == 2);  // set back: all cache hits
    CHECK(hits(n) >= 1);
  }

  // an equivalent formula: cells re-runs, its value (17) is unchanged, so the lattice and
  // everything below it stay cached (early cut-off through a link)
  const int ptsBefore = evaluations("pts");
  REQUIRE(ask(s, {{"op", "set"},
                  {"param", "cells.expression"},
                  {"value", "min(rint(8*span), 24) + 1 + 0*span"}})["ok"] == true);
  getAll();
  CHECK(evaluations("cells") == 3);
  CHECK(evaluations("pts") == ptsBefore);

  json bad = ask(s, {{"op", "set"}, {"param", "pts.nx"}, {"value", 5}});
  CHECK(bad["ok"] == false);
  CHECK_THAT(bad["error"][0]["message"].get<std::string>(),
             Catch::Contains("driven by the link 'cells.value'"));
  bad = ask(s, {{"op", "set"}, {"param", "span.value"}, {"value", 7.0}});
  CHECK(bad["ok"] == false);
  CHECK_THAT(bad["error"][0]["message"].get<std::string>(),
             Catch::Contains("outside [min, max] = [1.0, 6.0]"));
}

TEST_CASE("session: describe lists every settable param, outputs and metric", "[cli][session]") {
  SessionProcess s(std::string(VAULTGRAPH_SOURCE_DIR) + "/tests/data/cli/two_outputs.json");
  json r = ask(s, {{"id", 1}, {"op", "set"}, {"param", "span.value"}, {"value", 6}});
  REQUIRE(r["ok"] == true);
  r = ask(s, {{"id", 2}, {"op", "describe"}});
  REQUIRE(r["ok"] == true);
  const json& params = r["value"]["params"];
  std::map<std::string, json> byAddress;
  for (const json& p : params)
    byAddress[p["address"].get<std::string>()] = p;
  // Number has four params (value and the slider's min, max, step), Math two (op, b): two of
  // each, twelve params, nothing else.
  CHECK(byAddress.size() == 12);
  REQUIRE(byAddress.count("span.value"));
  const json& span = byAddress["span.value"];
  CHECK(span["value"] == 6.0);  // the session's value, not the file's 12
  CHECK(span["kind"] == "number");
  CHECK(span["type"] == "Number");
  CHECK(span["node"] == "span");
  CHECK(span["value_node"] == true);
  CHECK(!span["doc"].get<std::string>().empty());
  const json& op = byAddress["ratio.op"];
  CHECK(op["value"] == "div");
  CHECK(op["value_node"] == false);
  CHECK(std::find(op["choices"].begin(), op["choices"].end(), "mul") != op["choices"].end());
  CHECK(r["value"]["outputs"] ==
        json::parse(R"([{"name":"area","port":"area.value","type":"Number"},
                        {"name":"ratio","port":"ratio.value","type":"Number"}])"));

  r = ask(s, {{"id", 3}, {"op", "outputs"}});
  CHECK(r["value"] == json{"area", "ratio"});
  r = ask(s, {{"id", 4}, {"op", "metric"}, {"output", "ratio"}});
  CHECK(r["ok"] == false);
  CHECK_THAT(r["error"][0]["message"].get<std::string>(), Catch::Contains("\"metric\""));
  r = ask(s, {{"id", 5}, {"op", "descrbe"}});
  CHECK_THAT(r["error"][0]["message"].get<std::string>(),
             Catch::Contains("did you mean 'describe'"));
  CHECK(ask(s, {{"op", "quit"}})["ok"] == true);
  CHECK(s.finish() == 0);
}

TEST_CASE("session: describe marks the params the current mode does not read, after a set too",
          "[cli][session]") {
  SessionProcess s(std::string(VAULTGRAPH_SOURCE_DIR) + "/graphs/dome.json");
  auto inUse = [&](int id) {
    json r = ask(s, {{"id", id}, {"op", "describe"}});
    REQUIRE(r["ok"] == true);
    std::map<std::string, json> byAddress;
    for (const json& p : r["value"]["params"])
      byAddress[p["address"].get<std::string>()] = p;
    return byAddress;
  };
  std::map<std::string, json> p = inUse(1);
  // Loads in mode physical: its terms are read, the other modes' params are not
  CHECK(p["ld.density"]["in_use"] == true);
  CHECK(p["ld.density"]["used_only_with"] == "mode 'physical'");
  CHECK(p["ld.per_vertex"]["in_use"] == false);
  CHECK(p["ld.per_vertex"]["used_only_with"] == "mode 'per_vertex'");
  CHECK(p["ld.per_power_cell_area"]["in_use"] == false);
  CHECK(p["ld.mode"]["in_use"] == true);
  CHECK(p["ld.mode"]["used_only_with"].is_null());
  // PointSet jittered_grid: nx and jitter are read, explicit points and random n are not
  CHECK(p["pts.nx"]["in_use"] == true);
  CHECK(p["pts.jitter"]["in_use"] == true);
  CHECK(p["pts.n"]["in_use"] == false);
  // a set of the mode turns them around
  REQUIRE(ask(s, {{"id", 2}, {"op", "set"}, {"param", "ld.mode"}, {"value", "per_vertex"}})["ok"] ==
          true);
  p = inUse(3);
  CHECK(p["ld.density"]["in_use"] == false);
  CHECK(p["ld.per_vertex"]["in_use"] == true);
  CHECK(p["ld.factor"]["in_use"] == true);  // read in every mode
  CHECK(ask(s, {{"op", "quit"}})["ok"] == true);
  CHECK(s.finish() == 0);
}

TEST_CASE("session: metric reads a published metric, heights scale with the load",
          "[cli][session]") {
  SessionProcess s(std::string(VAULTGRAPH_SOURCE_DIR) + "/graphs/dome.json");
  json r = ask(s, {{"id", 1}, {"op", "metric"}, {"output", "vault"}, {"metric", "rise"}});
  REQUIRE(r["ok"] == true);
  const double rise = r["value"].get<double>();
  CHECK(rise > 0);
  // Eq. 2 is linear in fixed loads: twice the plan pressure, twice the heights (an exact
  // identity)
  REQUIRE(ask(s, {{"op", "set"}, {"param", "ld.thickness"}, {"value", 0.0}})["ok"] == true);
  REQUIRE(ask(s, {{"op", "set"}, {"param", "ld.plan_pressure"}, {"value", 1.0}})["ok"] == true);
  r = ask(s, {{"id", 1}, {"op", "metric"}, {"output", "vault"}, {"metric", "rise"}});
  const double pressed = r["value"].get<double>();
  CHECK(pressed != rise);
  r = ask(s, {{"id", 2}, {"op", "set"}, {"param", "ld.plan_pressure"}, {"value", 2.0}});
  REQUIRE(r["ok"] == true);
  r = ask(s, {{"id", 3}, {"op", "metric"}, {"output", "hs.network"}, {"metric", "rise"}});
  CHECK(r["value"].get<double>() == Approx(2 * pressed).epsilon(1e-12));
  r = ask(s, {{"id", 4}, {"op", "metric"}, {"output", "vault"}, {"metric", "hidden"}});
  CHECK(r["value"].is_number_integer());  // a count is an integer, as in Python
  r = ask(s, {{"id", 5}, {"op", "metric"}, {"output", "vault"}, {"metric", "rse"}});
  CHECK(r["ok"] == false);
  CHECK_THAT(r["error"][0]["message"].get<std::string>(), Catch::Contains("did you mean 'rise'"));
  CHECK(ask(s, {{"op", "quit"}})["ok"] == true);
  CHECK(s.finish() == 0);
}

TEST_CASE("session: a graph with sub-graphs: describe lists their inputs, set and metric use them",
          "[cli][session][subgraph]") {
  SessionProcess s(std::string(VAULTGRAPH_SOURCE_DIR) + "/graphs/two_vaults.json");
  json r = ask(s, {{"id", 1}, {"op", "describe"}});
  REQUIRE(r["ok"] == true);
  json columns;
  for (const json& input : r["value"]["inputs"])
    if (input["address"] == "light.columns") columns = input;
  REQUIRE(columns.is_object());
  CHECK(columns["of"] == "light/pts.nx");
  CHECK(columns["value"] == 13);  // the instance's value, not the sub-graph's 9
  CHECK(columns["kind"] == "integer");
  CHECK(columns["min"] == 2);

  r = ask(s, {{"id", 2}, {"op", "metric"}, {"output", "light"}, {"metric", "rise"}});
  const double light = r["value"].get<double>();
  r = ask(s, {{"id", 3}, {"op", "metric"}, {"output", "heavy.vault"}, {"metric", "rise"}});
  CHECK(r["value"].get<double>() > 1.5 * light);  // twice the thickness: more than 1.5x the rise
  r = ask(s, {{"id", 4}, {"op", "stats"}});
  // the heavy instance's nodes above HeightSolve have the light one's keys: cache hits
  CHECK(r["value"]["nodes"]["heavy/fd"]["evaluations"] == 0);
  CHECK(r["value"]["nodes"]["heavy/hs"]["evaluations"] == 1);

  r = ask(s, {{"id", 5}, {"op", "set"}, {"param", "heavy.thickness"}, {"value", 0.05}});
  CHECK(r["ok"] == true);
  r = ask(s, {{"id", 6}, {"op", "param"}, {"param", "heavy/ld.thickness"}});
  CHECK(r["value"] == 0.05);
  // the same thickness as the light instance: the same vault
  r = ask(s, {{"op", "metric"}, {"output", "heavy.vault"}, {"metric", "rise"}});
  CHECK(r["value"].get<double>() == light);
  r = ask(s, {{"id", 7}, {"op", "set"}, {"param", "heavy.columns"}, {"value", 1}});
  CHECK(r["ok"] == false);
  CHECK_THAT(r["error"][0]["message"].get<std::string>(),
             Catch::Contains("out of range [2, 5000]"));
  CHECK(ask(s, {{"op", "quit"}})["ok"] == true);
  CHECK(s.finish() == 0);
}
