// Exact derivatives of the thrust-in-envelope NLP: the sparse polynomials against hand
// derivatives, and the assembled problem's gradient, Jacobian and Hessian of the Lagrangian
// against central finite differences of its own values (every constraint family: (T1)
// equilibrium, (T2) r >= eps, (T3) envelope bounds in s, (T4) the joint constraint), and the
// same for the force-density formulation of imported networks ((Q1), (Q2)).
#include <catch2/catch.hpp>
#include <cmath>

#include "geometry/assessment/network_thrust_in_envelope.hpp"
#include "geometry/assessment/thrust_in_envelope.hpp"
#include "radial_quad_dome.hpp"
#include "sphere_dome.hpp"

using namespace vaultgraph::geometry;
using Catch::Matchers::WithinAbs;

TEST_CASE("SparsePolynomial: value, gradient and Hessian of c x0^2 x1 + x2^3 + univariate") {
  SparsePolynomial p;
  p.add(3.0, 0, 0, 1);                   // 3 x0^2 x1
  p.add(2.0, 2, 2, 2);                   // 2 x2^3
  p.add(-1.5, 1);                        // -1.5 x1
  p.add(4.0);                            // constant
  p.univariate.push_back({-2.0, 0, 2});  // -2 u(x2)
  const double x[3] = {1.5, -0.7, 2.0};
  const UnivariateValues u{{{5.0, 0.25, -3.0}}};
  CHECK_THAT(p.value(x, u), WithinAbs(3 * 2.25 * -0.7 + 2 * 8 - 1.5 * -0.7 + 4 - 10, 1e-14));
  double g[3] = {0, 0, 0};
  p.add_gradient(x, u, 1.0, g);
  CHECK_THAT(g[0], WithinAbs(6 * 1.5 * -0.7, 1e-14));
  CHECK_THAT(g[1], WithinAbs(3 * 2.25 - 1.5, 1e-14));
  CHECK_THAT(g[2], WithinAbs(6 * 4.0 - 2 * 0.25, 1e-14));
  // Hessian: H00 = 6 x1, H10 = 6 x0, H22 = 12 x2 - 2 u''
  const auto pairs = p.hessian_pairs();
  std::vector<int> slots;
  for (const auto& pr : pairs)
    slots.push_back(pr[0] < 0 ? -1
                              : (pr == std::array<int, 2>{0, 0}   ? 0
                                 : pr == std::array<int, 2>{1, 0} ? 1
                                                                  : 2));
  double H[3] = {0, 0, 0};
  p.add_hessian(x, u, 1.0, slots.data(), H);
  CHECK_THAT(H[0], WithinAbs(6 * -0.7, 1e-14));
  CHECK_THAT(H[1], WithinAbs(6 * 1.5, 1e-14));
  CHECK_THAT(H[2], WithinAbs(12 * 2.0 + 6.0, 1e-14));
}

namespace {

// Dense derivative check of an NLP at x against central differences of its values.
void check_derivatives(const PolynomialNlp& nlp, std::vector<double> x) {
  const NlpEvaluator eval(nlp);
  const int n = nlp.num_variables, m = static_cast<int>(nlp.constraints.size());
  Uniform01 rng(7);
  std::vector<double> lambda(m);
  for (double& l : lambda)
    l = rng(-1.0, 1.0);
  const auto lagrangian_gradient = [&](const std::vector<double>& at) {
    const UnivariateValues u = eval.univariate_at(at.data());
    std::vector<double> grad(n);
    eval.objective_gradient(at.data(), u, grad.data());
    for (int r = 0; r < m; ++r)
      nlp.constraints[r].add_gradient(at.data(), u, lambda[r], grad.data());
    return grad;
  };
  const UnivariateValues u = eval.univariate_at(x.data());
  std::vector<double> grad(n), jac(eval.jac_rows.size()), hess(eval.hess_rows.size());
  eval.objective_gradient(x.data(), u, grad.data());
  eval.jacobian(x.data(), u, jac.data());
  eval.hessian(x.data(), u, 1.0, lambda.data(), hess.data());
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(m, n), H = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t k = 0; k < jac.size(); ++k)
    J(eval.jac_rows[k], eval.jac_cols[k]) += jac[k];
  for (std::size_t k = 0; k < hess.size(); ++k) {
    H(eval.hess_rows[k], eval.hess_cols[k]) += hess[k];
    if (eval.hess_rows[k] != eval.hess_cols[k]) H(eval.hess_cols[k], eval.hess_rows[k]) += hess[k];
  }
  const std::vector<double> gradL = lagrangian_gradient(x);
  double worst_g = 0, worst_j = 0, worst_h = 0, scale_g = 1, scale_j = 1, scale_h = 1;
  for (int k = 0; k < n; ++k) {
    const double h = 1e-6 * std::max(1.0, std::abs(x[k]));
    std::vector<double> xp = x, xm = x;
    xp[k] += h;
    xm[k] -= h;
    const UnivariateValues up = eval.univariate_at(xp.data()), um = eval.univariate_at(xm.data());
    const double df = (eval.objective(xp.data(), up) - eval.objective(xm.data(), um)) / (2 * h);
    worst_g = std::max(worst_g, std::abs(df - grad[k]));
    scale_g = std::max(scale_g, std::abs(grad[k]));
    std::vector<double> gp(m), gm(m);
    eval.constraints_at(xp.data(), up, gp.data());
    eval.constraints_at(xm.data(), um, gm.data());
    for (int r = 0; r < m; ++r) {
      worst_j = std::max(worst_j, std::abs((gp[r] - gm[r]) / (2 * h) - J(r, k)));
      scale_j = std::max(scale_j, std::abs(J(r, k)));
    }
    const std::vector<double> Lp = lagrangian_gradient(xp), Lm = lagrangian_gradient(xm);
    for (int l = 0; l < n; ++l) {
      worst_h = std::max(worst_h, std::abs((Lp[l] - Lm[l]) / (2 * h) - H(l, k)));
      scale_h = std::max(scale_h, std::abs(H(l, k)));
    }
  }
  INFO("max |grad - FD| " << worst_g << ", |J - FD| " << worst_j << ", |H - FD| " << worst_h);
  CHECK(worst_g <= 1e-6 * scale_g);
  CHECK(worst_j <= 1e-6 * scale_j);
  CHECK(worst_h <= 1e-6 * scale_h);
}

std::vector<double> perturbed_start(const PolynomialNlp& nlp, double amount, std::uint64_t seed) {
  Uniform01 rng(seed);
  std::vector<double> x = nlp.x0;
  for (double& v : x)
    v += amount * rng(-1.0, 1.0);
  return x;
}

}  // namespace

TEST_CASE("Thrust-in-envelope NLP: gradient, Jacobian and Hessian match finite differences") {
  const Triangulation t = fixtures::ring_dome_triangulation(1.0, 3, 0.3);
  const fixtures::SphereDome dome(1.0, 0.1);
  for (const auto objective :
       {AssessmentObjective::best_fit, AssessmentObjective::min_thrust,
        AssessmentObjective::max_thrust, AssessmentObjective::min_thickness}) {
    for (const auto supports : {SupportModel::fixed, SupportModel::free, SupportModel::joint}) {
      ThrustInEnvelopeOptions o;
      o.objective = objective;
      o.supports = supports;
      const ThrustProblem P = build_thrust_problem(t, dome, o);
      INFO(to_string(objective) << ", " << to_string(supports) << " supports");
      std::vector<double> x = perturbed_start(P.nlp, 0.01, 3);
      x[P.s()] = 0.9;  // s away from the kinks of lo(s) at the vertices
      check_derivatives(P.nlp, x);
    }
  }
}

TEST_CASE("Network (q) thrust-in-envelope NLP: derivatives match finite differences") {
  const PolygonNetwork net = fixtures::radial_quad_dome(1.0, 3, 8, 0.7);
  const fixtures::SphereDome dome(1.0, 0.1);
  for (const auto objective :
       {AssessmentObjective::best_fit, AssessmentObjective::min_thrust,
        AssessmentObjective::max_thrust, AssessmentObjective::min_thickness}) {
    for (const auto supports : {SupportModel::fixed, SupportModel::free, SupportModel::joint}) {
      ThrustInEnvelopeOptions o;
      o.objective = objective;
      o.supports = supports;
      const NetworkThrustProblem P = build_network_thrust_problem(net, dome, o);
      INFO(to_string(objective) << ", " << to_string(supports) << " supports");
      std::vector<double> x = perturbed_start(P.nlp, 0.01, 3);
      x[P.s()] = 0.9;
      check_derivatives(P.nlp, x);
    }
  }
}
