// ldlt_solve_in_place (the height solver's triangular solves on SimplicialLDLT's factor). The
// truths: a known solution x* with b = A x*, and Eigen's own SimplicialLDLT::solve.
#include <catch2/catch.hpp>
#include <random>

#include "geometry/equilibrium/ldlt_solve.hpp"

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
}  // namespace

TEST_CASE("ldlt_solve_in_place solves A x = b: a known solution and Eigen's solve agree",
          "[geometry][solver]") {
  for (int m : {1, 2, 3, 7, 40}) {
    const Matrix A = grid_system(m, 11u + unsigned(m));
    const Eigen::SimplicialLDLT<Matrix> f(A);
    REQUIRE(f.info() == Eigen::Success);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1, 1);
    Eigen::VectorXd truth(A.rows());
    for (Eigen::Index i = 0; i < truth.size(); ++i)
      truth[i] = u(rng);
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
