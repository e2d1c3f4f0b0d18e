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
//                                             regular triangulation (the QPEdit constraints)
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
};

/// The assembled NLP and its variable layout: w_i = x[i], z_i = x[n + i], s = x[2n].
struct ThrustProblem {
  int n = 0;  ///< vertices
  int w(int i) const { return i; }
  int z(int i) const { return n + i; }
  int s() const { return 2 * n; }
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
};

/// Builds the NLP for triangulation t (its weights and a height solve give the start) inside
/// the envelope. Throws GeometryError: an unsupported boundary vertex (r on boundary edges of
/// unsupported segments is not affine in w), no free vertex, a support without an outward
/// normal for the joint model or the thrust objectives, bad options.
ThrustProblem build_thrust_problem(const Triangulation& t, const Envelope& envelope,
                                   const ThrustInEnvelopeOptions& options);

struct ThrustAssessment {
  AssessmentObjective objective = AssessmentObjective::feasible;
  SupportModel supports = SupportModel::joint;
  bool feasible = false;  ///< Ipopt converged to a point satisfying (T1)-(T4)
  std::string status;     ///< Ipopt's (polynomial_nlp.hpp)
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
};

/// Solves the problem (Ipopt from the problem's start) and evaluates the answer.
ThrustAssessment solve_thrust_problem(const ThrustProblem& problem, const Triangulation& t,
                                      const Envelope& envelope,
                                      const ThrustInEnvelopeOptions& options);
/// build + solve.
ThrustAssessment assess_thrust_in_envelope(const Triangulation& t, const Envelope& envelope,
                                           const ThrustInEnvelopeOptions& options);

}  // namespace vaultgraph::geometry
