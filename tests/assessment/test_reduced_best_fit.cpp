// The reduced best_fit method (reduced_best_fit.hpp) against independent truths: its merit's
// adjoint gradient (R4) against central finite differences of the merit (each difference a
// fresh height solve), its optimum against Ipopt's on the full NLP (T1)-(T3) over weights and
// heights.
#include <catch2/catch.hpp>
#include <cmath>

#include "geometry/assessment/reduced_best_fit.hpp"
#include "sphere_dome.hpp"

using namespace vaultgraph::geometry;

namespace {

ThrustInEnvelopeOptions dome_best_fit(SupportModel supports) {
  ThrustInEnvelopeOptions o;
  o.objective = AssessmentObjective::best_fit;
  o.supports = supports;
  o.density = 20;
  return o;
}

/// max over u of |analytic - central difference| / (1 + |analytic|)
double worst_gradient_error(ReducedBestFit& fit, const Eigen::VectorXd& u, double mu) {
  REQUIRE(fit.evaluate(u));
  const Eigen::VectorXd g = fit.merit_gradient(mu);
  double worst = 0;
  for (Eigen::Index k = 0; k < u.size(); ++k) {
    const double h = 1e-6 * std::max(1.0, std::abs(u[k]));
    Eigen::VectorXd up = u, down = u;
    up[k] += h;
    down[k] -= h;
    REQUIRE(fit.evaluate(up));
    const double fp = fit.merit(mu);
    REQUIRE(fit.evaluate(down));
    const double fd = (fp - fit.merit(mu)) / (2 * h);
    worst = std::max(worst, std::abs(g[k] - fd) / (1 + std::abs(g[k])));
  }
  return worst;
}

}  // namespace

TEST_CASE("reduced best_fit: the adjoint gradient (R4) matches finite differences") {
  const Triangulation t = fixtures::ring_dome_triangulation(5.0, 3, 0.3);
  const fixtures::SphereDome dome(5.0, 0.5);
  for (SupportModel supports : {SupportModel::fixed, SupportModel::free}) {
    const ThrustProblem P = build_thrust_problem(t, dome, dome_best_fit(supports));
    ReducedBestFit fit(P);
    const Eigen::VectorXd u = fit.independent_of(P.nlp.x0);
    // the start lies partly outside the envelope: the (T3) terms of (R3) are active; with
    // multipliers too
    REQUIRE(fit.evaluate(u));
    REQUIRE(fit.bound_violation() > 0);
    const int heights = static_cast<int>(P.free_vertices.size()) +
                        (supports == SupportModel::free ? static_cast<int>(P.supports.size()) : 0);
    CHECK(fit.num_independent() ==
          P.n - 3 + (supports == SupportModel::free ? static_cast<int>(P.supports.size()) : 0));
    INFO("supports " << to_string(supports));
    CHECK(worst_gradient_error(fit, u, 0.01) <= 1e-6);
    fit.set_bound_multipliers(Eigen::VectorXd::Constant(heights, 0.3),
                              Eigen::VectorXd::Constant(heights, 0.2));
    CHECK(worst_gradient_error(fit, u, 1e-4) <= 1e-6);
  }
}

TEST_CASE("reduced best_fit reaches Ipopt's optimum on the 61-vertex dome") {
  const Triangulation t = fixtures::ring_dome_triangulation(5.0, 4, 0.3);
  const fixtures::SphereDome dome(5.0, 0.5);
  ThrustInEnvelopeOptions o = dome_best_fit(SupportModel::fixed);
  const ThrustProblem P = build_thrust_problem(t, dome, o);
  const ThrustAssessment ipopt = solve_thrust_problem(P, t, dome, o);
  o.best_fit_solver = BestFitSolver::reduced;
  const ThrustAssessment reduced = solve_thrust_problem(P, t, dome, o);
  REQUIRE(ipopt.feasible);
  REQUIRE(reduced.solver == "reduced");  // no fallback to Ipopt
  REQUIRE(reduced.feasible);
  INFO("Ipopt " << ipopt.objective_value << " (" << ipopt.iterations << " iterations), reduced "
                << reduced.objective_value << " (" << reduced.iterations << ")");
  CHECK(std::abs(reduced.objective_value - ipopt.objective_value) <= 1e-6 * ipopt.objective_value);
  double worst = 0;
  for (int i : P.free_vertices)
    worst =
        std::max(worst, std::abs(reduced.network.vertices[i].z() - ipopt.network.vertices[i].z()));
  CHECK(worst <= 1e-4);
  // every constraint of the full NLP holds at the reduced answer
  CHECK(reduced.violation <= 1e-9);
  CHECK(reduced.network.residual_max <= 1e-9);
  double r_min = INFINITY;
  for (double r : reduced.network.force_densities)
    if (r != 0) r_min = std::min(r_min, r);
  CHECK(r_min >= P.eps * (1 - 1e-9));
}
