// The vaultgraph binary end to end: exit codes, atomic and deterministic output files,
// --set, --stats, validate, nodes, and the generated docs/nodes.md being current.
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "process.hpp"

using namespace vaultgraph::test;
namespace fs = std::filesystem;

TEST_CASE("cli run: prints every output as one JSON object", "[cli]") {
  ProcessResult r = runCli({"run", kExample});
  REQUIRE(r.exitCode == 0);
  CHECK(nlohmann::json::parse(r.out) == nlohmann::json{{"rise_to_span", 0.25}});
  CHECK(r.err.empty());
}

TEST_CASE("cli run --out: writes NAME.json, the same bytes every run", "[cli]") {
  const std::string a = makeTempDir(), b = makeTempDir();
  REQUIRE(runCli({"run", kTwo, "--out", a}).exitCode == 0);
  REQUIRE(runCli({"run", kTwo, "--out", b + "/nested"}).exitCode == 0);
  CHECK(nlohmann::json::parse(readFile(a + "/ratio.json")) == 0.25);
  CHECK(nlohmann::json::parse(readFile(a + "/area.json")) == 9.0);
  for (const char* f : {"ratio.json", "area.json"})
    CHECK(readFile(a + "/" + f) == readFile(b + "/nested/" + f));
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(a)) {
    (void)e;
    ++files;
  }
  CHECK(files == 2);  // no temporaries left behind
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST_CASE("cli run --out: an occupied target writes nothing and keeps the old files", "[cli]") {
  const std::string dir = makeTempDir();
  REQUIRE(runCli({"run", kTwo, "--out", dir}).exitCode == 0);  // area.json = 9
  fs::remove(dir + "/ratio.json");
  fs::create_directory(dir + "/ratio.json");  // renamed after area.json, and it cannot be
  ProcessResult r = runCli({"run", kTwo, "--out", dir, "--set", "rise.value=2"});
  CHECK(r.exitCode == 1);
  CHECK_THAT(r.err, Catch::Contains(dir + "/ratio.json: cannot write file: a directory is in "
                                          "the way"));
  CHECK(nlohmann::json::parse(readFile(dir + "/area.json")) == 9.0);  // not 4: all or nothing
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  CHECK(names == std::vector<std::string>{"area.json", "ratio.json"});  // no temporaries
  fs::remove_all(dir);
}

TEST_CASE("cli run --threads 1: the same bytes as all cores on the multigrid path", "[cli]") {
  // 205 x 205 points with the multigrid selected (`auto` picks it above 250,000 free
  // vertices): HeightSolve runs the parallel multigrid
  const std::string a = makeTempDir(), b = makeTempDir();
  const std::string dome = kRoot + "/graphs/dome.json";
  REQUIRE(runCli({"--threads", "1", "run", dome, "--set", "pts.nx=205", "--set", "pts.ny=205",
                  "--set", "hs.solver=multigrid", "--out", a, "--stats"})
              .exitCode == 0);
  ProcessResult all = runCli({"run", dome, "--set", "pts.nx=205", "--set", "pts.ny=205", "--set",
                              "hs.solver=multigrid", "--out", b, "--stats"});
  REQUIRE(all.exitCode == 0);
  CHECK(nlohmann::json::parse(all.err)["nodes"]["hs"]["notes"]["solver"] == "multigrid");
  CHECK(readFile(a + "/vault.json") == readFile(b + "/vault.json"));
  CHECK(readFile(a + "/vault.json").size() > 1000000);
  CHECK(runCli({"--threads", "0", "run", dome}).exitCode == 2);  // usage error
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST_CASE("cli run: --set overrides a param, bad --set is exit 1 naming the node", "[cli]") {
  ProcessResult r = runCli({"run", kExample, "--set", "span.value=6", "--set", "ratio.op=mul"});
  REQUIRE(r.exitCode == 0);
  CHECK(nlohmann::json::parse(r.out)["rise_to_span"] == 18.0);
  r = runCli({"run", kExample, "--set", "span.value=abc"});
  CHECK(r.exitCode == 1);
  CHECK_THAT(r.err,
             Catch::Contains("--set span.value=abc: error: param 'value' expects a number") &&
                 Catch::Contains("[node 'span'"));
  r = runCli({"run", kExample, "--set", "spam.value=1"});
  CHECK(r.exitCode == 1);
  CHECK_THAT(r.err, Catch::Contains("did you mean 'span'"));
}

TEST_CASE(
    "cli run: a bad --set into a sub-graph instance names the assignment and the file "
    "that declares the param, without borrowing that file's line:col",
    "[cli]") {
  const ProcessResult r =
      runCli({"run", VAULTGRAPH_SOURCE_DIR "/graphs/vault_family.json", "--set", "small.span=0.1"});
  CHECK(r.exitCode == 1);
  CHECK_THAT(r.err,
             Catch::Contains("--set small.span=0.1: error: param 'value' = 0.1 is outside") &&
                 Catch::Contains("(declared at ") && Catch::Contains("lib/masonry_vault.json:") &&
                 !Catch::Contains("--set small.span=0.1:1"));
}

TEST_CASE("cli run: a failing node is exit 3 and leaves no output file", "[cli]") {
  const std::string dir = makeTempDir();
  const std::string out = dir + "/out";
  ProcessResult r = runCli({"run", kTwo, "--out", out, "--set", "span.value=0"});
  CHECK(r.exitCode == 3);
  CHECK_THAT(r.err,
             Catch::Contains("two_outputs.json:6:14: error: Math failed: division by zero") &&
                 Catch::Contains("[node 'ratio' at /nodes/ratio]"));
  CHECK_FALSE(fs::exists(out + "/ratio.json"));
  CHECK_FALSE(fs::exists(out + "/area.json"));
  r = runCli({"run", kTwo, "--out", out, "--set", "span.value=0", "--keep-going"});
  CHECK(r.exitCode == 3);
  CHECK_FALSE(fs::exists(out + "/ratio.json"));
  CHECK(nlohmann::json::parse(readFile(out + "/area.json")) == 9.0);
  fs::remove_all(dir);
}

TEST_CASE("cli run: an invalid graph is exit 1 with every diagnostic, and writes nothing",
          "[cli]") {
  const std::string dir = makeTempDir();
  ProcessResult r = runCli({"run", kRoot + "/tests/data/cli/invalid.json", "--out", dir + "/out"});
  CHECK(r.exitCode == 1);
  CHECK_THAT(r.err, Catch::Contains("invalid.json:4:22: error: unknown node type 'Numbr' (did you "
                                    "mean 'Number'?) [node 'span' at /nodes/span/type]"));
  CHECK_THAT(r.err, Catch::Contains("invalid.json:6:48: error: param 'op' = 'dvi'"));
  CHECK_FALSE(fs::exists(dir + "/out"));
  r = runCli({"run", dir + "/does-not-exist.json"});
  CHECK(r.exitCode == 1);
  CHECK_THAT(r.err, Catch::Contains("cannot read the graph file"));
  fs::remove_all(dir);
}

TEST_CASE("cli: usage errors are exit 2", "[cli]") {
  CHECK(runCli({}).exitCode == 2);
  CHECK(runCli({"run"}).exitCode == 2);
  CHECK(runCli({"frobnicate"}).exitCode == 2);
  CHECK(runCli({"run", kExample, "--no-such-flag"}).exitCode == 2);
  CHECK(runCli({"--help"}).exitCode == 0);
}

TEST_CASE("cli run --stats: per-node statistics as JSON on stderr", "[cli]") {
  ProcessResult r = runCli({"run", kExample, "--stats"});
  REQUIRE(r.exitCode == 0);
  nlohmann::json stats = nlohmann::json::parse(r.err);
  for (const char* id : {"span", "rise", "ratio"}) {
    CHECK(stats["nodes"][id]["evaluations"] == 1);
    CHECK(stats["nodes"][id]["cache_hits"] == 0);
    CHECK(stats["nodes"][id]["seconds"].is_number());
  }
}

TEST_CASE("cli validate: exit 0 when valid, 1 with diagnostics when not", "[cli]") {
  ProcessResult r = runCli({"validate", kExample, kTwo});
  CHECK(r.exitCode == 0);
  CHECK_THAT(r.out, Catch::Contains("arithmetic.json: ok"));
  r = runCli({"validate", kExample, kRoot + "/tests/data/cli/invalid.json"});
  CHECK(r.exitCode == 1);
  CHECK_THAT(r.err, Catch::Contains("unknown node type 'Numbr'"));
}

TEST_CASE("cli nodes: the reference from the descriptors", "[cli]") {
  ProcessResult r = runCli({"nodes", "--json"});
  REQUIRE(r.exitCode == 0);
  nlohmann::json all = nlohmann::json::parse(r.out);
  std::vector<std::string> names;
  for (const auto& t : all)
    names.push_back(t["name"]);
  CHECK(std::find(names.begin(), names.end(), "Math") != names.end());
  r = runCli({"nodes", "Math", "--json"});
  CHECK(nlohmann::json::parse(r.out)["params"][0]["choices"].size() == 10);
  r = runCli({"nodes", "Mth"});
  CHECK(r.exitCode == 1);
  CHECK_THAT(r.err, Catch::Contains("did you mean 'Math'"));
}

TEST_CASE("docs/nodes.md is the current output of `vaultgraph nodes --markdown`", "[cli][docs]") {
  ProcessResult r = runCli({"nodes", "--markdown"});
  REQUIRE(r.exitCode == 0);
  INFO("regenerate with: make docs");
  CHECK(r.out == readFile(kRoot + "/docs/nodes.md"));
}

namespace {
std::vector<std::string> filesIn(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}
using Names = std::vector<std::string>;
}  // namespace

TEST_CASE("cli run --out: the default set is JSON plus binary PLY for meshes", "[cli]") {
  const std::string dir = makeTempDir();
  REQUIRE(runCli({"run", kRoot + "/graphs/dome.json", "--out", dir}).exitCode == 0);
  CHECK(filesIn(dir) ==
        Names{"forces.json", "triangulation.json", "triangulation.ply", "vault.json", "vault.ply"});
  CHECK(readFile(dir + "/vault.ply").rfind("ply\nformat binary_little_endian 1.0\n", 0) == 0);
  fs::remove_all(dir);
}

TEST_CASE("cli run --format: chooses the files, all, unknown names are usage errors", "[cli]") {
  const std::string dome = kRoot + "/graphs/dome.json";
  const std::string all = makeTempDir(), obj = makeTempDir();
  ProcessResult r = runCli({"run", dome, "--out", all, "--format", "all"});
  REQUIRE(r.exitCode == 0);
  CHECK(r.err.empty());
  CHECK(filesIn(all) == Names{"forces.json", "triangulation.json", "triangulation.obj",
                              "triangulation.ply", "triangulation.svg", "vault.compas.json",
                              "vault.glb", "vault.json", "vault.obj", "vault.ply", "vault.svg"});
  r = runCli({"run", dome, "--out", obj, "--format", "obj,svg"});
  REQUIRE(r.exitCode == 0);
  CHECK(filesIn(obj) == Names{"triangulation.obj", "triangulation.svg", "vault.obj", "vault.svg"});
  CHECK(readFile(obj + "/vault.obj") == readFile(all + "/vault.obj"));  // the same bytes
  r = runCli({"run", dome, "--out", obj, "--format", "compas,json"});
  CHECK(r.exitCode == 0);
  r = runCli({"run", kTwo, "--out", obj, "--format", "svg,json"});
  CHECK(r.exitCode == 0);
  CHECK_THAT(r.err, Catch::Contains("note: --format svg: no output has that format"));
  for (const char* bad : {"plyy", "json,,ply", "json,json", ""}) {
    r = runCli({"run", dome, "--out", obj, "--format", bad});
    INFO(bad);
    CHECK(r.exitCode == 2);
    CHECK_THAT(r.err, Catch::Contains("error: --format: "));
  }
  CHECK_THAT(
      runCli({"run", dome, "--out", obj, "--format", "plyy"}).err,
      Catch::Contains("unknown format 'plyy' (one of json, obj, ply, svg, compas, glb, or all) "
                      "(did you mean 'ply'?)"));
  fs::remove_all(all);
  fs::remove_all(obj);
}

TEST_CASE("cli run --out: an output's \"formats\" in the graph, and --format over it", "[cli]") {
  const std::string graph = kRoot + "/tests/data/cli/output_formats.json";
  const std::string dir = makeTempDir(), over = makeTempDir();
  ProcessResult r = runCli({"run", graph, "--out", dir});
  REQUIRE(r.exitCode == 0);
  CHECK(filesIn(dir) ==
        Names{"forces.json", "triangulation.json", "triangulation.ply", "vault.json", "vault.obj"});
  CHECK_THAT(r.err, Catch::Contains("note: output 'forces' (a Record) has no svg format"));
  REQUIRE(runCli({"run", graph, "--out", over, "--format", "json"}).exitCode == 0);
  CHECK(filesIn(over) == Names{"forces.json", "triangulation.json", "vault.json"});
  CHECK(readFile(over + "/vault.json") == readFile(dir + "/vault.json"));
  fs::remove_all(dir);
  fs::remove_all(over);
}

TEST_CASE("cli validate: a bad output entry is located and named", "[cli]") {
  ProcessResult r = runCli({"validate", kRoot + "/tests/data/schema/bad_output_formats.json"});
  CHECK(r.exitCode == 1);
  CHECK_THAT(r.err,
             Catch::Contains("bad_output_formats.json:7:50: error: unknown format 'plyy' "
                             "in output 'a' (one of json, obj, ply, svg, compas, glb) (did you "
                             "mean 'ply'?)") &&
                 Catch::Contains("/outputs/a/formats/1"));
  CHECK_THAT(r.err, Catch::Contains("bad_output_formats.json:7:58: error: format 'json' is "
                                    "listed twice in output 'a'"));
  CHECK_THAT(r.err, Catch::Contains("unknown key 'prot' in output 'b' (did you mean 'port'?)"));
  CHECK_THAT(r.err, Catch::Contains("output 'b' has no \"port\""));
}
