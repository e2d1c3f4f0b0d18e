// ldlt_solve_in_place (the height solver's triangular solves on SimplicialLDLT's factor),
// serial and on the split elimination tree (ldlt_split.hpp). The truths: a known solution x*
// with b = A x*, Eigen's own SimplicialLDLT::solve, the serial solve, and the split's
// definition checked entry by entry on L.
#include <tbb/task_arena.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <random>

#include "geometry/equilibrium/height_solve.hpp"
#include "geometry/equilibrium/ldlt_solve.hpp"
#include "geometry/triangulation/mesh_topology.hpp"

using namespace vaultgraph::geometry;
using Matrix = Eigen::SparseMatrix<double>;

namespace {
/// The Laplacian of an m x m grid with its diagonals (a triangulated grid), random positive
/// edge weights, plus a small random diagonal (a Dirichlet boundary): SPD, fill up to ~m per
/// column.
Matrix grid_system(int m, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> weight(0.1, 2.0), shift(0.0, 0.01);
  std::vector<Eigen::Triplet<double>> t;
  const auto id = [m](int i, int j) { return i * m + j; };
  const auto edge = [&](int a, int b) {
    const double w = weight(rng);
    t.emplace_back(a, a, w), t.emplace_back(b, b, w);
    t.emplace_back(a, b, -w), t.emplace_back(b, a, -w);
  };
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) {
      if (i + 1 < m) edge(id(i, j), id(i + 1, j));
      if (j + 1 < m) edge(id(i, j), id(i, j + 1));
      if (i + 1 < m && j + 1 < m) edge(id(i, j), id(i + 1, j + 1));
      t.emplace_back(id(i, j), id(i, j), shift(rng) + (i == 0 || j == 0 ? 1.0 : 0.0));
    }
  Matrix A(m * m, m * m);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}
/// n values uniform in [-1, 1] from std::mt19937(seed): a known solution.
Eigen::VectorXd random_vector(Eigen::Index n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::VectorXd v(n);
  for (Eigen::Index i = 0; i < n; ++i)
    v[i] = u(rng);
  return v;
}

}  // namespace

TEST_CASE("ldlt_solve_in_place solves A x = b: a known solution and Eigen's solve agree",
          "[geometry][solver]") {
  for (int m : {1, 2, 3, 7, 40}) {
    const Matrix A = grid_system(m, 11u + unsigned(m));
    const Eigen::SimplicialLDLT<Matrix> f(A);
    REQUIRE(f.info() == Eigen::Success);
    const Eigen::VectorXd truth = random_vector(A.rows(), 5);
    const Eigen::VectorXd b = A * truth;
    Eigen::VectorXd x = b, work;
    ldlt_solve_in_place(f, f.vectorD(), x, work);
    const Eigen::VectorXd eigen = f.solve(b);
    INFO("m " << m << ": |x - x*| " << (x - truth).lpNorm<Eigen::Infinity>() << ", |x - Eigen| "
              << (x - eigen).lpNorm<Eigen::Infinity>());
    // the grid's condition number is ~m^2 / 0.01: errors of round-off times that
    REQUIRE((x - truth).lpNorm<Eigen::Infinity>() <= 1e-9);
    REQUIRE((x - eigen).lpNorm<Eigen::Infinity>() <= 1e-9 * eigen.lpNorm<Eigen::Infinity>());
    REQUIRE((A * x - b).lpNorm<Eigen::Infinity>() <= 1e-12 * b.lpNorm<Eigen::Infinity>() + 1e-14);
    // the same bytes on a second call (the work vector reused)
    Eigen::VectorXd again = b;
    ldlt_solve_in_place(f, f.vectorD(), again, work);
    REQUIRE(again == x);
  }
}

namespace {
/// The height system (Eq. 2's matrix) of an m x m triangulated grid with a rectangular hole
/// (its vertices and edges removed), the boundary and a few interior columns supported (fixed:
/// their edges to free vertices only add to the diagonal), random positive force densities.
Matrix holed_system(int m, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> weight(0.1, 2.0);
  const auto hole = [m](int i, int j) {
    return i > m / 4 && i < m / 2 && j > m / 3 && j < (2 * m) / 3;
  };
  const auto fixed = [m](int i, int j) {
    return i == 0 || j == 0 || i == m - 1 || j == m - 1 || (i == (3 * m) / 4 && j % 7 == 3);
  };
  std::vector<int> slot(m * m, -1);
  int n = 0;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j)
      if (!hole(i, j) && !fixed(i, j)) slot[i * m + j] = n++;
  std::vector<Eigen::Triplet<double>> t;
  const auto edge = [&](int i0, int j0, int i1, int j1) {
    if (i1 >= m || j1 >= m || hole(i0, j0) || hole(i1, j1)) return;
    const double w = weight(rng);
    const int a = slot[i0 * m + j0], b = slot[i1 * m + j1];
    if (a >= 0) t.emplace_back(a, a, w);
    if (b >= 0) t.emplace_back(b, b, w);
    if (a >= 0 && b >= 0) t.emplace_back(a, b, -w), t.emplace_back(b, a, -w);
  };
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) {
      edge(i, j, i + 1, j);
      edge(i, j, i, j + 1);
      edge(i, j, i + 1, j + 1);
    }
  Matrix A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

/// the part of every column, -1: the top; fails the test when a column is in two
/// places or in none
std::vector<int> part_of(const LdltSplit& s, int n) {
  std::vector<int> where(n, -2);
  for (int b = 0; b < int(s.part.size()); ++b)
    for (int j : s.part[b]) {
      REQUIRE(where[j] == -2);
      where[j] = b;
    }
  for (int j : s.top) {
    REQUIRE(where[j] == -2);
    where[j] = -1;
  }
  for (int j = 0; j < n; ++j)
    REQUIRE(where[j] != -2);
  return where;
}
}  // namespace

TEST_CASE("split_elimination_tree: no entry of L couples two parts and the top is closed upwards",
          "[geometry][solver]") {
  for (int m : {12, 30, 61}) {
    const Matrix A = holed_system(m, 3u + unsigned(m));
    const Eigen::SimplicialLDLT<Matrix> f(A);
    REQUIRE(f.info() == Eigen::Success);
    const auto& L = f.matrixL().nestedExpression();
    const LdltSplit s = split_elimination_tree(L, 0);
    REQUIRE_FALSE(s.empty());
    REQUIRE(s.part.size() == std::size_t(kLdltSplitParts));
    for (const auto& p : s.part) {
      REQUIRE(!p.empty());
      REQUIRE(std::is_sorted(p.begin(), p.end()));
    }
    REQUIRE(std::is_sorted(s.top.begin(), s.top.end()));
    const int n = int(A.rows());
    const std::vector<int> where = part_of(s, n);
    long own = 0, up = 0;
    for (int j = 0; j < n; ++j)
      for (Matrix::InnerIterator it(L, j); it; ++it) {
        const int i = int(it.row());
        const long p = &it.value() - L.valuePtr();
        if (where[j] < 0) {  // a top column: top rows only
          REQUIRE(where[i] == -1);
        } else if (p < s.own_end[j]) {  // a part's own entry: the same part
          REQUIRE(where[i] == where[j]);
          ++own;
        } else {  // above its subtree: a top row, never the other part
          REQUIRE(where[i] == -1);
          ++up;
        }
      }
    INFO("m " << m << ": part 0 " << s.part[0].size() << ", top " << s.top.size()
              << ", entries own " << own << ", to the top " << up);
    CHECK(own > up);  // the parts hold most of the work
    // below min_entries there is no split; two parts on request
    REQUIRE(split_elimination_tree(L, L.nonZeros() + 1).empty());
    REQUIRE(split_elimination_tree(L, 0, 2).part.size() == 2);
  }
}

TEST_CASE(
    "ldlt_solve_in_place on a split: a plain solve to round-off, the same bytes on 1 and 2 "
    "threads and every run",
    "[geometry][solver]") {
  for (int m : {12, 30, 61}) {
    const Matrix A = holed_system(m, 7u + unsigned(m));
    const Eigen::SimplicialLDLT<Matrix> f(A);
    REQUIRE(f.info() == Eigen::Success);
    const Eigen::VectorXd D = f.vectorD();
    const LdltSplit s = split_elimination_tree(f.matrixL().nestedExpression(), 0);
    REQUIRE_FALSE(s.empty());
    const Eigen::VectorXd truth = random_vector(A.rows(), 9);
    const Eigen::VectorXd b = A * truth;
    Eigen::VectorXd plain = b, work;
    ldlt_solve_in_place(f, D, plain, work);
    const auto split_solve = [&](int threads) {
      Eigen::VectorXd x = b, w;
      tbb::task_arena(threads).execute([&] { ldlt_solve_in_place(f, D, s, x, w); });
      return x;
    };
    const Eigen::VectorXd x1 = split_solve(1), x2 = split_solve(2);
    INFO("m " << m << ": |x - x*| " << (x2 - truth).lpNorm<Eigen::Infinity>() << ", |x - plain| "
              << (x2 - plain).lpNorm<Eigen::Infinity>());
    REQUIRE((x2 - truth).lpNorm<Eigen::Infinity>() <= 1e-9);
    REQUIRE((x2 - plain).lpNorm<Eigen::Infinity>() <= 1e-12 * plain.lpNorm<Eigen::Infinity>());
    REQUIRE((A * x2 - b).lpNorm<Eigen::Infinity>() <= 1e-12 * b.lpNorm<Eigen::Infinity>());
    REQUIRE(x1 == x2);
    for (int k = 0; k < 20; ++k)  // a race on the top rows would show as other bytes
      REQUIRE(split_solve(2) == x2);
  }
}

TEST_CASE(
    "HeightSolver above kLdltSplitMinEntries (split solves): Eigen's solve of the same "
    "system, the same bytes on 1 and 2 threads",
    "[geometry][solver]") {
  // a 150 x 150 triangulated grid with a hole (no faces there: its vertices are isolated,
  // fixed), the boundary supported, random force densities and loads
  const int m = 150;
  std::vector<Face> faces;
  const auto id = [m](int i, int j) { return i * m + j; };
  for (int i = 0; i + 1 < m; ++i)
    for (int j = 0; j + 1 < m; ++j) {
      if (i > 40 && i < 70 && j > 60 && j < 100) continue;
      faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  const MeshTopology topo = build_topology(m * m, faces);
  VertexData<bool> fixed(m * m);
  for (int v = 0; v < m * m; ++v)
    fixed[v] = topo.on_boundary[v] || topo.isolated[v];
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(0.1, 2.0);
  EdgeData<double> r(topo.edges.size());
  for (double& x : r)
    x = u(rng);
  VertexData<double> F(m * m), z_fixed(m * m, 0.0);
  for (int v = 0; v < m * m; ++v)
    F[v] = fixed[v] ? 0.0 : u(rng);
  for (int v = 0; v < m * m; ++v)
    if (topo.on_boundary[v]) z_fixed[v] = 0.1 * u(rng);
  HeightSolverOptions o;
  o.method = SolveMethod::direct;
  HeightSolver solver(topo, fixed, o);
  solver.factorize(r);
  VertexData<double> z1, z2 = solver.solve(F, z_fixed);
  tbb::task_arena(1).execute([&] { z1 = solver.solve(F, z_fixed); });
  REQUIRE(z1 == z2);
  REQUIRE(solver.solve(F, z_fixed) == z2);
  // the oracle: the free-vertex system assembled here, solved by Eigen
  std::vector<int> slot(m * m, -1);
  int n = 0;
  for (int v = 0; v < m * m; ++v)
    if (!fixed[v]) slot[v] = n++;
  std::vector<Eigen::Triplet<double>> t;
  Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
  for (int v = 0; v < m * m; ++v)
    if (slot[v] >= 0) b[slot[v]] = F[v];
  for (std::size_t e = 0; e < topo.edges.size(); ++e) {
    const auto [i, j] = topo.edges[e];
    const int a = slot[i], c = slot[j];
    if (a >= 0) t.emplace_back(a, a, r[e]);
    if (c >= 0) t.emplace_back(c, c, r[e]);
    if (a >= 0 && c >= 0) t.emplace_back(a, c, -r[e]), t.emplace_back(c, a, -r[e]);
    if (a >= 0 && c < 0) b[a] += r[e] * z_fixed[j];
    if (c >= 0 && a < 0) b[c] += r[e] * z_fixed[i];
  }
  Matrix A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  const Eigen::SimplicialLDLT<Matrix> f(A);
  REQUIRE(f.info() == Eigen::Success);
  REQUIRE(f.matrixL().nestedExpression().nonZeros() >= kLdltSplitMinEntries);  // split used
  const Eigen::VectorXd x = f.solve(b);
  double err = 0;
  for (int v = 0; v < m * m; ++v)
    err = std::max(err, std::abs(z2[v] - (slot[v] >= 0 ? x[slot[v]] : z_fixed[v])));
  INFO("max |z - Eigen| " << err << ", max |z| " << x.lpNorm<Eigen::Infinity>());
  REQUIRE(err <= 1e-12 * x.lpNorm<Eigen::Infinity>());
}
