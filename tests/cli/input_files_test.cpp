// The files a run reads, end to end through the binary: the graph argument and Path params
// that are directories, FIFOs, devices or missing files, names that are not UTF-8, and
// data files (COMPAS JSON, meshes) crafted to crash, hang or exhaust memory; each one is a
// located error with exit 1 (graph / params) or 3 (a node's file), never a crash or a block.
#include <sys/stat.h>

#include <catch2/catch.hpp>
#include <filesystem>

#include "process.hpp"

using namespace vaultgraph::test;
namespace fs = std::filesystem;

namespace {
const std::string kBad = kRoot + "/tests/data/bad_inputs/";

/// A graph whose ImportNetwork node `rv` reads `file` (a JSON string literal's contents).
std::string importGraph(const std::string& file) {
  return "{\"vaultgraph\": 1, \"nodes\": {\n"
         "  \"rv\": {\"type\": \"ImportNetwork\", \"params\": {\"file\": \"" +
         file + "\"}}},\n \"outputs\": {\"net\": \"rv.network\"}}\n";
}
}  // namespace

TEST_CASE("cli: a graph argument that is missing, a directory or a FIFO says why, located",
          "[cli][input]") {
  const std::string dir = makeTempDir();
  ProcessResult r = runCli({"run", dir + "/missing.json"});
  CHECK(r.exitCode == 1);
  CHECK_THAT(r.err, Catch::Contains(dir + "/missing.json: error: cannot read the graph file: it "
                                          "does not exist"));
  r = runCli({"validate", dir});
  CHECK(r.exitCode == 1);
  CHECK_THAT(r.err,
             Catch::Contains(dir + ": error: cannot read the graph file: it is a directory"));
  CHECK_THAT(r.err, !Catch::Contains("syntax"));
  // a FIFO nobody writes to: refused without opening it (opening would block forever)
  const std::string fifo = dir + "/graph.fifo";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  r = runCli({"run", fifo});
  CHECK(r.exitCode == 1);
  CHECK_THAT(r.err, Catch::Contains("cannot read the graph file: it is not a regular file"));
  fs::remove_all(dir);
}

TEST_CASE("cli: a Path param naming a directory, /dev/null or a FIFO is a located error",
          "[cli][input]") {
  const std::string dir = makeTempDir();
  const std::string fifo = dir + "/mesh.fifo";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  const std::string graph = dir + "/g.json";
  struct Case {
    std::string file, why;
  };
  for (const Case& c : {Case{dir, "is a directory"}, Case{"/dev/null", "is not a regular file"},
                        Case{fifo, "is not a regular file"}}) {
    INFO(c.file);
    writeFile(graph, importGraph(c.file));
    ProcessResult r = runCli({"run", graph});
    CHECK(r.exitCode == 1);
    CHECK_THAT(r.err, Catch::Contains(graph + ":2:54: error: param 'file' names a file that " +
                                      c.why + ": '" + c.file + "'") &&
                          Catch::Contains("[node 'rv' at /nodes/rv/params/file]"));
  }
  fs::remove_all(dir);
}

TEST_CASE("cli: a file name that is not UTF-8 is a located error, not a JSON library message",
          "[cli][input]") {
  const std::string dir = makeTempDir();
  const std::string name = dir + "/mesh\xff.obj";  // a legal Linux file name
  writeFile(name, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const std::string graph = dir + "/g.json";
  writeFile(graph, importGraph(name));
  ProcessResult r = runCli({"run", graph});
  CHECK(r.exitCode == 1);
  CHECK_THAT(r.err,
             Catch::Contains(graph + ":2:" + std::to_string(50 + name.size()) +
                             ": error: JSON syntax error: invalid UTF-8 byte 0xff in string"));
  CHECK_THAT(r.err, !Catch::Contains("json.exception"));
  writeFile(graph, importGraph("placeholder.obj"));
  writeFile(dir + "/placeholder.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  r = runCli({"run", graph, "--set", "rv.file=" + name});
  CHECK(r.exitCode == 1);
  CHECK_THAT(r.err, Catch::Contains("error: param 'file' is not valid UTF-8 text") &&
                        Catch::Contains("[node 'rv' at /nodes/rv/params/file]"));
  CHECK_THAT(r.err, !Catch::Contains("json.exception"));
  fs::remove_all(dir);
}

TEST_CASE("cli: COMPAS JSON nested 300,000 deep is a located error, not a stack overflow",
          "[cli][input]") {
  const std::string dir = makeTempDir();
  const std::string deep = dir + "/deep.json";
  const std::size_t depth = 300000;
  writeFile(deep,
            "{\"vertex\": {\"0\": {}, \"1\": {\"x\": 1}, \"2\": {\"y\": 1}},\n"
            " \"face\": {\"0\": [0, 1, 2]},\n \"edgedata\": {\"(0, 1)\": " +
                std::string(depth, '[') + std::string(depth, ']') + "}}\n");
  const std::string graph = dir + "/g.json";
  writeFile(graph, importGraph(deep));
  ProcessResult r = runCli({"run", graph});
  CHECK(r.exitCode == 3);
  // two objects deep at column 25 of line 3, the 255th '[' (column 279) is level 257
  CHECK_THAT(r.err,
             Catch::Contains(deep + ":3:279: JSON nested too deeply (more than 256 levels)") &&
                 Catch::Contains("[node 'rv'"));
  fs::remove_all(dir);
}

TEST_CASE("cli: mesh files with impossible counts fail at once with the file's line",
          "[cli][input]") {
  const std::string dir = makeTempDir();
  const std::string graph = dir + "/g.json";
  struct Case {
    std::string file, message;
  };
  for (const Case& c :
       {Case{"ply_huge_vertex_count.ply", "ply_huge_vertex_count.ply:9: end of file in item 0"},
        Case{"off_negative_face_count.off", "off_negative_face_count.off:2: face count '-1'"},
        Case{"obj_nan_vertex.obj", "obj_nan_vertex.obj:3: vertex coordinate 'nan'"},
        Case{"obj_non_manifold_edge.obj", "is shared by 3 faces"}}) {
    INFO(c.file);
    writeFile(graph, importGraph(kBad + c.file));
    ProcessResult r = runCli({"run", graph});
    CHECK(r.exitCode == 3);
    CHECK_THAT(r.err, Catch::Contains(c.message) && Catch::Contains("[node 'rv'"));
    CHECK(r.out.empty());
  }
  fs::remove_all(dir);
}
