// A nonlinear program whose objective and constraints are sparse polynomials with univariate
// terms (sparse_polynomial.hpp), and its solution by Ipopt (interior point, exact sparse
// Jacobian and Hessian of the Lagrangian):
//
//   min f(x)  s.t.  g_lo <= g(x) <= g_hi,  x_lo <= x <= x_hi
//
// The thrust-in-envelope problem (thrust_in_envelope.hpp) is built as one of these. Ipopt
// (coinor-libipopt-dev) is included only by polynomial_nlp.cpp.
#pragma once

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "geometry/assessment/sparse_polynomial.hpp"

namespace vaultgraph::geometry {

struct PolynomialNlp {
  int num_variables = 0;
  std::vector<double> x_lo, x_hi, x0;
  SparsePolynomial objective;
  std::vector<SparsePolynomial> constraints;
  std::vector<double> g_lo, g_hi;
  /// Fills the univariate functions' values and derivatives at x (called once per new x);
  /// may be empty when no term is univariate.
  std::function<void(const double* x, UnivariateValues&)> univariate;
  int num_univariate = 0;
  /// Ipopt's obj_scaling_factor: f is minimised as objective_scale * f (the same optimum);
  /// large when the objective is small next to the barrier terms of many inequalities
  double objective_scale = 1;

  static constexpr double infinity = std::numeric_limits<double>::infinity();
};

/// Dense-free evaluation of the NLP at x (for tests and reports): f, g, their derivatives.
struct NlpEvaluator {
  explicit NlpEvaluator(const PolynomialNlp& nlp);
  const PolynomialNlp& nlp;
  /// Jacobian pattern (row, col), row-major by constraint, and the Hessian's lower triangle.
  std::vector<int> jac_rows, jac_cols, hess_rows, hess_cols;
  std::vector<int> objective_slots;                ///< hessian_pairs() -> hess index
  std::vector<std::vector<int>> constraint_slots;  ///< per constraint
  std::vector<std::vector<int>> jac_index;  ///< per constraint: variable -> jac entry (sorted)
  std::vector<std::vector<int>> jac_vars;   ///< per constraint: its variables (sorted)

  UnivariateValues univariate_at(const double* x) const;
  double objective(const double* x, const UnivariateValues& u) const;
  void objective_gradient(const double* x, const UnivariateValues& u, double* grad) const;
  void constraints_at(const double* x, const UnivariateValues& u, double* g) const;
  void jacobian(const double* x, const UnivariateValues& u, double* values) const;
  void hessian(const double* x, const UnivariateValues& u, double obj_factor, const double* lambda,
               double* values) const;
};

struct IpoptSettings {
  double tolerance = 1e-8;             ///< Ipopt's tol (scaled NLP error)
  double constraint_tolerance = 1e-9;  ///< constr_viol_tol (absolute)
  int max_iterations = 3000;
  /// acceptable_tol and acceptable_iter (Ipopt's defaults): Ipopt stops at an "acceptable"
  /// point, status solved_to_acceptable_level, after this many iterations within it (and
  /// within constraint_tolerance: acceptable_constr_viol_tol is set to it)
  double acceptable_tolerance = 1e-6;
  int acceptable_iterations = 15;
  int print_level = 0;
};

struct NlpSolution {
  std::vector<double> x;
  double objective = 0;
  int iterations = 0;
  /// Ipopt's status: "solved", "solved_to_acceptable_level" (acceptable_tol met, not tol),
  /// "infeasible" (local infeasibility detected), "max_iterations", or another Ipopt return
  /// status name
  std::string status;
  double constraint_violation = 0;  ///< max violation of g and x bounds at x (unscaled)
  double dual_infeasibility = 0;    ///< at x, unscaled, max norm (Ipopt's optimality error
  double complementarity = 0;       ///< parts; 0 when Ipopt gave none)
  bool solved() const { return status == "solved"; }
  bool acceptable() const { return status == "solved_to_acceptable_level"; }
};

/// Solves the NLP with Ipopt from nlp.x0. Throws GeometryError when Ipopt cannot be set up.
NlpSolution solve_with_ipopt(const PolynomialNlp& nlp, const IpoptSettings& settings = {});

/// Max violation of the constraints and variable bounds of nlp at x.
double constraint_violation(const NlpEvaluator& eval, const std::vector<double>& x);

}  // namespace vaultgraph::geometry
