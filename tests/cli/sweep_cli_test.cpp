// `vaultgraph sweep` and `vaultgraph merge` through the real binary: the same table for any
// number of jobs, after shards are merged, and after an interrupted run is resumed; clear
// errors before any work.
#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "process.hpp"

using namespace vaultgraph::test;
namespace fs = std::filesystem;

namespace {
const std::string kDome = std::string(VAULTGRAPH_SOURCE_DIR) + "/graphs/dome.json";
const std::vector<std::string> kArgs = {"--vary",   "pts.seed=1:3:3",
                                        "--vary",   "ld.thickness=[0.05, 0.08, 0.1]",
                                        "--metric", "rise=hs.network:rise",
                                        "--metric", "fmax=fd.densities:max",
                                        "--metric", "thrust=hs.network:horizontal_thrust"};

std::vector<std::string> sweepArgs(const std::string& out, std::vector<std::string> extra = {}) {
  std::vector<std::string> a = {"sweep", kDome};
  a.insert(a.end(), kArgs.begin(), kArgs.end());
  a.push_back("--out");
  a.push_back(out);
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

/// The table without its last column (seconds, which differ from run to run).
std::string withoutSeconds(const std::string& text) {
  std::istringstream in(text);
  std::string line, out;
  while (std::getline(in, line))
    out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}
}  // namespace

TEST_CASE("sweep: one job and two jobs write the same table", "[cli][sweep]") {
  const std::string dir = makeTempDir();
  REQUIRE(runCli(sweepArgs(dir + "/a.csv", {"--jobs", "1"})).exitCode == 0);
  ProcessResult r = runCli(sweepArgs(dir + "/b.csv", {"--jobs", "2", "--stats"}));
  REQUIRE(r.exitCode == 0);
  const std::string a = readFile(dir + "/a.csv");
  CHECK(withoutSeconds(a) == withoutSeconds(readFile(dir + "/b.csv")));
  CHECK(std::count(a.begin(), a.end(), '\n') == 10);  // header + 9 rows
  CHECK_THAT(a,
             Catch::StartsWith(
                 "index,pts.seed,ld.thickness,rise,fmax,thrust,status,error,seconds\n0,1,0.05,"));
  // the stats prove it: PointSet ran once per seed, HeightSolve once per row
  nlohmann::json stats = nlohmann::json::parse(r.err.substr(r.err.find('{')));
  CHECK(stats["nodes"]["pts"]["evaluations"] == 3);
  CHECK(stats["nodes"]["fd"]["evaluations"] == 3);
  CHECK(stats["nodes"]["hs"]["evaluations"] == 9);
  fs::remove_all(dir);
}

TEST_CASE("sweep: varying only a load param runs the upstream nodes once", "[cli][sweep]") {
  const std::string dir = makeTempDir();
  ProcessResult r =
      runCli({"sweep", kDome, "--vary", "ld.thickness=0.01:0.1:12", "--metric",
              "rise=hs.network:rise", "--out", dir + "/s.jsonl", "--jobs", "2", "--stats"});
  REQUIRE(r.exitCode == 0);
  nlohmann::json stats = nlohmann::json::parse(r.err.substr(r.err.find('{')));
  for (const char* id : {"pts", "w", "rt", "dual", "fd"})
    CHECK(stats["nodes"][id]["evaluations"] == 1);
  CHECK(stats["nodes"]["hs"]["evaluations"] == 12);
  std::istringstream rows(readFile(dir + "/s.jsonl"));
  std::string line;
  int n = 0;
  while (std::getline(rows, line)) {
    nlohmann::json j = nlohmann::json::parse(line);
    CHECK(j["index"] == n);
    CHECK(j["status"] == "ok");
    CHECK(j["metrics"]["rise"].get<double>() > 0);
    ++n;
  }
  CHECK(n == 12);
  fs::remove_all(dir);
}

TEST_CASE("sweep: shards merged equal one process, SLURM variables pick the shard",
          "[cli][sweep]") {
  const std::string dir = makeTempDir();
  REQUIRE(runCli(sweepArgs(dir + "/all.csv")).exitCode == 0);
  for (int k = 1; k <= 4; ++k)
    REQUIRE(runCli(sweepArgs(dir + "/s" + std::to_string(k) + ".csv",
                             {"--shard", std::to_string(k) + "/4"}))
                .exitCode == 0);
  REQUIRE(runCli({"merge", dir + "/s1.csv", dir + "/s2.csv", dir + "/s3.csv", dir + "/s4.csv",
                  "--out", dir + "/merged.csv"})
              .exitCode == 0);
  CHECK(withoutSeconds(readFile(dir + "/all.csv")) ==
        withoutSeconds(readFile(dir + "/merged.csv")));
  // 9 rows over 4 shards: rows 1 and 5 are shard 2
  const std::string s2 = readFile(dir + "/s2.csv");
  CHECK(std::count(s2.begin(), s2.end(), '\n') == 3);
  CHECK(s2.find("\n1,") != std::string::npos);
  CHECK(s2.find("\n5,") != std::string::npos);
  setenv("SLURM_ARRAY_TASK_ID", "1", 1);
  setenv("SLURM_ARRAY_TASK_COUNT", "4", 1);
  REQUIRE(runCli(sweepArgs(dir + "/slurm.csv")).exitCode == 0);
  unsetenv("SLURM_ARRAY_TASK_ID");
  unsetenv("SLURM_ARRAY_TASK_COUNT");
  CHECK(withoutSeconds(readFile(dir + "/slurm.csv")) == withoutSeconds(s2));
  fs::remove_all(dir);
}

TEST_CASE("sweep: an interrupted run resumed equals an uninterrupted one", "[cli][sweep]") {
  const std::string dir = makeTempDir();
  REQUIRE(runCli(sweepArgs(dir + "/full.csv")).exitCode == 0);
  const std::string full = readFile(dir + "/full.csv");
  // What an interrupted run leaves: the header, the first rows, half a line.
  std::size_t cut = 0;
  for (int lines = 0; lines < 5; ++lines)
    cut = full.find('\n', cut) + 1;
  writeFile(dir + "/part.csv", full.substr(0, cut) + "4,2,1,0.3");
  ProcessResult r = runCli(sweepArgs(dir + "/part.csv", {"--resume", "--stats"}));
  REQUIRE(r.exitCode == 0);
  CHECK_THAT(r.err, Catch::Contains("sweep: 5 rows"));  // 4 were done; 5 left
  CHECK(withoutSeconds(readFile(dir + "/part.csv")) == withoutSeconds(full));
  // resuming a complete file does nothing
  r = runCli(sweepArgs(dir + "/part.csv", {"--resume"}));
  CHECK_THAT(r.err, Catch::Contains("sweep: 0 rows"));
  fs::remove_all(dir);
}

TEST_CASE("sweep: bad SPEC, unknown param and unknown metric fail before any work",
          "[cli][sweep]") {
  const std::string dir = makeTempDir();
  const std::string out = dir + "/never.csv";
  struct Case {
    std::vector<std::string> args;
    const char* message;
  };
  const Case cases[] = {
      {{"--vary", "pts.seed=1:3", "--metric", "r=hs.network:rise"}, "a range a:b needs a count"},
      {{"--vary", "pts.sed=1:3:3", "--metric", "r=hs.network:rise"},
       "has no param 'sed' (did you mean 'seed'?)"},
      {{"--vary", "pts.nx=[1]", "--metric", "r=hs.network:rise"}, "out of range"},
      {{"--vary", "pts.seed=1:3:3", "--metric", "r=hs.network:rize"},
       "publishes no metric 'rize' on 'network' (did you mean 'rise'?)"},
      {{"--vary", "pts.seed=1:3:3", "--metric", "r=hs.network"}, "name one of its metrics"},
      {{"--vary", "pts.seed=1:3:3", "--metric", "r=hs.netwrk:rise"}, "has no output 'netwrk'"},
      {{"--vary", "pts.seed=1:3:3"}, "no --metric given"},
      {{"--vary", "pts.seed=1:3:3", "--metric", "r=hs.network:rise", "--shard", "5/4"},
       "--shard 5/4"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {"sweep", kDome, "--out", out};
    args.insert(args.end(), c.args.begin(), c.args.end());
    ProcessResult r = runCli(args);
    INFO(r.err);
    CHECK(r.exitCode == 1);
    CHECK_THAT(r.err, Catch::Contains(c.message));
    CHECK_FALSE(fs::exists(out));
  }
  ProcessResult r =
      runCli({"sweep", kDome, "--out", dir + "/x.txt", "--metric", "r=hs.network:rise"});
  CHECK(r.exitCode == 1);
  CHECK_THAT(r.err, Catch::Contains("use a .csv or .jsonl file"));
  fs::remove_all(dir);
}

TEST_CASE("sweep: a graph file's sweep block runs as declared", "[cli][sweep]") {
  const std::string dir = makeTempDir();
  ProcessResult r =
      runCli({"sweep", std::string(VAULTGRAPH_SOURCE_DIR) + "/graphs/sweep_loads.json", "--out",
              dir + "/s.csv"});
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  const std::string t = readFile(dir + "/s.csv");
  CHECK_THAT(t, Catch::StartsWith("index,ld.thickness,pts.nx,fmean,rise,status,error,seconds\n"));
  CHECK(std::count(t.begin(), t.end(), '\n') == 7);
  fs::remove_all(dir);
}
