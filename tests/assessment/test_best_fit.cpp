// best_fit against independent truths: a surface that is exactly funicular for its loads is
// returned to round-off (the cotan identity sum_j r_ij (|p_i|^2 - |p_j|^2) = -4 A_i with r the
// Delaunay *0 and A_i the Voronoi cell area: z = h (1 - |p - c|^2 / R^2) carries F_i =
// (4 h / R^2) A_i); and Ipopt's optimum of a non-funicular fit against a second method
// (variable projection: z(w) from a dense solve, Levenberg-Marquardt on w).
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>

#include "../geometry/fixtures.hpp"
#include "geometry/assessment/thrust_in_envelope.hpp"
#include "geometry/equilibrium/power_diagram.hpp"
#include "sphere_dome.hpp"

using namespace vaultgraph::geometry;

TEST_CASE("best_fit returns an exactly funicular paraboloid to round-off") {
  const PointSet ps = fixtures::jittered_square(9, 5);
  const Triangulation delaunay = regular_triangulation(ps, VertexData<double>(ps.size(), 0.0));
  const PowerDiagram voronoi = power_dual(delaunay);
  const double h = 0.3, R = 1.0, c = 4 * h / (R * R);
  ThrustInEnvelopeOptions o;
  o.objective = AssessmentObjective::best_fit;
  o.supports = SupportModel::free;  // the supports take the paraboloid's heights too
  o.unit_loads.resize(ps.size());
  o.target.resize(ps.size());
  for (int i = 0; i < ps.size(); ++i) {
    o.unit_loads[i] = c * voronoi.cell_areas[i];
    o.target[i] = h * (1 - (ps.points[i] - Point2(0.5, 0.5)).squaredNorm() / (R * R));
  }
  o.ipopt.tolerance = 1e-12;
  // start away from the answer: other weights (same connectivity)
  Triangulation t = delaunay;
  t.weights = fixtures::random_scaled_weights(ps, 1.0 / 8, 0.05, 11);
  const fixtures::BandEnvelope band(-1.0, 1.0);
  const ThrustAssessment a = assess_thrust_in_envelope(t, band, o);
  REQUIRE(a.feasible);
  double worst = 0;
  for (int i = 0; i < ps.size(); ++i)
    worst = std::max(worst, std::abs(a.network.vertices[i].z() - o.target[i]));
  INFO("max |z - paraboloid| = " << worst << " after " << a.iterations << " iterations");
  CHECK(worst <= 1e-9);
  CHECK(a.network.residual_max <= 1e-10);
}

namespace {

// Variable projection: heights of weights w (dense Laplacian of r(w) on the free vertices,
// supports at 0) and the fit residual z(w) - target on the free vertices.
struct Projection {
  const Triangulation& t;
  const MeshTopology& topo;
  const HodgeStarLinear& star;
  const VertexData<double>& f;
  const VertexData<double>& target;
  std::vector<int> free;
  Eigen::VectorXd residual(const Eigen::VectorXd& w) const {
    const Eigen::VectorXd r = star.A * w + star.c0;
    const int n = static_cast<int>(t.points.size());
    std::vector<int> index(n, -1);
    for (std::size_t k = 0; k < free.size(); ++k)
      index[free[k]] = static_cast<int>(k);
    Eigen::MatrixXd L = Eigen::MatrixXd::Zero(free.size(), free.size());
    Eigen::VectorXd b(free.size());
    for (std::size_t k = 0; k < free.size(); ++k)
      b[k] = f[free[k]];
    for (std::size_t row = 0; row < star.edges.size(); ++row) {
      const auto [i, j] = topo.edges[star.edges[row]];
      for (const auto& [a, bb] : {std::pair{i, j}, std::pair{j, i}})
        if (index[a] >= 0) {
          L(index[a], index[a]) += r[row];
          if (index[bb] >= 0) L(index[a], index[bb]) -= r[row];
        }
    }
    const Eigen::VectorXd z = L.ldlt().solve(b);
    Eigen::VectorXd res(free.size());
    for (std::size_t k = 0; k < free.size(); ++k)
      res[k] = z[k] - target[free[k]];
    return res;
  }
};

}  // namespace

TEST_CASE("best_fit: Ipopt's optimum agrees with variable projection + Levenberg-Marquardt") {
  // a target with a dip at the crown: fitting it exactly would need tension, so r >= eps is
  // active on some edges (without an active constraint any target is met exactly: #weights - 3
  // >= #free vertices)
  const Triangulation t = fixtures::ring_dome_triangulation(1.0, 3, 0.3);
  const int n = static_cast<int>(t.points.size());
  ThrustInEnvelopeOptions o;
  o.objective = AssessmentObjective::best_fit;
  o.supports = SupportModel::fixed;
  o.unit_loads.assign(n, 0.0);
  o.target.assign(n, 0.0);
  for (int i = 0; i < n; ++i) {
    const Point2& p = t.points[i];
    o.unit_loads[i] = t.supported[i] ? 0.0 : 0.1 * (1 + 0.5 * p.x());
    o.target[i] = 0.4 * (1 - p.squaredNorm()) - 0.15 * std::exp(-8 * p.squaredNorm());
  }
  o.ipopt.tolerance = 1e-12;
  const fixtures::BandEnvelope band(-2.0, 2.0);
  const ThrustProblem P = build_thrust_problem(t, band, o);
  const ThrustAssessment a = solve_thrust_problem(P, t, band, o);
  REQUIRE(a.feasible);
  REQUIRE(a.objective_value > 1e-6);

  // second method: Ipopt's active set S = {rows with r <= 1.01 eps} held as equalities
  // r_S(w) = eps (w = w_p + N y, N a null-space basis), the rest by variable projection
  // (z(w) from a dense solve) and Levenberg-Marquardt on y from the pipeline's start
  const auto r = a.network.force_densities;
  std::vector<int> active;
  for (std::size_t row = 0; row < P.star.edges.size(); ++row)
    if (r[P.star.edges[row]] <= 1.01 * P.eps) active.push_back(static_cast<int>(row));
  INFO(active.size() << " active r >= eps rows");
  REQUIRE(!active.empty());
  const Eigen::MatrixXd Adense = Eigen::MatrixXd(P.star.A);
  Eigen::MatrixXd C(active.size(), n);
  Eigen::VectorXd d(active.size());
  for (std::size_t k = 0; k < active.size(); ++k) {
    C.row(k) = Adense.row(active[k]);
    d[k] = P.eps - P.star.c0[active[k]];
  }
  Eigen::VectorXd w0(n);
  for (int i = 0; i < n; ++i)
    w0[i] = P.nlp.x0[P.w(i)];
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(C, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const int rank =
      static_cast<int>((svd.singularValues().array() > 1e-10 * svd.singularValues()(0)).count());
  const Eigen::MatrixXd N = svd.matrixV().rightCols(n - rank);
  // the particular solution nearest the start
  const Eigen::VectorXd wp = w0 + svd.solve(d - C * w0);
  Projection proj{t, P.topology, P.star, P.unit_loads, o.target, P.free_vertices};
  Eigen::VectorXd y = Eigen::VectorXd::Zero(N.cols());
  double lambda = 1e-3;
  Eigen::VectorXd res = proj.residual(wp + N * y);
  for (int it = 0; it < 500; ++it) {
    Eigen::MatrixXd J(res.size(), N.cols());
    for (int k = 0; k < N.cols(); ++k) {
      Eigen::VectorXd yp = y, ym = y;
      const double h = 1e-7;
      yp[k] += h;
      ym[k] -= h;
      J.col(k) = (proj.residual(wp + N * yp) - proj.residual(wp + N * ym)) / (2 * h);
    }
    const Eigen::MatrixXd H = J.transpose() * J;
    const Eigen::VectorXd g = J.transpose() * res;
    if (g.norm() < 1e-14) break;
    Eigen::MatrixXd damped = H;
    damped.diagonal().array() += lambda * (H.diagonal().array() + 1e-12);
    const Eigen::VectorXd step = damped.ldlt().solve(-g);
    const Eigen::VectorXd trial = proj.residual(wp + N * (y + step));
    if (trial.squaredNorm() < res.squaredNorm()) {
      y += step;
      res = trial;
      lambda = std::max(lambda / 3, 1e-12);
    } else {
      lambda *= 4;
    }
  }
  const double lm_objective = res.squaredNorm();
  INFO("Ipopt " << a.objective_value << " (" << a.iterations << " iterations), LM "
                << lm_objective);
  CHECK(std::abs(a.objective_value - lm_objective) <= 1e-6 * lm_objective);
  double worst = 0;
  for (std::size_t k = 0; k < P.free_vertices.size(); ++k)
    worst = std::max(worst, std::abs(a.network.vertices[P.free_vertices[k]].z() -
                                     (res[k] + o.target[P.free_vertices[k]])));
  CHECK(worst <= 1e-5);
  // the rest of r stays feasible in the second solution
  const Eigen::VectorXd r2 = P.star.A * (wp + N * y) + P.star.c0;
  CHECK(r2.minCoeff() >= P.eps * (1 - 1e-6));
}
