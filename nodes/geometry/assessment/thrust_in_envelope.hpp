// Thrust within the envelope (issue 15; docs/assessment.md "Thrust within the envelope"):
// is there a compression-only thrust network in equilibrium with the self-weight that fits
// between intrados and extrados (Heyman's safe theorem)? One NLP over
//
//   w   the weights (connectivity fixed): r(w) = *1(w) = A w + c0, affine (paper Eq. 5)
//   z   the heights of the vertices (supports: fixed, or free, per SupportModel)
//   s   the thickness scale (a variable for min_thickness, else 1)
//
//   (T1) sum_j r_ij(w) (z_i - z_j) = s f_i     every free vertex i; f_i per SelfWeight:
//                                             vertex: weight_per_plan_area(p_i, 1, rho) * A_i,
//                                             A_i the plan one-ring area / 3 (Eq. A5 lumped);
//                                             tributary: Eq. A7 (tributary_loads.hpp)
//   (T2) r_e(w) >= eps                         every interior edge: compression AND a valid
//                                             regular triangulation (the QPEdit constraints);
//                                             force_densities_as_variables: r_e a variable
//                                             with the bound r_e >= eps and the linear row
//                                             (T2a) r_e = (A w + c0)_e
//   (T3) lo_i(s) <= z_i <= hi_i(s)             every vertex whose height is free
//   (T4) joint model, each support s: the reaction line through (p_s, z_s) meets the
//        springing plane within the joint: |(z_s - z_0) H_s.n_s| <= s a_s V_s, with
//        H_s = sum_j r_sj (p_s - p_j) (horizontal thrust on the support), V_s = sum_j r_sj
//        (z_j - z_s) + s f_s (its vertical part: the edges' and the support's own share of
//        the self-weight, tributary loads only), n_s the outward boundary normal, a_s = t_s/2 *
//        |grad z_m| / sqrt(1 + |grad z_m|^2) the half joint width in plan
//   objectives: feasible and best_fit  sum_i (z_i - target_i)^2 (target: the middle surface)
//               min_thrust / max_thrust  +- T, T = sum_s H_s.n_s (outward horizontal thrust)
//               min_thickness  s  (geometric safety factor GSF = 1 / s_min)
// Every function is a sparse polynomial (sparse_polynomial.hpp): exact derivatives.
#pragma once

#include <string>
#include <vector>

#include "geometry/assessment/envelope.hpp"
#include "geometry/assessment/polynomial_nlp.hpp"
#include "geometry/equilibrium/height_solve.hpp"
#include "geometry/equilibrium/hodge_star_linear.hpp"
#include "geometry/triangulation/mesh_topology.hpp"
#include "geometry/triangulation/triangulation.hpp"

namespace vaultgraph::geometry {

enum class AssessmentObjective { feasible, best_fit, min_thrust, max_thrust, min_thickness };
/// How the supports meet the ground (docs/assessment.md):
///  fixed  z_s = springing height (the thrust must leave through the middle of the joint);
///  free   z_s free within the shell's vertical extent above p_s (lo_s(s) <= z_s <= hi_s(s));
///  joint  free, and (T4): the reaction line meets the springing plane within the joint.
enum class SupportModel { fixed, free, joint };
/// How the self-weight reaches the vertices (docs/assessment.md, Eqs. A5, A7):
///  vertex     weight per plan area at the vertex times a third of its one-ring's plan area;
///             supports carry nothing (the prototype);
///  tributary  the middle surface's weight integrated against each vertex's hat function
///             (tributary_loads.hpp): exact total, and each support's share enters (T4).
enum class SelfWeight { vertex, tributary };
/// How best_fit and feasible are solved (docs/assessment.md "best_fit in the reduced space"):
///  ipopt    Ipopt on the full NLP (T1)-(T4) over weights and heights (the default);
///  reduced  with fixed or free supports, Newton in the reduced space of the weights
///           (reduced_best_fit.hpp), Ipopt from the same start when it does not solve;
///           with the joint model Ipopt. Experimental: it solves the 61-vertex dome, not
///           yet 217 vertices and above (docs/performance.md).
enum class BestFitSolver { ipopt, reduced };

std::string to_string(AssessmentObjective o);
std::string to_string(SupportModel m);
std::string to_string(SelfWeight w);
/// Throws GeometryError listing the valid names.
AssessmentObjective assessment_objective_from(const std::string& name);
SupportModel support_model_from(const std::string& name);
SelfWeight self_weight_from(const std::string& name);

struct ThrustInEnvelopeOptions {
  AssessmentObjective objective = AssessmentObjective::feasible;
  SupportModel supports = SupportModel::joint;
  double density = 1;  ///< kN/m^3 (f_i above)
  SelfWeight self_weight = SelfWeight::vertex;
  int tributary_subdivisions = 8;   ///< Eq. A7: each face cut into this squared triangles
  double eps_relative = 1e-6;       ///< eps in (T2) = eps_relative * mean r of the starting point
  double s_min = 1e-3, s_max = 10;  ///< range of s for min_thickness
  /// best_fit target heights per vertex (empty: the envelope's middle surface)
  VertexData<double> target;
  /// loads f_i per vertex instead of the envelope's self-weight (empty: self-weight); F = s f
  VertexData<double> unit_loads;
  IpoptSettings ipopt;
  /// min_thickness with the joint model: also solve by continuation in the joint
  /// (docs/assessment.md "Starting point"): first with the supports on the springing pinned
  /// at its height (a_s = 0 in (T4), the reaction through the joint's middle), then the joint
  /// model from that answer; the thinner of it and the pipeline's start is the answer. false:
  /// one solve from the pipeline's start (the fine radial diagrams' local minima with
  /// supports far up the shell, 16 x 64: t_min/R 0.0473 against the continuation's 0.0435).
  bool joint_continuation = true;
  /// The weights' formulation with the force densities r as variables: (T2) r >= eps a
  /// variable bound, the rows (T2a) r = A w + c0 (Eq. 5) instead of the 3n inequality rows
  /// (docs/performance.md, "Force densities as variables": measured faster for the free and
  /// joint models at 9,919 vertices, slower for fixed; Ipopt's acceptable point at tol 1e-30
  /// is not reached with it). Off by default.
  bool force_densities_as_variables = false;
  /// The continuation's first stage: the joint model with every support to which (T4)
  /// applies (support_on_springing, envelope_rows.hpp) pinned at the springing height, the
  /// others (on walls) free as in the joint model. Ignored by the other support models.
  bool pin_springing_supports = false;
  BestFitSolver best_fit_solver = BestFitSolver::ipopt;
};

/// Whether assess_thrust_in_envelope / assess_network_in_envelope solve by continuation.
bool uses_joint_continuation(const ThrustInEnvelopeOptions& options);

/// The assembled NLP and its variable layout: w_i = x[i], z_i = x[n + i], s = x[2n], and
/// with force_densities_as_variables the force density of star row k (edge star.edges[k])
/// r_k = x[2n + 1 + k], tied to the weights by the linear rows (T2a) r_k = (A w + c0)_k, so
/// that (T2) is a variable bound.
struct ThrustProblem {
  int n = 0;  ///< vertices
  bool force_densities_as_variables = false;
  int w(int i) const { return i; }
  int z(int i) const { return n + i; }
  int s() const { return 2 * n; }
  int r(int k) const { return 2 * n + 1 + k; }
  PolynomialNlp nlp;
  MeshTopology topology;
  HodgeStarLinear star;
  EdgeData<int> star_row;              ///< edge -> row of star, -1: boundary edge (r = 0)
  VertexData<double> unit_loads;       ///< f_i (0 on hidden vertices; on supports 0 unless
                                       ///< tributary: their share, which enters (T4) only)
  VertexData<Point2> support_normals;  ///< outward boundary normal at boundary supports
  VertexData<bool> free_height;        ///< z_i is a variable
  VertexData<double> target;           ///< best_fit target
  std::vector<int> free_vertices;      ///< the vertices of (T1)
  std::vector<int> supports;           ///< supported, not hidden
  VertexData<Point2> positions;
  double eps = 0;
  /// r(w) for every edge (0 on boundary edges)
  EdgeData<double> force_densities(const double* x) const;
  /// T(x) = sum_s H_s . n_s
  double thrust(const double* x) const;
  /// nlp.x0's force densities from its weights, r = A w + c0 (at least eps): after a caller
  /// sets the starting weights
  void start_force_densities_from_weights();
};

/// Builds the NLP for triangulation t (its weights and a height solve give the start) inside
/// the envelope. Throws GeometryError: an unsupported boundary vertex (r on boundary edges of
/// unsupported segments is not affine in w), no free vertex, a support without an outward
/// normal for the joint model or the thrust objectives, bad options.
ThrustProblem build_thrust_problem(const Triangulation& t, const Envelope& envelope,
                                   const ThrustInEnvelopeOptions& options);

/// One solve of a multi-start min_thickness (the joint model's continuation and direct start).
struct StartOutcome {
  std::string start;  ///< as ThrustAssessment::start
  std::string status;
  double thickness_scale = 0;
  int iterations = 0;
};

struct ThrustAssessment {
  AssessmentObjective objective = AssessmentObjective::feasible;
  SupportModel supports = SupportModel::joint;
  /// Ipopt converged to a point satisfying (T1)-(T4): status solved, or
  /// solved_to_acceptable_level (the constraints met to the same constraint_tolerance,
  /// optimal only to Ipopt's acceptable level: for min_thickness s is that of a network
  /// within the envelope, an upper bound of the minimum)
  bool feasible = false;
  std::string status;  ///< Ipopt's (polynomial_nlp.hpp) or the reduced method's
  /// "ipopt", "reduced" (reduced_best_fit.hpp), or "reduced, then ipopt" (the reduced method
  /// did not solve: its status in `status` is replaced by Ipopt's, the iterations summed)
  std::string solver = "ipopt";
  double dual_infeasibility = 0, complementarity = 0;  ///< Ipopt's optimality at the answer
  double objective_value = 0;
  double thrust = 0;           ///< T at the solution (kN for a density in kN/m^3)
  double thickness_scale = 1;  ///< s (min_thickness: s_min)
  double gsf = 0;              ///< 1 / s for min_thickness, else 0
  int iterations = 0;
  double violation = 0;  ///< max constraint violation at Ipopt's last point (the least
                         ///< violation when infeasible: the restoration phase minimises it)
  std::vector<int> intrados_contacts, extrados_contacts;  ///< hinge vertices (sorted)
  ThrustNetwork network;
  VertexData<double> weights;  ///< w at the solution (its force diagram: r = *1(w))
  double eps = 0;
  std::vector<double> solution;  ///< Ipopt's last point, in the problem's variable layout
  /// how the solve started: "pipeline" (the problem's own start), "joint_continuation"
  /// (from the pinned first stage's answer), or "pipeline (first stage STATUS)" when the
  /// continuation's first stage did not solve
  std::string start = "pipeline";
  /// the joint model's min_thickness: every start tried (the answer is the thinnest feasible)
  std::vector<StartOutcome> starts;
};

/// The thinner of two answers of the same min_thickness problem: the feasible one, or the
/// smaller s when both are (either is a network within the envelope, so the smaller s is the
/// better upper bound of t_min); both recorded in `starts`, the iterations summed.
ThrustAssessment keep_thinner(ThrustAssessment a, ThrustAssessment b);

/// Whether Ipopt's answer counts as feasible (ThrustAssessment::feasible): solved, or
/// acceptable (whose constraints polynomial_nlp.cpp holds to the same tolerance).
bool answer_is_feasible(const NlpSolution& solution);

/// Solves the problem (Ipopt from the problem's start) and evaluates the answer.
ThrustAssessment solve_thrust_problem(const ThrustProblem& problem, const Triangulation& t,
                                      const Envelope& envelope,
                                      const ThrustInEnvelopeOptions& options);
/// The continuation's second stage: the joint model of `options` (pin_springing_supports
/// false) started from `pinned`, the answer of its first stage (same variable layout), at s =
/// 1.05 s_pinned; from the problem's own start when `pinned` did not solve. The iterations
/// are both stages'.
ThrustAssessment continue_to_joint(const ThrustAssessment& pinned, const Triangulation& t,
                                   const Envelope& envelope,
                                   const ThrustInEnvelopeOptions& options);
/// build + solve. min_thickness with the joint model (uses_joint_continuation): two starts,
/// the continuation (both stages) and the problem's own start, and keep_thinner of them.
ThrustAssessment assess_thrust_in_envelope(const Triangulation& t, const Envelope& envelope,
                                           const ThrustInEnvelopeOptions& options);

}  // namespace vaultgraph::geometry
