// The direct height solver's parts timed (issue 14): the height system of Eq. 2 on
// graphs/dome.json's jittered grid (its weights, boundary supported) analysed, factorized
// (Eigen's SimplicialLDLT, AMD) and solved, by Eigen's own solve and by ldlt_solve_in_place
// serially and on the split elimination tree (ldlt_split.hpp, two cores: the one HeightSolver
// uses above kLdltSplitMinEntries), checking that they agree.
//
//   height_solver_bench [REPS=5] [N ...]   (N: points per side, default 100 317;
//                                            LDLT_SPLIT_PARTS=K: the split's parts)
#include <Eigen/Sparse>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "bench_common.hpp"
#include "geometry/equilibrium/height_solve.hpp"
#include "geometry/equilibrium/hodge_star.hpp"
#include "geometry/equilibrium/ldlt_solve.hpp"
#include "geometry/equilibrium/power_diagram.hpp"
#include "geometry/input/expression.hpp"
#include "geometry/input/point_set.hpp"
#include "geometry/input/weights.hpp"
#include "geometry/triangulation/triangulation.hpp"

using namespace vaultgraph::geometry;
using vaultgraph::bench::Clock;
using vaultgraph::bench::median;
using vaultgraph::bench::seconds;
using Matrix = Eigen::SparseMatrix<double>;

namespace {

/// The free-vertex Laplacian of the force densities (Eq. 2's matrix).
Matrix heightSystem(int side) {
  LayoutParams lp;
  lp.layout = Layout::jittered_grid;
  lp.nx = lp.ny = side;
  lp.seed = 3;
  lp.jitter = 0.25;
  const PointSet ps = make_point_set(Domain::rectangle(-1, -1, 1, 1), lp);
  const auto w = stress_potential_weights(ps.points, Expression("(x^2 + y^2)/2"));
  const PowerDiagram d = power_dual(regular_triangulation(ps, w));
  const auto r = hodge_star(d);
  const auto fixed = fixed_vertices(d);
  std::vector<int> slot(fixed.size(), -1);
  int n = 0;
  for (std::size_t i = 0; i < fixed.size(); ++i)
    if (!fixed[i]) slot[i] = n++;
  std::vector<Eigen::Triplet<double>> t;
  for (int e = 0; e < d.topology.num_edges(); ++e) {
    const int a = slot[d.topology.edges[e][0]], c = slot[d.topology.edges[e][1]];
    if (a >= 0) t.emplace_back(a, a, r[e]);
    if (c >= 0) t.emplace_back(c, c, r[e]);
    if (a >= 0 && c >= 0) t.emplace_back(a, c, -r[e]), t.emplace_back(c, a, -r[e]);
  }
  Matrix A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

}  // namespace

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::atoi(argv[1]) : 5;
  const char* parts_env =
      std::getenv("LDLT_SPLIT_PARTS");  // the split's parts (default kLdltSplitParts)
  const int parts = parts_env ? std::atoi(parts_env) : kLdltSplitParts;
  std::vector<int> sides;
  for (int a = 2; a < argc; ++a)
    sides.push_back(std::atoi(argv[a]));
  if (sides.empty()) sides = {100, 317};
  if (reps < 1) {
    std::fprintf(stderr, "height_solver_bench: REPS >= 1\n");
    return 2;
  }
  for (int side : sides) {
    const Matrix A = heightSystem(side);
    const Eigen::VectorXd b = Eigen::VectorXd::Constant(A.rows(), 0.01);
    std::vector<double> analyze, factorize, split_time, eigen, ours, split_solve;
    Eigen::VectorXd x_eigen, x_ours, x_split, work;
    LdltSplit split;
    for (int k = 0; k < reps; ++k) {
      Eigen::SimplicialLDLT<Matrix> f;
      auto t0 = Clock::now();
      f.analyzePattern(A);
      analyze.push_back(seconds(t0));
      t0 = Clock::now();
      f.factorize(A);
      factorize.push_back(seconds(t0));
      if (f.info() != Eigen::Success) {
        std::fprintf(stderr, "height_solver_bench: factorization failed\n");
        return 1;
      }
      const Eigen::VectorXd D = f.vectorD();
      t0 = Clock::now();
      split = split_elimination_tree(f.matrixL().nestedExpression(), 0, parts);
      split_time.push_back(seconds(t0));
      for (int j = 0; j < 3; ++j) {
        t0 = Clock::now();
        x_eigen = f.solve(b);
        eigen.push_back(seconds(t0));
        t0 = Clock::now();
        x_ours = b;
        ldlt_solve_in_place(f, D, x_ours, work);
        ours.push_back(seconds(t0));
        t0 = Clock::now();
        x_split = b;
        ldlt_solve_in_place(f, D, split, x_split, work);
        split_solve.push_back(seconds(t0));
      }
    }
    const double apart =
        (x_ours - x_eigen).lpNorm<Eigen::Infinity>() / x_eigen.lpNorm<Eigen::Infinity>();
    Eigen::SimplicialLDLT<Matrix> f(A);
    std::printf(
        "%d x %d points: %ld free vertices, nnz(A) %ld, nnz(L) %ld\n  analyze %.2f ms, "
        "factorize %.2f ms, solve: Eigen %.3f ms, ldlt_solve_in_place %.3f ms (relative "
        "difference %.1e)\n  split %.2f ms: parts",
        side, side, long(A.rows()), long(A.nonZeros()),
        long(f.matrixL().nestedExpression().nonZeros()), 1e3 * median(analyze),
        1e3 * median(factorize), 1e3 * median(eigen), 1e3 * median(ours), apart,
        1e3 * median(split_time));
    for (std::size_t b = 0; b < split.part.size(); ++b)
      std::printf(" %ld (%.0f k)", long(split.part[b].size()), 1e-3 * split.cost[b]);
    std::printf(", top %ld (%.0f k); split solve %.3f ms (relative difference %.1e)\n",
                long(split.top.size()), split.cost.empty() ? 0.0 : 1e-3 * split.cost.back(),
                1e3 * median(split_solve),
                (x_split - x_ours).lpNorm<Eigen::Infinity>() / x_ours.lpNorm<Eigen::Infinity>());
  }
  return 0;
}
