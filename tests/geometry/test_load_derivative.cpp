// The loads' derivative dF/dz along dz (Newton's step of the self-weight fixed point) against
// central finite differences of the loads themselves, and GMRES against a dense LU solve.
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "fixtures.hpp"
#include "geometry/equilibrium/gmres.hpp"
#include "geometry/equilibrium/height_solve.hpp"
#include "geometry/loads/load_model.hpp"

using namespace vaultgraph::geometry;
using namespace fixtures;

TEST_CASE("loads derivative: self-weight, surface pressure and fill match finite differences",
          "[geometry][loads][newton]") {
  const PointSet ps = jittered_square(9, 4, 6.0);
  const PowerDiagram d = power_dual(regular_triangulation(ps, constant_weights(ps.size(), 0.0)));
  LoadCase c;
  c.thickness = ScalarField::of(0.15);
  c.density = 18;
  c.surface_pressure = ScalarField::of(0.7);
  c.fill_density = 16;
  c.fill_level = 1.0;
  const LoadModel model{{c}};
  LoadMesh m;
  m.points = &d.triangulation.points;
  m.faces = &d.topology.faces;
  const ResolvedLoads L = resolve_loads(model, m);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  VertexData<double> z(ps.size()), dz(ps.size());
  for (int i = 0; i < ps.size(); ++i) {
    z[i] = 1.0 + 1.5 * u(rng);  // heights on both sides of the fill level
    if (std::abs(z[i] - 1.0) < 0.05) z[i] += 0.1;
    dz[i] = u(rng);
  }
  const VertexData<double> J = loads_derivative(L, m, z, dz);
  const double h = 1e-6;
  VertexData<double> zp = z, zm = z;
  for (int i = 0; i < ps.size(); ++i)
    zp[i] += h * dz[i], zm[i] -= h * dz[i];
  const VertexData<double> Fp = evaluate_loads(L, m, zp), Fm = evaluate_loads(L, m, zm);
  double largest = 0;
  for (double x : J)
    largest = std::max(largest, std::abs(x));
  REQUIRE(largest > 0.1);
  for (int i = 0; i < ps.size(); ++i) {
    INFO("vertex " << i);
    REQUIRE(std::abs(J[i] - (Fp[i] - Fm[i]) / (2 * h)) <= 1e-6 * largest);
  }
  // the same derivative as a map built once at z (what a Newton step applies per GMRES
  // iteration): the same bytes along dz, and linear, keeping nothing from the previous dz
  const auto Jz = loads_jacobian(L, m, z);
  VertexData<double> dz2(ps.size()), mixed(ps.size());
  for (int i = 0; i < ps.size(); ++i)
    dz2[i] = u(rng), mixed[i] = 2 * dz[i] - 3 * dz2[i];
  const VertexData<double> J2 = Jz(dz2), Jmixed = Jz(mixed);
  CHECK(Jz(dz) == J);
  CHECK(J2 == loads_derivative(L, m, z, dz2));
  for (int i = 0; i < ps.size(); ++i)
    REQUIRE(std::abs(Jmixed[i] - (2 * J[i] - 3 * J2[i])) <= 1e-12 * largest);
}

TEST_CASE("GMRES solves a nonsymmetric system like a dense LU", "[geometry][newton]") {
  const int n = 30;
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::MatrixXd A = 4 * Eigen::MatrixXd::Identity(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      A(i, j) += 0.5 * u(rng);
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i)
    b[i] = u(rng);
  const Eigen::VectorXd truth = A.partialPivLu().solve(b);
  const GmresResult x =
      gmres([&](const Eigen::VectorXd& v) { return Eigen::VectorXd(A * v); }, b, 1e-12, n);
  INFO(x.iterations << " iterations");
  REQUIRE(x.iterations <= n);
  REQUIRE((x.x - truth).norm() <= 1e-10 * truth.norm());
  REQUIRE((b - A * x.x).norm() <= 1e-11 * b.norm());
  // a budget of 3 products: the residual it reports is the true one
  const GmresResult short_run =
      gmres([&](const Eigen::VectorXd& v) { return Eigen::VectorXd(A * v); }, b, 1e-12, 3);
  REQUIRE(short_run.iterations == 3);
  REQUIRE(short_run.residual == Approx((b - A * short_run.x).norm() / b.norm()).epsilon(1e-9));
}
