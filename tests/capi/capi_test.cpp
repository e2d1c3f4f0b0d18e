// The C API as a C host sees it: vg_describe_json and vg_metric through the shared library,
// errors as status codes with the text on the handle.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "vaultgraph.h"

namespace {
const std::string kSource = VAULTGRAPH_SOURCE_DIR;

std::string takeString(char* s) {
  std::string out = s ? s : "";
  vg_free(s);
  return out;
}
}  // namespace

TEST_CASE("C API: describe lists params with values, outputs with ports", "[capi]") {
  char* error = nullptr;
  vg_graph* g = vg_load((kSource + "/tests/data/cli/two_outputs.json").c_str(), &error);
  REQUIRE(g);
  REQUIRE(vg_set_param(g, "rise.value", "5") == VG_OK);
  char* text = nullptr;
  REQUIRE(vg_describe_json(g, &text) == VG_OK);
  const nlohmann::json d = nlohmann::json::parse(takeString(text));
  bool sawRise = false;
  for (const nlohmann::json& p : d["params"])
    if (p["address"] == "rise.value") {
      sawRise = true;
      CHECK(p["value"] == 5.0);
      CHECK(p["value_node"] == true);
    }
  CHECK(sawRise);
  CHECK(d["params"].size() == 12);  // Number: value, min, max, step; Math: op, b; two of each
  CHECK(d["outputs"].size() == 2);
  CHECK(vg_describe_json(g, nullptr) == VG_USAGE);
  vg_graph_free(g);
}

TEST_CASE("C API: metric, and a misspelt metric is an error naming it", "[capi]") {
  char* error = nullptr;
  vg_graph* g = vg_load((kSource + "/graphs/dome.json").c_str(), &error);
  REQUIRE(g);
  double rise = 0, doubled = 0;
  REQUIRE(vg_set_param(g, "ld.thickness", "0") == VG_OK);  // a plan pressure: fixed loads
  REQUIRE(vg_set_param(g, "ld.plan_pressure", "1") == VG_OK);
  REQUIRE(vg_metric(g, "vault", "rise", &rise) == VG_OK);
  REQUIRE(vg_set_param(g, "ld.plan_pressure", "2") == VG_OK);
  REQUIRE(vg_metric(g, "hs.network", "rise", &doubled) == VG_OK);
  CHECK(doubled == Approx(2 * rise).epsilon(1e-12));  // heights are linear in the loads (Eq. 2)
  CHECK(vg_metric(g, "vault", "rse", &rise) == VG_INVALID);
  CHECK_THAT(std::string(vg_last_error(g)), Catch::Contains("did you mean 'rise'"));
  CHECK(vg_metric(g, "vautl", "rise", &rise) == VG_INVALID);
  vg_graph_free(g);
}
