// Pipeline benchmark (issue 3): n jittered-grid points on [0,1]^2, weights from
// Phi = x^2 + 5y^2 + xy (Eq. 10; nothing hidden), boundary supported at z = 0, loads A_i.
// Prints per-stage wall time and the bare baselines: CGAL Regular_triangulation_2 insertion
// of the same weighted points, and one Eigen SimplicialLDLT (analyze + factorize + solve) of
// the same height system.
// Usage: bench_pipeline [--no-ldlt] [--threads N] [--plain-malloc] [n ...]
//        (default n: 1000 10000 100000)
//        bench_pipeline --points-csv FILE [--phi EXPR] ...: the points of a CSV "x,y" file
//        instead (e.g. the one that `vaultgraph run bench/outputs/csv_dome.json` reads, with
//        its --phi "(x^2 + y^2)/2"), so that RegularTriangulate through the CLI can be set
//        beside bare CGAL on the very same weighted points.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_2.h>

#include <sys/resource.h>
#include <tbb/global_control.h>

#include <Eigen/Sparse>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "geometry/equilibrium/height_solve.hpp"
#include "geometry/equilibrium/hodge_star.hpp"
#include "geometry/equilibrium/power_diagram.hpp"
#include "geometry/input/expression.hpp"
#include "geometry/input/point_set.hpp"
#include "geometry/input/weights.hpp"
#include "geometry/triangulation/triangulation.hpp"
#include "vaultgraph/engine/process_memory.hpp"

using namespace vaultgraph::geometry;
using Clock = std::chrono::steady_clock;

static double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// "x,y" lines after a header line (bench/outputs/make_points_csv.py); not timed.
static std::vector<Point2> read_points_csv(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  std::vector<Point2> points;
  double x, y;
  char comma;
  while (in >> x >> comma >> y)
    points.emplace_back(x, y);
  if (points.empty()) {
    std::fprintf(stderr, "%s: no points read\n", path.c_str());
    std::exit(2);
  }
  return points;
}

int main(int argc, char** argv) {
  std::vector<long> sizes;
  bool ldlt_baseline = true;
  bool tune_memory = true;
  int threads = 0;
  std::string points_csv, phi = "x^2 + 5*y^2 + x*y";
  for (int a = 1; a < argc; ++a) {
    if (std::string(argv[a]) == "--points-csv" && a + 1 < argc)
      points_csv = argv[++a];
    else if (std::string(argv[a]) == "--phi" && a + 1 < argc)
      phi = argv[++a];
    else if (std::string(argv[a]) == "--no-ldlt")
      ldlt_baseline = false;  // development runs: skip the 20 s LDLT baseline at 1e6
    else if (std::string(argv[a]) == "--threads" && a + 1 < argc)
      threads = std::atoi(argv[++a]);  // 0: all cores
    else if (std::string(argv[a]) == "--plain-malloc")
      tune_memory = false;  // measure what an untuned host process pays in page faults
    else
      sizes.push_back(std::atol(argv[a]));
  }
  // What the CLI does at start-up (engine/process_memory.hpp): malloc keeps freed memory and
  // the heap uses transparent huge pages, so stages reuse memory instead of faulting it in.
  if (tune_memory) {
    const vaultgraph::ProcessMemoryReport memory = vaultgraph::configureProcessMemory();
    std::printf("memory: malloc tuned %d, huge-page heap %.1f GB %s\n", memory.mallocTuned,
                memory.hugePageBytes / 1e9, memory.note.c_str());
  }
  if (!points_csv.empty())
    sizes = {0};  // one run, on the file's points
  else if (sizes.empty())
    sizes = {1000, 10000, 100000};
  // --threads N limits the worker threads of the parallel kernels (HeightSolve's multigrid)
  std::unique_ptr<tbb::global_control> limit;
  if (threads > 0)
    limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                  threads);
  std::printf("%9s %8s %8s %8s %8s %8s %8s %8s | %9s %9s\n", "n", "points", "weights", "triang",
              "dual", "hodge", "solve", "total", "bareCGAL", "bareLDLT");
  for (long n : sizes) {
    const int side = static_cast<int>(std::lround(std::sqrt(static_cast<double>(n))));
    auto t = Clock::now();
    LayoutParams lp;
    lp.layout = Layout::jittered_grid;
    lp.nx = lp.ny = side;
    lp.seed = 1;
    const PointSet ps = points_csv.empty() ? make_point_set(Domain::rectangle(0, 0, 1, 1), lp)
                                           : make_point_set(read_points_csv(points_csv));
    const double t_points = since(t);
    t = Clock::now();
    const auto w = stress_potential_weights(ps.points, Expression(phi));
    const double t_weights = since(t);
    // bare CGAL: insertion of the same weighted points, run twice before the pipeline. The
    // first (cold) run pays the first-touch page faults of fresh memory (on the dev VM ~15 us
    // per 4 KiB page, i.e. ~4 s/GB); with the malloc settings of main() its freed memory stays
    // in the process, so the second (timed) run, like the pipeline after it, works in warm
    // pages. Reported: the warm run; the cold one is printed for reference.
    double t_cgal = 0, t_cgal_cold = 0;
    for (int pass = 0; pass < 2; ++pass) {
      using K = CGAL::Exact_predicates_inexact_constructions_kernel;
      using RT = CGAL::Regular_triangulation_2<K>;
      std::vector<RT::Weighted_point> wp;
      wp.reserve(ps.points.size());
      for (int i = 0; i < ps.size(); ++i)
        wp.emplace_back(RT::Bare_point(ps.points[i].x(), ps.points[i].y()), w[i]);
      t = Clock::now();
      RT rt;
      rt.insert(wp.begin(), wp.end());
      (pass == 0 ? t_cgal_cold : t_cgal) = since(t);
    }

    t = Clock::now();
    const Triangulation tri = regular_triangulation(ps, w);
    const double t_tri = since(t);
    t = Clock::now();
    const PowerDiagram d = power_dual(tri);
    const double t_dual = since(t);
    t = Clock::now();
    const auto r = hodge_star(d);
    const double t_hodge = since(t);
    t = Clock::now();
    const ThrustNetwork net = solve_heights(d, r, loads_per_cell_area(d, 1.0));
    const double t_solve = since(t);
    const double total = t_points + t_weights + t_tri + t_dual + t_hodge + t_solve;

    // bare LDLT of the same system (matrix assembly excluded; scoped, freed afterwards)
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    const double rss_pipeline = ru.ru_maxrss / 1048576.0;  // GB, peak so far
    double t_ldlt = 0, x0 = 0;
    if (ldlt_baseline) {
      std::vector<int> slot(ps.size(), -1);
      int m = 0;
      for (int i = 0; i < ps.size(); ++i)
        if (!ps.supported[i]) slot[i] = m++;
      std::vector<Eigen::Triplet<double>> trip;
      Eigen::VectorXd b = Eigen::VectorXd::Ones(m);
      for (int e = 0; e < d.topology.num_edges(); ++e) {
        const int a = slot[d.topology.edges[e][0]], c = slot[d.topology.edges[e][1]];
        if (a >= 0) trip.emplace_back(a, a, r[e]);
        if (c >= 0) trip.emplace_back(c, c, r[e]);
        if (a >= 0 && c >= 0) trip.emplace_back(a, c, -r[e]), trip.emplace_back(c, a, -r[e]);
      }
      Eigen::SparseMatrix<double> A(m, m);
      A.setFromTriplets(trip.begin(), trip.end());
      t = Clock::now();
      Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(A);
      const Eigen::VectorXd x = ldlt.solve(b);
      t_ldlt = since(t);
      x0 = x.size() ? x(0) : 0.0;
    }
    getrusage(RUSAGE_SELF, &ru);
    std::printf(
        "%9d %8.3f %8.3f %8.3f %8.3f %8.3f %8.3f %8.3f | %9.3f %9.3f   hidden %zu "
        "cg %d res %.1e x0 %.3g  cold CGAL %.3f  peak RSS %.2f GB (%.2f with LDLT)\n",
        ps.size(), t_points, t_weights, t_tri, t_dual, t_hodge, t_solve, total, t_cgal, t_ldlt,
        tri.hidden.size(), net.cg_iterations, net.residual_max, x0, t_cgal_cold, rss_pipeline,
        ru.ru_maxrss / 1048576.0);
  }
  return 0;
}
