// The vaultgraph command line: run, validate, nodes, session, serve, sweep, merge. Argument
// parsing with CLI11; the work is in one file per subcommand (commands.hpp).
#include <tbb/global_control.h>
#include <CLI/CLI.hpp>
#include <cstdlib>
#include <iostream>
#include <memory>

#include "byte_size.hpp"
#include "commands.hpp"
#include "vaultgraph/vaultgraph.hpp"

using namespace vaultgraph::cli;

namespace {
/// The first positional word when it names no subcommand (e.g. "runn"), else "".
std::string unknownSubcommand(CLI::App& app, int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word == "--threads") {
      ++i;  // its value
      continue;
    }
    if (word.empty() || word[0] == '-') continue;
    for (const CLI::App* sub : app.get_subcommands({}))
      if (sub->check_name(word)) return "";
    return word;
  }
  return "";
}
}  // namespace

int main(int argc, char** argv) {
  // The CLI owns its process: keep freed memory and use huge pages (engine/process_memory.hpp;
  // at 1e6 points this saves ~240,000 page faults, about a second on a VM).
  if (!std::getenv("VAULTGRAPH_PLAIN_MALLOC")) vaultgraph::configureProcessMemory();
  CLI::App app{"vaultgraph: node graphs for self-supporting masonry surfaces", "vaultgraph"};
  const CLI::Validator byteSize(
      [](std::string& text) -> std::string {
        try {
          parseBytes(text);
          return "";
        } catch (const std::invalid_argument&) {
          return "expected bytes like 512M or 2G (at most 2^62), found '" + text + "'";
        }
      },
      "BYTES");
  app.set_version_flag("--version", vaultgraph::version());
  app.require_subcommand(1);
  int threads = 0;
  app.add_option("--threads", threads,
                 "worker threads of the parallel kernels (default: all cores; sweeps: --jobs)")
      ->check(CLI::Range(1, 1024));

  RunOptions run;
  CLI::App* runCmd = app.add_subcommand("run", "Evaluate every output of a graph");
  runCmd->add_option("graph", run.graph, "graph file (JSON)")->required();
  runCmd->add_option("--set", run.sets, "override a param: node.param=JSON (repeatable)");
  runCmd->add_option("--out", run.outDir,
                     "write each output to DIR/NAME.json (+ other formats); default: print JSON");
  CLI::Option* formatOption = runCmd->add_option(
      "--format", run.formats,
      "files to write with --out: a list like json,ply,svg or all (json, obj, ply, "
      "svg, compas, glb; default: each output's \"formats\", else json,ply)");
  runCmd->add_flag("--stats", run.stats, "print per-node statistics as JSON on stderr");
  runCmd->add_flag("--keep-going", run.keepGoing,
                   "write the outputs that succeeded even when another failed");
  runCmd->add_option("--cache-budget", run.cacheBudget, "cache size, e.g. 512M (default 1G)")
      ->check(byteSize);

  std::vector<std::string> validateGraphs;
  CLI::App* validateCmd = app.add_subcommand("validate", "Check graph files without running them");
  validateCmd->add_option("graphs", validateGraphs, "graph files")->required();

  NodesOptions nodes;
  CLI::App* nodesCmd = app.add_subcommand("nodes", "Print the node reference");
  nodesCmd->add_option("type", nodes.type, "one node type");
  nodesCmd->add_flag("--json", nodes.json, "as JSON");
  nodesCmd->add_flag("--markdown", nodes.markdown, "as Markdown (docs/nodes.md)");

  std::string sessionGraph;
  CLI::App* sessionCmd =
      app.add_subcommand("session", "Drive one live graph with JSON lines on stdin/stdout");
  sessionCmd->add_option("graph", sessionGraph, "graph file (JSON)")->required();

  ServeOptions serve;
  CLI::App* serveCmd =
      app.add_subcommand("serve", "Serve the browser studio of one live graph (prints a URL)");
  serveCmd->add_option("graph", serve.graph, "graph file (JSON)")->required();
  serveCmd->add_option("--port", serve.port, "TCP port (default 8080; 0: a free one)");
  serveCmd->add_option("--host", serve.host,
                       "address to bind (default 127.0.0.1; others print a warning)");
  serveCmd->add_option("--web-root", serve.webRoot,
                       "folder of the page (default: beside the binary)");
  serveCmd->add_flag("--open", serve.open, "open the URL in the desktop's browser");

  SweepOptionsCli sweep;
  CLI::App* sweepCmd = app.add_subcommand("sweep", "Evaluate a graph over many param values");
  sweepCmd->add_option("graph", sweep.graph, "graph file (JSON)")->required();
  sweepCmd->add_option("--vary", sweep.vary, "node.param=SPEC: a:b:n, log:a:b:n or a JSON list");
  sweepCmd->add_option("--metric", sweep.metrics, "NAME=node.port[:field] (repeatable)");
  sweepCmd->add_option("--set", sweep.sets, "node.param=JSON for every row");
  sweepCmd->add_flag("--zip", sweep.zip, "pair the lists instead of the cartesian product");
  sweepCmd->add_option("--samples", sweep.samples, "sample N points of the ranges instead");
  sweepCmd->add_option("--method", sweep.method, "sampling: random or lhs");
  sweepCmd->add_option("--seed", sweep.seed, "sampling seed")->each([&](const std::string&) {
    sweep.seedGiven = true;
  });
  sweepCmd->add_option("--out", sweep.out, "results.csv or results.jsonl")->required();
  sweepCmd->add_option("--jobs", sweep.jobs, "worker threads (default 1)")
      ->check(CLI::Range(1, 1024));
  sweepCmd->add_option("--shard", sweep.shard,
                       "run shard K of N (K/N, 1-based; default: SLURM array)");
  sweepCmd->add_flag("--resume", sweep.resume, "skip the rows already in --out");
  sweepCmd->add_flag("--stats", sweep.stats, "print per-node statistics on stderr");
  sweepCmd->add_option("--cache-budget", sweep.cacheBudget, "cache size, e.g. 512M (default 1G)")
      ->check(byteSize);

  std::vector<std::string> mergeInputs;
  std::string mergeOut;
  CLI::App* mergeCmd =
      app.add_subcommand("merge", "Join sweep shard files into one, sorted by row");
  mergeCmd->add_option("inputs", mergeInputs, "shard result files")->required();
  mergeCmd->add_option("--out", mergeOut, "merged file (.csv or .jsonl)")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    if (const std::string typo = unknownSubcommand(app, argc, argv); !typo.empty()) {
      std::vector<std::string> names;
      for (const CLI::App* sub : app.get_subcommands({}))
        names.push_back(sub->get_name());
      std::cerr << "error: unknown subcommand '" << typo << "'"
                << vaultgraph::didYouMean(typo, names)
                << "\nRun with --help for more information.\n";
      return kUsage;
    }
    app.exit(e);
    return kUsage;
  }

  // results do not depend on it (parallel.hpp); only the wall time does
  std::unique_ptr<tbb::global_control> threadLimit;
  if (threads > 0)
    threadLimit = std::make_unique<tbb::global_control>(
        tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));

  try {
    run.formatsGiven = formatOption->count() > 0;
    if (runCmd->parsed()) return runCommand(run);
    if (validateCmd->parsed()) return validateCommand(validateGraphs);
    if (nodesCmd->parsed()) return nodesCommand(nodes);
    if (sessionCmd->parsed()) return sessionCommand(sessionGraph);
    if (serveCmd->parsed()) return serveCommand(serve);
    if (sweepCmd->parsed()) return sweepCommand(sweep);
    if (mergeCmd->parsed()) return mergeCommand(mergeInputs, mergeOut);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return kInvalid;
  }
  return kUsage;
}
