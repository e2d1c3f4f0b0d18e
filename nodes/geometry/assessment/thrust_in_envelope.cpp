// Thrust within the envelope: the NLP (T1)-(T4) of thrust_in_envelope.hpp, its starting point
// from the pipeline (a height solve with the given weights, scaled to fit the target), and
// the evaluation of Ipopt's answer (network, thrust, hinges).
#include "geometry/assessment/thrust_in_envelope.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "geometry/assessment/envelope_rows.hpp"
#include "geometry/assessment/joint_continuation.hpp"
#include "geometry/assessment/reduced_best_fit.hpp"
#include "geometry/assessment/thrust_start.hpp"
#include "geometry/assessment/tributary_loads.hpp"
#include "geometry/loads/load_model.hpp"

namespace vaultgraph::geometry {

namespace {

const std::vector<std::pair<AssessmentObjective, std::string>> kObjectives{
    {AssessmentObjective::feasible, "feasible"},
    {AssessmentObjective::best_fit, "best_fit"},
    {AssessmentObjective::min_thrust, "min_thrust"},
    {AssessmentObjective::max_thrust, "max_thrust"},
    {AssessmentObjective::min_thickness, "min_thickness"}};
const std::vector<std::pair<SupportModel, std::string>> kSupportModels{
    {SupportModel::fixed, "fixed"}, {SupportModel::free, "free"}, {SupportModel::joint, "joint"}};
const std::vector<std::pair<SelfWeight, std::string>> kSelfWeights{
    {SelfWeight::vertex, "vertex"}, {SelfWeight::tributary, "tributary"}};

template <class E>
E enum_from(const std::vector<std::pair<E, std::string>>& names, const std::string& name,
            const std::string& what) {
  std::string valid;
  for (const auto& [value, text] : names) {
    if (text == name) return value;
    valid += (valid.empty() ? "'" : ", '") + text + "'";
  }
  throw GeometryError("unknown " + what + " '" + name + "' (valid: " + valid + ")");
}
template <class E>
std::string name_of(const std::vector<std::pair<E, std::string>>& names, E value) {
  for (const auto& [v, text] : names)
    if (v == value) return text;
  return "?";
}

/// One term c * x[var] (var = -1: the constant c) of a linear form multiplying r_e.
struct LinearTerm {
  double c;
  int var;
};

/// r_e for building monomials: the variable x[r(row)] (tied to the weights by the rows
/// (T2a)) with force_densities_as_variables, else r_e(w) = sum_v A_ev w_v + c0_e expanded.
struct ForceDensityRows {
  Eigen::SparseMatrix<double, Eigen::RowMajor> A;
  const Eigen::VectorXd* c0;
  const EdgeData<int>* row_of_edge;
  const ThrustProblem* layout;

  /// poly += r_e * (sum_k c_k x_k) * x[extra]   (extra = -1: no factor)
  void add_times(SparsePolynomial& poly, int e, std::initializer_list<LinearTerm> terms,
                 int extra = -1) const {
    const int row = (*row_of_edge)[e];
    if (row < 0) return;  // boundary edge between supports: r = 0
    for (const LinearTerm& t : terms) {
      if (layout->force_densities_as_variables) {
        poly.add(t.c, layout->r(row), t.var, extra);
        continue;
      }
      for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(A, row); it; ++it)
        poly.add(it.value() * t.c, layout->w(static_cast<int>(it.col())), t.var, extra);
      poly.add((*c0)[row] * t.c, t.var, extra);
    }
  }
};

/// The length of the shortest edge at vertex v.
double shortest_edge(const MeshTopology& topo, const VertexData<Point2>& p, int v) {
  double nearest = INFINITY;
  for (int j : topo.vertex_neighbors[v])
    nearest = std::min(nearest, (p[j] - p[v]).norm());
  return nearest;
}

/// Outward normals of the boundary loops (mesh on the left: outward = tangent turned right).
VertexData<Point2> outward_normals(const MeshTopology& topo, const VertexData<Point2>& p) {
  VertexData<Point2> normals(p.size(), Point2::Zero());
  for (const std::vector<int>& loop : boundary_loops(topo)) {
    const std::size_t m = loop.size();
    for (std::size_t k = 0; k < m; ++k) {
      const Point2 tangent = p[loop[(k + 1) % m]] - p[loop[(k + m - 1) % m]];
      normals[loop[k]] = Point2(tangent.y(), -tangent.x()).normalized();
    }
  }
  return normals;
}

}  // namespace

std::string to_string(AssessmentObjective o) {
  return name_of(kObjectives, o);
}
std::string to_string(SupportModel m) {
  return name_of(kSupportModels, m);
}
AssessmentObjective assessment_objective_from(const std::string& name) {
  return enum_from(kObjectives, name, "objective");
}
SupportModel support_model_from(const std::string& name) {
  return enum_from(kSupportModels, name, "support model");
}
std::string to_string(SelfWeight w) {
  return name_of(kSelfWeights, w);
}
SelfWeight self_weight_from(const std::string& name) {
  return enum_from(kSelfWeights, name, "self-weight model");
}

EdgeData<double> ThrustProblem::force_densities(const double* x) const {
  const Eigen::VectorXd r = star.A * Eigen::Map<const Eigen::VectorXd>(x, n) + star.c0;
  EdgeData<double> out(topology.num_edges(), 0.0);
  for (int e = 0; e < topology.num_edges(); ++e)
    if (star_row[e] >= 0) out[e] = r[star_row[e]];
  return out;
}

void ThrustProblem::start_force_densities_from_weights() {
  if (!force_densities_as_variables) return;
  const Eigen::VectorXd r = star.A * Eigen::Map<const Eigen::VectorXd>(nlp.x0.data(), n) + star.c0;
  for (int row = 0; row < static_cast<int>(r.size()); ++row)
    nlp.x0[this->r(row)] = std::max(r[row], nlp.x_lo[this->r(row)]);
}

double ThrustProblem::thrust(const double* x) const {
  const EdgeData<double> r = force_densities(x);
  const VertexData<Point2>& p = positions;
  double T = 0;
  for (int v : supports)
    for (std::size_t k = 0; k < topology.vertex_edges[v].size(); ++k) {
      const int e = topology.vertex_edges[v][k], j = topology.vertex_neighbors[v][k];
      T += r[e] * (p[v] - p[j]).dot(support_normals[v]);
    }
  return T;
}

ThrustProblem build_thrust_problem(const Triangulation& t, const Envelope& envelope,
                                   const ThrustInEnvelopeOptions& o) {
  const int n = static_cast<int>(t.points.size());
  const VertexData<Point2>& p = t.points;
  if (!(o.density > 0) || !std::isfinite(o.density))
    throw GeometryError("density must be finite and > 0");
  if (!(o.eps_relative >= 0) || !std::isfinite(o.eps_relative))
    throw GeometryError("eps must be finite and >= 0");
  if (!(o.s_min > 0 && o.s_min < o.s_max && std::isfinite(o.s_max)))
    throw GeometryError("thickness scale range must satisfy 0 < s_min < s_max");
  if (!o.target.empty() && static_cast<int>(o.target.size()) != n)
    throw GeometryError("target has " + std::to_string(o.target.size()) + " heights for " +
                        std::to_string(n) + " vertices");
  if (!o.unit_loads.empty() && static_cast<int>(o.unit_loads.size()) != n)
    throw GeometryError("loads have " + std::to_string(o.unit_loads.size()) + " values for " +
                        std::to_string(n) + " vertices");

  ThrustProblem P;
  P.n = n;
  P.positions = p;
  P.topology = build_topology(n, t.faces);
  P.star = hodge_star_linear(p, P.topology);
  P.star_row.assign(P.topology.num_edges(), -1);
  for (std::size_t row = 0; row < P.star.edges.size(); ++row)
    P.star_row[P.star.edges[row]] = static_cast<int>(row);
  VertexData<bool> hidden(n, false), fixed(n, false);
  for (int i = 0; i < n; ++i)
    hidden[i] = P.topology.isolated[i];
  for (int h : t.hidden)
    hidden[h] = true;
  for (int i = 0; i < n; ++i)  // no masonry there: no bounds, no load
    if (!hidden[i] && !envelope.contains(p[i]))
      throw GeometryError("vertex " + std::to_string(i) + " at " + format_point(p[i]) +
                          " lies outside the envelope's plan");
  for (int e = 0; e < P.topology.num_edges(); ++e)
    if (P.topology.is_boundary_edge(e))
      for (int v : P.topology.edges[e])
        if (!t.supported[v])
          throw GeometryError("vertex " + std::to_string(v) + " at " + format_point(p[v]) +
                              " is an unsupported boundary vertex: the thrust-in-envelope "
                              "solver needs every boundary vertex supported");
  const bool joint = o.supports == SupportModel::joint;
  const bool thrust_objective = o.objective == AssessmentObjective::min_thrust ||
                                o.objective == AssessmentObjective::max_thrust;
  const bool scale_free = o.objective == AssessmentObjective::min_thickness;
  P.support_normals = outward_normals(P.topology, p);
  P.free_height.assign(n, false);
  for (int i = 0; i < n; ++i) {
    fixed[i] = hidden[i] || t.supported[i];
    if (hidden[i]) continue;
    if (!t.supported[i]) {
      P.free_vertices.push_back(i);
      P.free_height[i] = true;
    } else {
      P.supports.push_back(i);
      P.free_height[i] = o.supports != SupportModel::fixed;
      if ((joint || thrust_objective) && !P.topology.on_boundary[i])
        throw GeometryError("support " + std::to_string(i) + " at " + format_point(p[i]) +
                            " is not on the boundary: the joint model and the thrust "
                            "objectives need the outward normal of a boundary support");
      // the continuation's first stage: (T4) with a_s = 0, the support at the springing
      if (joint && o.pin_springing_supports &&
          support_on_springing(envelope, p[i], P.support_normals[i],
                               shortest_edge(P.topology, p, i)))
        P.free_height[i] = false;
    }
  }
  if (P.free_vertices.empty()) throw GeometryError("no free vertex: nothing to assess");

  // loads f_i (T1): the self-weight lumped at the vertex over its plan one-ring area / 3
  // (Eq. A5), or integrated against its hat function (Eq. A7; supports get their share)
  P.unit_loads.assign(n, 0.0);
  const bool tributary = o.unit_loads.empty() && o.self_weight == SelfWeight::tributary;
  const VertexData<double> weight =
      tributary ? tributary_self_weight(p, t.faces, envelope, o.density, o.tributary_subdivisions)
                : plan_tributary_areas(p, t.faces);
  if (tributary)
    for (int v : P.supports)
      P.unit_loads[v] = weight[v];
  for (int i : P.free_vertices) {
    P.unit_loads[i] = !o.unit_loads.empty() ? o.unit_loads[i]
                      : tributary           ? weight[i]
                                  : envelope.weight_per_plan_area(p[i], 1.0, o.density) * weight[i];
    if (!std::isfinite(P.unit_loads[i]) || P.unit_loads[i] < 0)
      throw GeometryError("the load at vertex " + std::to_string(i) + " at " + format_point(p[i]) +
                          " is not finite and >= 0 (" + std::to_string(P.unit_loads[i]) + ")");
  }
  P.target.assign(n, 0.0);
  for (int i = 0; i < n; ++i)
    if (!hidden[i]) P.target[i] = o.target.empty() ? envelope.middle(p[i]) : o.target[i];

  // starting point: heights of the given weights (supports at the springing), the force
  // densities scaled by mu so that the heights fit the target best (least squares in 1/mu):
  // r(mu w + (1 - mu)|p|^2) = mu r(w) because r(|p|^2) = 0 (all weighted circumcentres at 0)
  const double z0 = envelope.springing_height();
  const EdgeData<double> r_given = P.force_densities(t.weights.data());
  HeightSolver solver(P.topology, fixed);
  solver.factorize(r_given);
  VertexData<double> z_fixed(n, 0.0);
  for (int v : P.supports)
    z_fixed[v] = z0;
  const VertexData<double> z_start = solver.solve(P.unit_loads, z_fixed);
  double num = 0, den = 0;
  for (int i : P.free_vertices) {
    num += (z_start[i] - z0) * (P.target[i] - z0);
    den += (z_start[i] - z0) * (z_start[i] - z0);
  }
  double k = den > 0 && num > 0 ? num / den : 1.0;
  // min_thickness: start feasible, in the thinnest envelope that contains the stretched
  // network (thrust_start.hpp), 5 % inside it; the loads are s f, so mu = s / k
  double s_start = 1.0;
  if (scale_free) {
    const StartScale fit = feasible_thickness_start(envelope, p, P.free_height, t.supported,
                                                    z_start, z0, k, o.s_min, o.s_max);
    k = fit.k;
    s_start = fit.s;
  }
  const double mu = s_start / k;
  double mean_r = 0;
  for (std::size_t row = 0; row < P.star.edges.size(); ++row)
    mean_r += mu * r_given[P.star.edges[row]];
  mean_r /= std::max<std::size_t>(1, P.star.edges.size());
  P.eps = o.eps_relative * mean_r;

  PolynomialNlp& nlp = P.nlp;
  P.force_densities_as_variables = o.force_densities_as_variables;
  nlp.num_variables =
      2 * n + 1 + (P.force_densities_as_variables ? static_cast<int>(P.star.edges.size()) : 0);
  nlp.x_lo.assign(nlp.num_variables, -PolynomialNlp::infinity);
  nlp.x_hi.assign(nlp.num_variables, PolynomialNlp::infinity);
  nlp.x0.assign(nlp.num_variables, 0.0);
  const auto fix = [&](int var, double value) {
    nlp.x_lo[var] = nlp.x_hi[var] = nlp.x0[var] = value;
  };
  for (int i = 0; i < n; ++i) {
    nlp.x0[P.w(i)] = mu * t.weights[i] + (1 - mu) * p[i].squaredNorm();
    nlp.x0[P.z(i)] = t.supported[i] ? z0 : z0 + k * (z_start[i] - z0);
    if (hidden[i]) {
      fix(P.w(i), nlp.x0[P.w(i)]);
      fix(P.z(i), 0.0);
    } else if (!P.free_height[i]) {
      fix(P.z(i), z0);
    } else if (!scale_free) {
      const EnvelopeBounds b = envelope.bounds(p[i], 1.0);
      nlp.x_lo[P.z(i)] = b.lo;
      nlp.x_hi[P.z(i)] = b.hi;
    }
  }
  // the weights are defined up to an affine function (Phi + a.x + b leaves r unchanged):
  // fix the three weights of one face
  for (int v : t.faces.front())
    fix(P.w(v), nlp.x0[P.w(v)]);
  if (scale_free) {
    nlp.x_lo[P.s()] = o.s_min;
    nlp.x_hi[P.s()] = o.s_max;
    nlp.x0[P.s()] = s_start;
  } else {
    fix(P.s(), 1.0);
  }
  // (T2) as variable bounds on the force densities, r_e >= eps
  if (P.force_densities_as_variables)
    for (std::size_t row = 0; row < P.star.edges.size(); ++row)
      nlp.x_lo[P.r(static_cast<int>(row))] = P.eps;
  P.start_force_densities_from_weights();

  const ForceDensityRows rows{P.star.A, &P.star.c0, &P.star_row, &P};
  const auto add_constraint = [&](SparsePolynomial&& g, double lo, double hi) {
    nlp.constraints.push_back(std::move(g));
    nlp.g_lo.push_back(lo);
    nlp.g_hi.push_back(hi);
  };
  // (T1)
  for (int i : P.free_vertices) {
    SparsePolynomial g;
    for (std::size_t a = 0; a < P.topology.vertex_edges[i].size(); ++a) {
      const int e = P.topology.vertex_edges[i][a], j = P.topology.vertex_neighbors[i][a];
      rows.add_times(g, e, {{1.0, P.z(i)}, {-1.0, P.z(j)}});
    }
    g.add(-P.unit_loads[i], P.s());
    add_constraint(std::move(g), 0.0, 0.0);
  }
  // (T2a) r_e - sum_v A_ev w_v = c0_e: the force densities are the weights' (Eq. 5); or
  // (T2) r_e(w) >= eps as rows
  for (std::size_t row = 0; row < P.star.edges.size(); ++row) {
    SparsePolynomial g;
    if (!P.force_densities_as_variables) {
      rows.add_times(g, P.star.edges[row], {{1.0, -1}});
      add_constraint(std::move(g), P.eps, PolynomialNlp::infinity);
      continue;
    }
    g.add(1.0, P.r(static_cast<int>(row)));
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(rows.A, row); it; ++it)
      g.add(-it.value(), P.w(static_cast<int>(it.col())));
    add_constraint(std::move(g), P.star.c0[row], P.star.c0[row]);
  }
  // (T3) as constraints when s is a variable (else variable bounds, above)
  if (scale_free) add_envelope_rows(nlp, envelope, p, P.free_height, P.z(0), P.s());
  // min_thickness: the objective s is O(1) while the barrier of the 2 n (T3) rows pushes s
  // up by ~ mu 2 n (their slacks are O(t) and so are their s-derivatives); scaled by 2 n,
  // s no longer runs to s_max while mu is large (1,027 vertices: 400+ -> 30 iterations)
  if (scale_free) nlp.objective_scale = std::max(1.0, static_cast<double>(nlp.num_univariate));
  // (T4)
  if (joint)
    for (int v : P.supports) {
      const double nearest = shortest_edge(P.topology, p, v);
      // pinned (the continuation's first stage): z_s = z0 meets (T4) for any V >= 0
      if (!P.free_height[v]) continue;
      if (!support_on_springing(envelope, p[v], P.support_normals[v], nearest)) continue;
      const double half_joint = half_joint_width(envelope, p[v], P.support_normals[v], nearest);
      SparsePolynomial moment, vertical;  // (z_s - z0) H.n  and  s a V
      for (std::size_t a = 0; a < P.topology.vertex_edges[v].size(); ++a) {
        const int e = P.topology.vertex_edges[v][a], j = P.topology.vertex_neighbors[v][a];
        const double d = (p[v] - p[j]).dot(P.support_normals[v]);
        rows.add_times(moment, e, {{d, P.z(v)}, {-z0 * d, -1}});
        rows.add_times(vertical, e, {{half_joint, P.z(j)}, {-half_joint, P.z(v)}}, P.s());
      }
      vertical.add(half_joint * P.unit_loads[v], P.s(), P.s());  // the support's own weight
      SparsePolynomial upper = moment, lower = moment;
      for (Monomial m : vertical.monomials) {
        upper.monomials.push_back({-m.c, m.v});
        lower.monomials.push_back(m);
      }
      add_constraint(std::move(upper), -PolynomialNlp::infinity, 0.0);
      add_constraint(std::move(lower), 0.0, PolynomialNlp::infinity);
    }

  // objective
  SparsePolynomial& f = nlp.objective;
  switch (o.objective) {
    case AssessmentObjective::feasible:
    case AssessmentObjective::best_fit:
      add_best_fit_objective(f, P.free_height, P.target, P.z(0));
      break;
    case AssessmentObjective::min_thrust:
    case AssessmentObjective::max_thrust: {
      const double sign = o.objective == AssessmentObjective::min_thrust ? 1.0 : -1.0;
      for (int v : P.supports)
        for (std::size_t a = 0; a < P.topology.vertex_edges[v].size(); ++a) {
          const int e = P.topology.vertex_edges[v][a], j = P.topology.vertex_neighbors[v][a];
          rows.add_times(f, e, {{sign * (p[v] - p[j]).dot(P.support_normals[v]), -1}});
        }
      break;
    }
    case AssessmentObjective::min_thickness:
      f.add(1.0, P.s());
      break;
  }
  return P;
}

ThrustAssessment solve_thrust_problem(const ThrustProblem& P, const Triangulation& t,
                                      const Envelope& envelope, const ThrustInEnvelopeOptions& o) {
  ThrustAssessment out;
  NlpSolution sol;
  if (o.best_fit_solver == BestFitSolver::reduced && reduced_best_fit_applies(P, o)) {
    ReducedBestFitSettings settings;
    settings.tolerance = o.ipopt.tolerance;
    settings.constraint_tolerance = o.ipopt.constraint_tolerance;
    settings.acceptable_tolerance = o.ipopt.acceptable_tolerance;
    settings.acceptable_iterations = o.ipopt.acceptable_iterations;
    sol = solve_reduced_best_fit(P, settings);
    out.solver = "reduced";
    if (!answer_is_feasible(sol)) {
      const int reduced_iterations = sol.iterations;
      sol = solve_with_ipopt(P.nlp, o.ipopt);
      sol.iterations += reduced_iterations;
      out.solver = "reduced, then ipopt";
    }
  } else {
    sol = solve_with_ipopt(P.nlp, o.ipopt);
  }
  out.objective = o.objective;
  out.supports = o.supports;
  out.status = sol.status;
  out.feasible = answer_is_feasible(sol);
  out.dual_infeasibility = sol.dual_infeasibility;
  out.complementarity = sol.complementarity;
  out.objective_value = sol.objective;
  out.iterations = sol.iterations;
  out.violation = sol.constraint_violation;
  out.eps = P.eps;
  const double* x = sol.x.data();
  out.thickness_scale = x[P.s()];
  out.gsf = o.objective == AssessmentObjective::min_thickness ? 1.0 / out.thickness_scale : 0.0;
  out.thrust = P.thrust(x);
  out.weights.assign(x, x + P.n);
  out.solution = sol.x;

  ThrustNetwork& net = out.network;
  const int n = P.n;
  net.vertices.resize(n);
  for (int i = 0; i < n; ++i)
    net.vertices[i] = Point3(t.points[i].x(), t.points[i].y(), x[P.z(i)]);
  net.faces = t.faces;
  net.edges = P.topology.edges;
  net.force_densities = P.force_densities(x);
  net.loads.assign(n, 0.0);
  for (int i : P.free_vertices)
    net.loads[i] = out.thickness_scale * P.unit_loads[i];
  net.supported = t.supported;
  net.hidden.assign(n, false);
  for (int i = 0; i < n; ++i)
    net.hidden[i] = P.topology.isolated[i];
  for (int h : t.hidden)
    net.hidden[h] = true;
  net.power_cell_areas.assign(n, 0.0);
  complete_equilibrium(net);

  // hinges: vertices within 1e-4 of the local thickness of the intrados or extrados
  find_hinges(envelope, t.points, P.free_height, x, P.z(0), out.thickness_scale,
              out.intrados_contacts, out.extrados_contacts);
  return out;
}

bool answer_is_feasible(const NlpSolution& sol) {
  return sol.solved() || sol.acceptable();
}

bool uses_joint_continuation(const ThrustInEnvelopeOptions& o) {
  return o.objective == AssessmentObjective::min_thickness && o.supports == SupportModel::joint &&
         o.joint_continuation && !o.pin_springing_supports;
}

ThrustAssessment keep_thinner(ThrustAssessment a, ThrustAssessment b) {
  std::vector<StartOutcome> starts = a.starts;
  for (const ThrustAssessment* x : {&a, &b})
    if (x->starts.empty())
      starts.push_back({x->start, x->status, x->thickness_scale, x->iterations});
  for (const StartOutcome& o : b.starts)
    starts.push_back(o);
  const int iterations = a.iterations + b.iterations;
  const bool take_b = b.feasible && (!a.feasible || b.thickness_scale < a.thickness_scale);
  ThrustAssessment out = take_b ? std::move(b) : std::move(a);
  out.starts = std::move(starts);
  out.iterations = iterations;
  return out;
}

namespace {
auto triangulation_builder(const Triangulation& t, const Envelope& envelope) {
  return [x = &t, env = &envelope](const ThrustInEnvelopeOptions& o) {
    return build_thrust_problem(*x, *env, o);
  };
}
auto triangulation_solver(const Triangulation& t, const Envelope& envelope) {
  return [x = &t, env = &envelope](const ThrustProblem& P, const ThrustInEnvelopeOptions& o) {
    return solve_thrust_problem(P, *x, *env, o);
  };
}
}  // namespace

ThrustAssessment continue_to_joint(const ThrustAssessment& pinned, const Triangulation& t,
                                   const Envelope& envelope,
                                   const ThrustInEnvelopeOptions& options) {
  return continue_from_pinned(pinned, options, triangulation_builder(t, envelope),
                              triangulation_solver(t, envelope));
}

ThrustAssessment assess_thrust_in_envelope(const Triangulation& t, const Envelope& envelope,
                                           const ThrustInEnvelopeOptions& options) {
  return solve_with_joint_continuation(options, triangulation_builder(t, envelope),
                                       triangulation_solver(t, envelope));
}

}  // namespace vaultgraph::geometry
