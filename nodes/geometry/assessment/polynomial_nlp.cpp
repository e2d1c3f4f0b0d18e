// Evaluation of a PolynomialNlp and its solution by Ipopt's C++ interface (TNLP). The only
// translation unit that includes Ipopt (polynomial_nlp.hpp).
#include "geometry/assessment/polynomial_nlp.hpp"

#include <IpIpoptApplication.hpp>
#include <IpIpoptCalculatedQuantities.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <cmath>
#include <map>

#include "geometry/core/types.hpp"

namespace vaultgraph::geometry {

NlpEvaluator::NlpEvaluator(const PolynomialNlp& problem) : nlp(problem) {
  const int m = static_cast<int>(nlp.constraints.size());
  jac_vars.resize(m);
  jac_index.resize(m);
  for (int r = 0; r < m; ++r) {
    jac_vars[r] = nlp.constraints[r].variables();
    for (int v : jac_vars[r]) {
      jac_index[r].push_back(static_cast<int>(jac_rows.size()));
      jac_rows.push_back(r);
      jac_cols.push_back(v);
    }
  }
  // Hessian pattern: the union of every function's pairs, sorted (deterministic)
  std::vector<std::array<int, 2>> all;
  std::vector<std::array<int, 2>> objective_pairs = nlp.objective.hessian_pairs();
  std::vector<std::vector<std::array<int, 2>>> constraint_pairs(m);
  for (int r = 0; r < m; ++r)
    constraint_pairs[r] = nlp.constraints[r].hessian_pairs();
  for (const auto& p : objective_pairs)
    if (p[0] >= 0) all.push_back(p);
  for (const auto& pairs : constraint_pairs)
    for (const auto& p : pairs)
      if (p[0] >= 0) all.push_back(p);
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  for (const auto& p : all) {
    hess_rows.push_back(p[0]);
    hess_cols.push_back(p[1]);
  }
  const auto slot_of = [&](const std::array<int, 2>& p) {
    if (p[0] < 0) return -1;
    return static_cast<int>(std::lower_bound(all.begin(), all.end(), p) - all.begin());
  };
  for (const auto& p : objective_pairs)
    objective_slots.push_back(slot_of(p));
  constraint_slots.resize(m);
  for (int r = 0; r < m; ++r)
    for (const auto& p : constraint_pairs[r])
      constraint_slots[r].push_back(slot_of(p));
}

UnivariateValues NlpEvaluator::univariate_at(const double* x) const {
  UnivariateValues u(nlp.num_univariate, {0.0, 0.0, 0.0});
  if (nlp.univariate) nlp.univariate(x, u);
  return u;
}

double NlpEvaluator::objective(const double* x, const UnivariateValues& u) const {
  return nlp.objective.value(x, u);
}

void NlpEvaluator::objective_gradient(const double* x, const UnivariateValues& u,
                                      double* grad) const {
  std::fill(grad, grad + nlp.num_variables, 0.0);
  nlp.objective.add_gradient(x, u, 1.0, grad);
}

void NlpEvaluator::constraints_at(const double* x, const UnivariateValues& u, double* g) const {
  for (std::size_t r = 0; r < nlp.constraints.size(); ++r)
    g[r] = nlp.constraints[r].value(x, u);
}

void NlpEvaluator::jacobian(const double* x, const UnivariateValues& u, double* values) const {
  std::vector<double> dense(nlp.num_variables, 0.0);
  for (std::size_t r = 0; r < nlp.constraints.size(); ++r) {
    nlp.constraints[r].add_gradient(x, u, 1.0, dense.data());
    for (std::size_t k = 0; k < jac_vars[r].size(); ++k) {
      values[jac_index[r][k]] = dense[jac_vars[r][k]];
      dense[jac_vars[r][k]] = 0;
    }
  }
}

void NlpEvaluator::hessian(const double* x, const UnivariateValues& u, double obj_factor,
                           const double* lambda, double* values) const {
  std::fill(values, values + hess_rows.size(), 0.0);
  if (obj_factor != 0) nlp.objective.add_hessian(x, u, obj_factor, objective_slots.data(), values);
  for (std::size_t r = 0; r < nlp.constraints.size(); ++r)
    if (lambda[r] != 0)
      nlp.constraints[r].add_hessian(x, u, lambda[r], constraint_slots[r].data(), values);
}

double constraint_violation(const NlpEvaluator& eval, const std::vector<double>& x) {
  const PolynomialNlp& nlp = eval.nlp;
  const UnivariateValues u = eval.univariate_at(x.data());
  std::vector<double> g(nlp.constraints.size());
  eval.constraints_at(x.data(), u, g.data());
  double worst = 0;
  for (std::size_t r = 0; r < g.size(); ++r)
    worst = std::max({worst, nlp.g_lo[r] - g[r], g[r] - nlp.g_hi[r]});
  for (int k = 0; k < nlp.num_variables; ++k)
    worst = std::max({worst, nlp.x_lo[k] - x[k], x[k] - nlp.x_hi[k]});
  return worst;
}

namespace {

using Ipopt::Index;
using Ipopt::Number;

class PolynomialTnlp : public Ipopt::TNLP {
 public:
  PolynomialTnlp(const NlpEvaluator& eval, NlpSolution& out) : eval_(eval), out_(out) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = eval_.nlp.num_variables;
    m = static_cast<Index>(eval_.nlp.constraints.size());
    nnz_jac = static_cast<Index>(eval_.jac_rows.size());
    nnz_h = static_cast<Index>(eval_.hess_rows.size());
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    const PolynomialNlp& nlp = eval_.nlp;
    for (Index k = 0; k < n; ++k) {
      x_l[k] = bound(nlp.x_lo[k]);
      x_u[k] = bound(nlp.x_hi[k]);
    }
    for (Index r = 0; r < m; ++r) {
      g_l[r] = bound(nlp.g_lo[r]);
      g_u[r] = bound(nlp.g_hi[r]);
    }
    return true;
  }
  bool get_starting_point(Index n, bool, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    std::copy(eval_.nlp.x0.begin(), eval_.nlp.x0.begin() + n, x);
    return true;
  }
  bool eval_f(Index, const Number* x, bool new_x, Number& f) override {
    f = eval_.objective(x, at(x, new_x));
    return std::isfinite(f);
  }
  bool eval_grad_f(Index, const Number* x, bool new_x, Number* grad) override {
    eval_.objective_gradient(x, at(x, new_x), grad);
    return true;
  }
  bool eval_g(Index, const Number* x, bool new_x, Index, Number* g) override {
    eval_.constraints_at(x, at(x, new_x), g);
    return true;
  }
  bool eval_jac_g(Index, const Number* x, bool new_x, Index, Index nele, Index* rows, Index* cols,
                  Number* values) override {
    if (!values) return copy_pattern(eval_.jac_rows, eval_.jac_cols, nele, rows, cols);
    eval_.jacobian(x, at(x, new_x), values);
    return true;
  }
  bool eval_h(Index, const Number* x, bool new_x, Number obj_factor, Index, const Number* lambda,
              bool, Index nele, Index* rows, Index* cols, Number* values) override {
    if (!values) return copy_pattern(eval_.hess_rows, eval_.hess_cols, nele, rows, cols);
    eval_.hessian(x, at(x, new_x), obj_factor, lambda, values);
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number obj,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities* cq) override {
    out_.x.assign(x, x + n);
    out_.objective = obj;
    if (cq) {  // the optimality Ipopt reached, unscaled (max norms)
      out_.dual_infeasibility = cq->unscaled_curr_dual_infeasibility(Ipopt::NORM_MAX);
      out_.complementarity = cq->unscaled_curr_complementarity(0.0, Ipopt::NORM_MAX);
    }
    switch (status) {
      case Ipopt::SUCCESS:
        out_.status = "solved";
        break;
      case Ipopt::STOP_AT_ACCEPTABLE_POINT:  // met acceptable_tol, not tol (IpoptSettings)
        out_.status = "solved_to_acceptable_level";
        break;
      case Ipopt::LOCAL_INFEASIBILITY:
        out_.status = "infeasible";
        break;
      case Ipopt::MAXITER_EXCEEDED:
        out_.status = "max_iterations";
        break;
      case Ipopt::RESTORATION_FAILURE:
        out_.status = "restoration_failure";
        break;
      case Ipopt::ERROR_IN_STEP_COMPUTATION:
        out_.status = "error_in_step";
        break;
      case Ipopt::DIVERGING_ITERATES:
        out_.status = "diverging";
        break;
      default:
        out_.status = "ipopt_status_" + std::to_string(static_cast<int>(status));
    }
  }

 private:
  static bool copy_pattern(const std::vector<int>& r, const std::vector<int>& c, Index nele,
                           Index* rows, Index* cols) {
    for (Index k = 0; k < nele; ++k) {
      rows[k] = r[k];
      cols[k] = c[k];
    }
    return true;
  }
  static Number bound(double b) {  // Ipopt's default nlp_upper_bound_inf is 1e19
    return std::isinf(b) ? (b > 0 ? 2e19 : -2e19) : b;
  }
  const UnivariateValues& at(const Number* x, bool new_x) {
    if (new_x || !have_u_) {
      u_ = eval_.univariate_at(x);
      have_u_ = true;
    }
    return u_;
  }
  const NlpEvaluator& eval_;
  NlpSolution& out_;
  UnivariateValues u_;
  bool have_u_ = false;
};

}  // namespace

NlpSolution solve_with_ipopt(const PolynomialNlp& nlp, const IpoptSettings& settings) {
  const NlpEvaluator eval(nlp);
  NlpSolution out;
  Ipopt::SmartPtr<Ipopt::TNLP> tnlp = new PolynomialTnlp(eval, out);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", settings.print_level);
  app->Options()->SetStringValue("sb", "yes");
  // tol bounds Ipopt's *scaled* NLP error, whose dual infeasibility and complementarity grow
  // with obj_scaling_factor: scaled with it, the tolerance holds for the unscaled objective
  // (constr_viol_tol stays absolute). min_thickness at 9,919 vertices (scale 2 n = 19,838)
  // had s to 6 digits by iteration ~110 and then crawled for 260 more without meeting tol
  // unscaled; with it: 70 iterations (docs/performance.md)
  app->Options()->SetNumericValue("tol", settings.tolerance * std::max(1.0, nlp.objective_scale));
  app->Options()->SetNumericValue("constr_viol_tol", settings.constraint_tolerance);
  app->Options()->SetIntegerValue("max_iter", settings.max_iterations);
  app->Options()->SetNumericValue("acceptable_tol", settings.acceptable_tolerance);
  app->Options()->SetIntegerValue("acceptable_iter", settings.acceptable_iterations);
  // an acceptable point meets the constraints as a solved one does (Ipopt's default 0.01
  // would accept a network 1 cm outside the envelope): only its optimality is looser
  app->Options()->SetNumericValue("acceptable_constr_viol_tol", settings.constraint_tolerance);
  // MUMPS (the only linear solver of Debian's Ipopt 3.11) with the approximate minimum degree
  // ordering: 2.8x less time in the KKT solves than its automatic choice on the 1,027-vertex
  // dome (bench/safety; docs/performance.md)
  app->Options()->SetIntegerValue("mumps_pivot_order", 0);
  app->Options()->SetNumericValue("obj_scaling_factor", nlp.objective_scale);
  if (app->Initialize() != Ipopt::Solve_Succeeded)
    throw GeometryError("Ipopt could not be initialised");
  app->OptimizeTNLP(tnlp);
  if (out.x.empty()) throw GeometryError("Ipopt returned no solution (status " + out.status + ")");
  out.iterations = IsValid(app->Statistics()) ? app->Statistics()->IterationCount() : 0;
  out.constraint_violation = constraint_violation(eval, out.x);
  return out;
}

}  // namespace vaultgraph::geometry
