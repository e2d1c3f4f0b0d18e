// UpLookingLdlt (the QP solver's sparse LDL^T in the space of the active rows) against exact
// identities: L D L^T rebuilds the matrix, solves leave a round-off residual, a singular matrix
// is reported, and the stored tree is L's (each column's first row is its parent).
#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <catch2/catch.hpp>
#include <random>
#include <vector>

#include "geometry/optimization/up_looking_ldlt.hpp"
#include "setups.hpp"

using vaultgraph::geometry::UpLookingLdlt;
using SpMat = Eigen::SparseMatrix<double>;

namespace {

// C's upper triangle by columns, as UpLookingLdlt takes it (rows of a column shuffled)
struct Upper {
  std::vector<int> p, i;
  std::vector<double> x;
};
Upper upper(const Eigen::MatrixXd& C, std::mt19937& rng) {
  Upper u;
  u.p.push_back(0);
  for (int k = 0; k < C.cols(); ++k) {
    std::vector<int> rows;
    for (int r = 0; r <= k; ++r)
      if (C(r, k) != 0) rows.push_back(r);
    std::shuffle(rows.begin(), rows.end(), rng);
    for (int r : rows)
      u.i.push_back(r), u.x.push_back(C(r, k));
    u.p.push_back(int(u.i.size()));
  }
  return u;
}

// G = A A^T + shift I for a mesh-like A (4 nonzeros per row on a k x k grid's cells)
Eigen::MatrixXd mesh_gram(int k, double shift, std::mt19937& rng) {
  std::vector<Eigen::Triplet<double>> t;
  const int row = setups::grid_cell_rows(k, rng, t);
  SpMat A(row, k * k);
  A.setFromTriplets(t.begin(), t.end());
  const Eigen::MatrixXd Ad(A);
  return Ad * Ad.transpose() + shift * Eigen::MatrixXd::Identity(row, row);
}

}  // namespace

TEST_CASE("qp: the up-looking sparse LDL^T rebuilds and solves SPD matrices", "[qp][ldlt]") {
  std::mt19937 rng(7);
  std::normal_distribution<double> N(0, 1);
  const int k = GENERATE(2, 5, 12);
  const Eigen::MatrixXd C = mesh_gram(k, 1e-3, rng);
  const int n = int(C.rows());
  const Upper u = upper(C, rng);
  UpLookingLdlt f;
  REQUIRE(f.factorize(n, u.p, u.i, u.x, 0.0, 1e-12));
  // L D L^T == C (L unit lower from the stored columns), and the tree is L's
  Eigen::MatrixXd L = Eigen::MatrixXd::Identity(n, n);
  for (int j = 0; j < n; ++j) {
    for (int p = f.Lp[j]; p < f.Lp[j + 1]; ++p) {
      L(f.Li[p], j) = f.Lx[p];
      if (p > f.Lp[j]) CHECK(f.Li[p] > f.Li[p - 1]);  // rows increase
    }
    CHECK(f.parent[j] == (f.Lp[j] < f.Lp[j + 1] ? f.Li[f.Lp[j]] : -1));
  }
  const Eigen::VectorXd D = Eigen::Map<const Eigen::VectorXd>(f.D.data(), n);
  const double scale = C.cwiseAbs().maxCoeff();
  CHECK((L * D.asDiagonal() * L.transpose() - C).cwiseAbs().maxCoeff() < 1e-12 * scale);
  // C^-1 b: a backward-stable solve's residual, |C x - b| ~ eps |C| |x|
  Eigen::VectorXd b(n), x(n);
  for (int i = 0; i < n; ++i)
    b[i] = N(rng);
  x = b;
  f.solve(x.data());
  CHECK((C * x - b).norm() <= 1e-14 * n * C.norm() * x.norm());
}

TEST_CASE("qp: the up-looking sparse LDL^T reports a singular matrix", "[qp][ldlt]") {
  std::mt19937 rng(3);
  // dependent rows: row 4 of A repeats row 1, so C = A A^T is singular
  Eigen::MatrixXd A = Eigen::MatrixXd::Random(6, 9);
  A.row(4) = A.row(1);
  const Eigen::MatrixXd C = A * A.transpose();
  const Upper u = upper(C, rng);
  UpLookingLdlt f;
  CHECK_FALSE(f.factorize(6, u.p, u.i, u.x, 0.0, 1e-12));
  // regularized, it factorizes (the Schur-complement method's G + delta I)
  const Eigen::MatrixXd Cd = C + 1e-6 * Eigen::MatrixXd::Identity(6, 6);
  const Upper ud = upper(Cd, rng);
  CHECK(f.factorize(6, ud.p, ud.i, ud.x, 1e-10));
  // an empty matrix is trivially fine
  CHECK(f.factorize(0, std::vector<int>{0}, {}, {}, 0.0));
}
