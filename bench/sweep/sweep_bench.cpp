// Sweep throughput (issue 5 targets: speed-up >= 1.8x from 1 to 2 jobs; a sweep that varies
// only a downstream param computes the upstream nodes once).
//
//   sweep_bench [ROWS=1000] [N=32] [CACHE_MIB=256]   (graphs/dome.json at N x N points)
//
//   upstream     vary pts.seed: every row runs the whole pipeline (after one warm-up pass)
//   downstream   vary ld.thickness: PointSet .. ForceDensity run once, Loads and HeightSolve
//                (a self-weight fixed point) per row
// each with 1 and 2 jobs; rows/s and the evaluation counts of pts and hs.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vaultgraph/vaultgraph.hpp>

using namespace vaultgraph;

int main(int argc, char** argv) {
  // as the CLI does at start-up (unless VAULTGRAPH_PLAIN_MALLOC is set)
  if (!std::getenv("VAULTGRAPH_PLAIN_MALLOC")) configureProcessMemory();
  const int rows = argc > 1 ? std::atoi(argv[1]) : 1000;
  const int n = argc > 2 ? std::atoi(argv[2]) : 32;
  GraphSpec spec = loadGraphFile(VAULTGRAPH_SOURCE_DIR "/graphs/dome.json", builtinRegistry());
  {
    Graph g(spec, builtinRegistry());
    g.setParam("pts.nx", n);
    g.setParam("pts.ny", n);
    spec = g.spec();
  }
  std::printf("sweep_bench: %d rows of graphs/dome.json at %dx%d points\n", rows, n, n);
  std::printf("%-11s %5s %10s %10s %8s %8s\n", "sweep", "jobs", "seconds", "rows/s", "pts", "hs");
  for (const char* kind : {"upstream", "downstream"}) {
    double base = 0;
    // The first pass is a warm-up with 2 jobs: it pays the first-touch page faults (costly on
    // this VM) of the main thread's heap and of the worker thread's malloc arena, which would
    // otherwise be charged to whichever measured pass first uses them.
    for (int jobs : {0, 1, 2}) {
      const bool warmUp = jobs == 0;
      if (warmUp) jobs = 2;
      SweepSpec s;
      const std::string spec_ = "1:" + std::to_string(rows) + ":" + std::to_string(rows);
      s.axes = {std::string(kind) == "upstream"
                    ? parseAxis("pts.seed", spec_, false)
                    : parseAxis("ld.thickness", "0.001:0.1:" + std::to_string(rows), false)};
      s.metrics = {parseMetric("rise=hs.network:rise")};
      SweepOptions o;
      o.jobs = jobs;
      o.cache = std::make_shared<Cache>(std::size_t(argc > 3 ? std::atoi(argv[3]) : 256) << 20);
      SweepStats st = runSweep(spec, builtinRegistry(), s, sweepRows(s), o);
      if (st.failed) {
        std::fprintf(stderr, "%zu rows failed\n", st.failed);
        return 1;
      }
      if (warmUp) continue;
      if (jobs == 1) base = st.seconds;
      std::printf("%-11s %5d %10.3f %10.1f %8zu %8zu%s\n", kind, jobs, st.seconds,
                  double(rows) / st.seconds, st.graph.nodes.at("pts").evaluations,
                  st.graph.nodes.at("hs").evaluations,
                  jobs == 2 ? ("   speed-up " + std::to_string(base / st.seconds)).c_str() : "");
    }
  }
  return 0;
}
