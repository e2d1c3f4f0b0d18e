// The engine's part of a studio slider move (issue 14): from a `set` to the evaluated output
// values, as `vaultgraph serve` does it (Graph::setParam, then Graph::evaluate of every graph
// output and the node type's metrics of each; packing and sending the reply are the server's
// and not timed here).
//
//   move_bench GRAPH [N=100] [REPS=5] [PARAM ... | NODE.PARAM=JSON ...]
//
// GRAPH with pts.nx = pts.ny = N (graphs/dome.json: N = 100 is 10^4 vertices, 317 ~10^5).
// PARAMs (default hs.target_rise ld.density pts.jitter) are moved REPS times each as
// bench/serve/bench_serve.mjs moves them: every number of the value times 1 + 0.1 k
// (hs.target_rise, 0 = no target, starts from the shown rise), pts.jitter to 0.05 + 0.03 k;
// each param is put back afterwards. NODE.PARAM=JSON is set before the first evaluation
// (e.g. hs.solver="direct"). Printed per param: the median (min-max) of the moves'
// engine time, of each node's compute seconds (the stats), HeightSolve's notes of the last
// move, the time of the metrics and the minor page faults (first touches of fresh memory;
// also move by move: once the cache's history per node is full, evicted values' memory is
// reused and a move faults in no fresh pages);
// then the first evaluation and the peak RSS. Environment: MOVE_BENCH_THREAD=1 evaluates on a
// thread of its own (as `vaultgraph serve`'s graph worker does), VAULTGRAPH_PLAIN_MALLOC=1
// leaves malloc untuned (as the CLI does with it).
#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <thread>
#include <vaultgraph/engine/thread_heap.hpp>
#include <vaultgraph/vaultgraph.hpp>
#include <vector>

#include "bench_common.hpp"

using namespace vaultgraph;
using namespace vaultgraph::bench;
using nlohmann::json;

namespace {

/// Every number in `value` times f (bench_serve.mjs's `scaled`).
json scaled(const json& value, double f) {
  if (value.is_number()) return value.get<double>() * f;
  json out = value;
  if (value.is_array() || value.is_object())
    for (auto& item : out)
      item = scaled(item, f);
  return out;
}

/// The metrics the server computes with a value: the producing node type's metrics of that port.
double metricsOf(const Graph& g, const PortRef& port, const Value& v) {
  double sum = 0;  // returned so the extraction is not optimised away
  if (const NodeSpec* node = g.spec().findNode(port.node))
    for (const MetricSpec& m : node->type->metrics)
      if (m.port == port.port) sum += m.extract(v);
  return sum;
}

struct Move {
  double total = 0, metrics = 0, checksum = 0;
  std::map<std::string, double> nodes;  // compute seconds added by the move
};

/// Evaluates every graph output and its metrics (what the page asks after a move).
Move evaluateOutputs(Graph& g) {
  Move m;
  const GraphStats before = g.stats();
  const auto t0 = Clock::now();
  for (const std::string& name : g.outputNames()) {
    const PortRef port = g.spec().outputs.at(name);
    const ValuePtr v = g.evaluate(name);
    const auto t1 = Clock::now();
    m.checksum += metricsOf(g, port, *v);
    m.metrics += seconds(t1);
  }
  m.total = seconds(t0);
  for (const auto& [id, s] : g.stats().nodes) {
    const auto it = before.nodes.find(id);
    const double added = s.seconds - (it == before.nodes.end() ? 0.0 : it->second.seconds);
    if (added > 0) m.nodes[id] = added;
  }
  return m;
}

/// Minor page faults of the process so far (first touches of fresh memory).
double pageFaults() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_minflt);
}

std::string spread(std::vector<double> ms) {
  char text[96];
  std::sort(ms.begin(), ms.end());
  std::snprintf(text, sizeof text, "%.1f (%.1f-%.1f)", median(ms), ms.front(), ms.back());
  return text;
}

}  // namespace

static int run(int argc, char** argv) {
  const int n = argc > 2 ? std::atoi(argv[2]) : 100;
  const int reps = argc > 3 ? std::atoi(argv[3]) : 5;
  std::vector<std::string> params, settings;
  for (int a = 4; a < argc; ++a)
    (std::string(argv[a]).find('=') == std::string::npos ? params : settings).push_back(argv[a]);
  if (params.empty()) params = {"hs.target_rise", "ld.density", "pts.jitter"};
  if (n < 2 || reps < 1) {
    std::fprintf(stderr, "move_bench: N >= 2 and REPS >= 1\n");
    return 2;
  }
  try {
    Graph g = Graph::fromFile(argv[1], builtinRegistry());
    g.setParam("pts.nx", n);
    g.setParam("pts.ny", n);
    for (const std::string& s : settings)
      g.setParam(s.substr(0, s.find('=')), json::parse(s.substr(s.find('=') + 1)));
    const Move first = evaluateOutputs(g);
    std::printf("move_bench: %s at nx = ny = %d; first evaluation %.1f ms\n", argv[1], n,
                first.total * 1e3);
    for (const std::string& param : params) {
      const json original = g.param(param);
      json start = original;
      if (param == "hs.target_rise" && start.get<double>() == 0) {
        const ValuePtr v = g.evaluate("hs.network");
        for (const MetricSpec& m : g.spec().findNode("hs")->type->metrics)
          if (m.name == "rise") start = m.extract(*v);
      }
      std::vector<double> total, metrics, faults;  // by move
      std::map<std::string, std::vector<double>> nodes;
      for (int k = 1; k <= reps; ++k) {
        const json value =
            param == "pts.jitter" ? json(0.05 + 0.03 * (k - 1)) : scaled(start, 1 + 0.1 * k);
        const double faults0 = pageFaults();
        const auto t0 = Clock::now();
        g.setParam(param, value);
        const Move m = evaluateOutputs(g);
        total.push_back(seconds(t0) * 1e3);
        faults.push_back(pageFaults() - faults0);
        metrics.push_back(m.metrics * 1e3);
        for (const auto& [id, s] : m.nodes)
          nodes[id].push_back(s * 1e3);
      }
      std::printf("%-15s engine %s ms; metrics %s ms; page faults %s\n  nodes:", param.c_str(),
                  spread(total).c_str(), spread(metrics).c_str(), spread(faults).c_str());
      for (const auto& [id, ms] : nodes)
        std::printf(" %s %s", id.c_str(), spread(ms).c_str());
      std::printf("\n  by move (ms / page faults):");
      for (std::size_t k = 0; k < faults.size(); ++k)
        std::printf(" %.0f/%.0f", total[k], faults[k]);
      std::printf("\n  hs notes (last move): %s\n", g.stats().nodes.at("hs").notes.dump().c_str());
      g.setParam(param, original);
      evaluateOutputs(g);
    }
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    std::printf("peak RSS %.0f MiB\n", usage.ru_maxrss / 1024.0);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "move_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: move_bench GRAPH [N=100] [REPS=5] [PARAM ...]\n");
    return 2;
  }
  if (!std::getenv("VAULTGRAPH_PLAIN_MALLOC")) configureProcessMemory();  // as the CLI does
  if (!std::getenv("MOVE_BENCH_THREAD")) return run(argc, argv);
  shareHeapWithThreads();  // as `vaultgraph serve` does
  int status = 0;          // on a thread of its own, as `vaultgraph serve`'s graph worker evaluates
  std::thread worker([&] { status = run(argc, argv); });
  worker.join();
  return status;
}
