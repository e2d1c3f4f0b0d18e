// Hardening of the command line through the real binary: byte sizes out of range are usage
// errors, a mistyped subcommand gets a suggestion, a session survives a line that is not
// UTF-8, merge rejects what is not a sweep table, and one failure is printed once.
#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "process.hpp"

using namespace vaultgraph::test;
using nlohmann::json;
namespace fs = std::filesystem;

TEST_CASE("cli --cache-budget: out-of-range sizes are usage errors", "[cli][hardening]") {
  for (const char* size :
       {"1e30", "inf", "nan", "99999999999999999999G", "-1", "1e400", "12Q", "abc", "5e9G"}) {
    INFO(size);
    ProcessResult r = runCli({"run", kExample, "--cache-budget", size});
    CHECK(r.exitCode == 2);
    CHECK_THAT(r.err, Catch::Contains("--cache-budget") &&
                          Catch::Contains("expected bytes like 512M or 2G") &&
                          Catch::Contains("Run with --help"));
    CHECK(r.out.empty());
    r = runCli({"sweep", kExample, "--vary", "span.value=1:2:2", "--metric", "r=ratio.value",
                "--out", "unused.csv", "--cache-budget", size});
    CHECK(r.exitCode == 2);
  }
  ProcessResult ok = runCli({"run", kExample, "--cache-budget", "512M"});
  CHECK(ok.exitCode == 0);
  CHECK(runCli({"run", kExample, "--cache-budget", "4096"}).exitCode == 0);
}

TEST_CASE("cli: a mistyped subcommand suggests the right one", "[cli][hardening]") {
  ProcessResult r = runCli({"runn", "x"});
  CHECK(r.exitCode == 2);
  CHECK_THAT(r.err, Catch::Contains("unknown subcommand 'runn' (did you mean 'run'?)"));
  r = runCli({"--threads", "2", "valdate", kExample});
  CHECK(r.exitCode == 2);
  CHECK_THAT(r.err, Catch::Contains("unknown subcommand 'valdate' (did you mean 'validate'?)"));
}

TEST_CASE("session: a request that is not UTF-8 gets an error reply, the session goes on",
          "[cli][session][hardening]") {
  SessionProcess s(kTwo);
  json r = json::parse(s.request("{\"id\": 1, \"op\": \"get\", \"output\": \"rat\xff\xfeio\"}"));
  CHECK(r["ok"] == false);
  CHECK(r["id"].is_null());  // the line did not parse, so its id is unknown
  CHECK_THAT(r["error"][0]["text"].get<std::string>(),
             Catch::Contains("<request>:1:38: error: JSON syntax error: invalid UTF-8 byte "
                             "0xff in string"));
  r = json::parse(s.request(R"({"id": 2, "op": "get", "output": "ratio"})"));
  CHECK(r == json{{"id", 2}, {"ok", true}, {"type", "Number"}, {"value", 0.25}});
  CHECK(s.finish() == 0);
}

TEST_CASE("merge: files that are not sweep tables are rejected, located", "[cli][hardening]") {
  const std::string dir = makeTempDir();
  const std::string good = dir + "/good.csv";
  writeFile(good, "index,span.value,r,status,error,seconds\n0,1,3,ok,,0.000001\n");
  struct Case {
    const char* name;
    const char* text;
    const char* error;
  };
  const Case cases[] = {
      {"garbage.csv", "hello world\n", "garbage.csv:1:1: error: not a sweep table"},
      {"empty.csv", "", "empty.csv: error: empty: not a sweep table"},
      {"rows.csv", "index,span.value,r,status,error,seconds\nx,1,2,ok,,0\n",
       "rows.csv:2:1: error: a row must start with its index"},
      {"cells.csv", "index,span.value,r,status,error,seconds\n1,2,ok,,0\n",
       "cells.csv:2:1: error: a row of 5 cells under a header of 6"},
      {"status.csv", "index,span.value,r,status,error,seconds\n1,2,3,maybe,,0\n",
       "status.csv:2:1: error: status must be ok or error, found 'maybe'"},
      {"cut.csv", "index,span.value,r,status,error,seconds\n1,2,3,ok,,0",
       "cut.csv:2:1: error: the last line is truncated"},
      {"bad.jsonl", "{\"index\": 0, \"status\": \"ok\"}\nnot json\n",
       "bad.jsonl:2:1: error: not a sweep table: a line is not JSON"},
      {"noindex.jsonl", "{\"status\": \"ok\"}\n",
       "noindex.jsonl:1:1: error: not a sweep table: a row needs an integer \"index\""},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    const std::string path = dir + "/" + c.name;
    writeFile(path, c.text);
    const bool csv = fs::path(path).extension() == ".csv";
    const std::string out = dir + (csv ? "/merged.csv" : "/merged.jsonl");
    ProcessResult r = runCli({"merge", csv ? good : path, path, "--out", out});
    CHECK(r.exitCode == 1);
    CHECK_THAT(r.err, Catch::Contains(c.error));
    CHECK_FALSE(fs::exists(out));
  }
  // a real table still merges
  ProcessResult r = runCli({"merge", good, "--out", dir + "/merged.csv"});
  CHECK(r.exitCode == 0);
  CHECK(readFile(dir + "/merged.csv") == readFile(good));
  fs::remove_all(dir);
}

TEST_CASE("cli run: a failure is printed once, naming every output it failed", "[cli][hardening]") {
  const std::string dir = makeTempDir();
  const std::string graph = dir + "/g.json";
  writeFile(graph, R"({"vaultgraph": 1, "nodes": {
    "zero": {"type": "Number", "params": {"value": 0}},
    "one": {"type": "Number", "params": {"value": 1}},
    "q": {"type": "Math", "params": {"op": "div"}, "inputs": {"a": "one.value", "b": "zero.value"}},
    "twice": {"type": "Math", "params": {"op": "mul", "b": 2}, "inputs": {"a": "q.value"}},
    "fine": {"type": "Math", "params": {"op": "add", "b": 2}, "inputs": {"a": "one.value"}}},
  "outputs": {"a": "q.value", "b": "twice.value", "c": "fine.value"}})");
  ProcessResult r = runCli({"run", graph});
  CHECK(r.exitCode == 3);
  CHECK_THAT(r.err, Catch::Contains("g.json:4:10: error: Math failed: division by zero (while "
                                    "evaluating 'a', 'b') [node 'q' at /nodes/q]"));
  std::size_t lines = 0;
  for (char ch : r.err)
    lines += ch == '\n';
  CHECK(lines == 1);
  fs::remove_all(dir);
}

TEST_CASE("sweep: count metrics are written as integers", "[cli][sweep][hardening]") {
  const std::string dir = makeTempDir();
  const std::string out = dir + "/t.csv";
  ProcessResult r =
      runCli({"sweep", kRoot + "/graphs/dome.json", "--vary", "ld.thickness=[0.05, 0.1]",
              "--metric", "hidden=rt.triangulation:hidden", "--metric",
              "faces=rt.triangulation:faces", "--metric", "rise=hs.network:rise", "--out", out});
  REQUIRE(r.exitCode == 0);
  const std::string text = readFile(out);
  const std::string header = "index,ld.thickness,hidden,faces,rise,status,error,seconds\n";
  REQUIRE(text.rfind(header, 0) == 0);
  const std::string row =
      text.substr(header.size(), text.find('\n', header.size()) - header.size());
  std::vector<std::string> cells;
  std::size_t start = 0;
  for (std::size_t comma; (comma = row.find(',', start)) != std::string::npos; start = comma + 1)
    cells.push_back(row.substr(start, comma - start));
  REQUIRE(cells.size() == 7);
  CHECK(cells[2] == "0");  // hidden: a count
  CHECK(cells[3].find_first_not_of("0123456789") == std::string::npos);
  CHECK(std::stoi(cells[3]) > 100);
  CHECK(cells[4].find('.') != std::string::npos);  // rise: a length
  fs::remove_all(dir);
}
