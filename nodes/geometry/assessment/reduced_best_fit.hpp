// best_fit and feasible in the reduced space of the weights (issue 15; docs/assessment.md
// "best_fit in the reduced space"). With the loads fixed (s = 1; the envelope's self-weight
// does not depend on the heights) and no (T4), the heights of the free vertices are one
// height solve of the weights, so the NLP (T1)-(T3) becomes a problem in u = (w, z_S) (the
// free weights and, with free supports, the support heights):
//
//   (R1) z_F(u) = L_FF(r(w))^-1 (F - L_FS(r(w)) z_S)             (T1) held exactly
//   (R2) min  Phi_mu(u) = sum_k (z_k - target_k)^2 + AL(z) - mu sum_e log(r_e(w) - eps)
//   (R3) AL(z) = sum_k [max(0, nu+_k + rho (z_k - hi_k))^2 - nu+_k^2
//                     + max(0, nu-_k + rho (lo_k - z_k))^2 - nu-_k^2] / (2 rho)   (T3)
//   (R4) grad_w Phi = sum_e A_e,: [(z_i - z_j)(lam_i - lam_j) - mu / (r_e - eps)],
//        grad_zs Phi = g_s - sum_j r_sj lam_j,  L_FF lam = -g_F  (adjoint, g = dPhi/dz)
//
// (T2) r(w) >= eps is linear in w and kept by a primal-dual barrier (Ipopt's monotone mu
// rule and fraction to the boundary); (T3) by an augmented Lagrangian (R3) whose multipliers
// nu are updated when a barrier problem is solved. Each Newton step solves the lifted KKT
// system of (w, z, lam) with z eliminated (its Hessian is diagonal), a sparse symmetric
// system of #w + #F rows: Gauss-Newton while mu is large, then the exact Hessian of the
// Lagrangian (the bilinear w-z terms of (T1) with the adjoint lam) with Ipopt's inertia
// correction; every trial point is restored by (R1), so the line search is on Phi_mu itself.
// Experimental (not the default solver): Ipopt's optimum on 61 vertices, other KKT points
// above (docs/performance.md, "best_fit in the reduced space").
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "geometry/assessment/thrust_in_envelope.hpp"

namespace vaultgraph::geometry {

struct ReducedBestFitSettings {
  double tolerance = 1e-8;             ///< optimality error (Ipopt's tol, same scaling)
  double constraint_tolerance = 1e-9;  ///< (T3) violation, absolute
  int max_iterations = 500;
  /// rho of (R3) in units of the objective's curvature 2: from initial_penalty, times 10
  /// whenever a multiplier update did not halve the (T3) violation, up to max_penalty
  double initial_penalty = 10, max_penalty = 1e4;
  /// Ipopt's acceptable point (status solved_to_acceptable_level): the optimality error
  /// within acceptable_tolerance for acceptable_iterations iterations, (T3) within
  /// constraint_tolerance
  double acceptable_tolerance = 1e-6;
  int acceptable_iterations = 15;
  /// the exact Hessian of the Lagrangian once mu <= exact_below_mu (with inertia
  /// correction); Gauss-Newton before (the w-z cross terms dropped: no correction needed)
  bool exact_hessian = true;
  double exact_below_mu = 1e-5;
};

class ReducedBestFit;
NlpSolution solve_reduced_best_fit(const ThrustProblem& problem,
                                   const ReducedBestFitSettings& settings);

/// Whether the reduced method solves this problem: objective best_fit or feasible, supports
/// fixed or free (no (T4)), the thickness scale fixed.
bool reduced_best_fit_applies(const ThrustProblem& problem, const ThrustInEnvelopeOptions& o);

/// The reduced problem at one point, for the solver and its tests.
class ReducedBestFit {
 public:
  explicit ReducedBestFit(const ThrustProblem& problem);
  ~ReducedBestFit();
  ReducedBestFit(ReducedBestFit&&) noexcept;

  int num_independent() const;  ///< #u
  /// u of a point x in the problem's variable layout
  Eigen::VectorXd independent_of(const std::vector<double>& x) const;
  /// Sets u: r(w), a height solve (R1) and the adjoint; false when some r_e <= eps (outside
  /// the barrier's domain) or the height system is singular.
  bool evaluate(const Eigen::VectorXd& u);
  double objective() const;                         ///< sum (z - target)^2 at the last evaluate
  double merit(double mu) const;                    ///< Phi_mu (R2)
  Eigen::VectorXd merit_gradient(double mu) const;  ///< (R4)
  /// (T3) multipliers of (R3), per free height (upper, lower); zero at construction
  void set_bound_multipliers(const Eigen::VectorXd& upper, const Eigen::VectorXd& lower);
  double bound_violation() const;  ///< max (T3) violation at the last evaluate
  /// the point in the problem's layout (w, z, s = 1)
  std::vector<double> point() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
  friend NlpSolution solve_reduced_best_fit(const ThrustProblem&, const ReducedBestFitSettings&);
};

/// Solves best_fit / feasible from the problem's start. status "solved", or why it stopped
/// ("max_iterations", "line_search_failed", "inertia", "infeasible_start"); iterations are
/// Newton steps (one KKT factorization each, more when the inertia is corrected).
NlpSolution solve_reduced_best_fit(const ThrustProblem& problem);

}  // namespace vaultgraph::geometry
