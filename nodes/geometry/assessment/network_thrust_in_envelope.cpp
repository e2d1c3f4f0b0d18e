// Thrust within the envelope for a given network: the NLP (Q1)-(Q3), (T3), (T4) of
// network_thrust_in_envelope.hpp over force densities, heights and the thickness scale, its
// starting point (the stored q, heights from a height solve scaled to fit the target) and the
// evaluation of Ipopt's answer.
#include "geometry/assessment/network_thrust_in_envelope.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "geometry/assessment/envelope_rows.hpp"
#include "geometry/assessment/joint_continuation.hpp"
#include "geometry/assessment/thrust_start.hpp"
#include "geometry/assessment/tributary_loads.hpp"

namespace vaultgraph::geometry {

namespace {

void check_options(const ThrustInEnvelopeOptions& o, int n) {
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
}

Point2 plan(const Point3& p) {
  return Point2(p.x(), p.y());
}

/// Outward normals at the boundary of the loaded faces: the fan triangles turned
/// counter-clockwise (polygon faces may come in either orientation), then each boundary loop
/// has the mesh on its left and outward is the tangent turned right.
VertexData<Point2> outward_normals(const PolygonNetwork& net, const VertexData<Point2>& p) {
  std::vector<Face> triangles = loaded_triangles(net);
  for (Face& f : triangles) {
    const Point2 a = p[f[1]] - p[f[0]], b = p[f[2]] - p[f[0]];
    if (a.x() * b.y() - a.y() * b.x() < 0) std::swap(f[1], f[2]);
  }
  VertexData<Point2> normals(p.size(), Point2::Zero());
  for (const std::vector<int>& loop : boundary_loops(static_cast<int>(p.size()), triangles)) {
    const std::size_t m = loop.size();
    for (std::size_t k = 0; k < m; ++k) {
      const Point2 tangent = p[loop[(k + 1) % m]] - p[loop[(k + m - 1) % m]];
      normals[loop[k]] = Point2(tangent.y(), -tangent.x()).normalized();
    }
  }
  return normals;
}

/// The length of the shortest edge at vertex v.
double shortest_edge(const NetworkThrustProblem& P, int v) {
  double nearest = INFINITY;
  for (const auto& [e, j] : P.incident[v])
    nearest = std::min(nearest, (P.positions[j] - P.positions[v]).norm());
  return nearest;
}

std::string vertex_name(int i, const Point2& p) {
  return "vertex " + std::to_string(i) + " at " + format_point(p);
}

/// (Q2) holds for q at every free vertex to 1e-9 of the largest |q_e| |p_i - p_j| there
/// (no horizontal point loads).
bool balanced_horizontally(const NetworkThrustProblem& P, const EdgeData<double>& q) {
  for (int i : P.free_vertices) {
    Point2 sum = Point2::Zero();
    double scale = 0;
    for (const auto& [e, j] : P.incident[i]) {
      sum += q[e] * (P.positions[i] - P.positions[j]);
      scale = std::max(scale, std::abs(q[e]) * (P.positions[i] - P.positions[j]).norm());
    }
    if (sum.norm() > 1e-9 * scale) return false;
  }
  return true;
}

}  // namespace

double NetworkThrustProblem::thrust(const double* x) const {
  double T = 0;
  for (int v : supports)
    for (const auto& [e, j] : incident[v])
      T += x[q(e)] * (positions[v] - positions[j]).dot(support_normals[v]);
  return T;
}

NetworkThrustProblem build_network_thrust_problem(const PolygonNetwork& net,
                                                  const Envelope& envelope,
                                                  const ThrustInEnvelopeOptions& o) {
  validate_polygon_network(net);
  const int n = static_cast<int>(net.vertices.size());
  const int m = static_cast<int>(net.edges.size());
  check_options(o, n);
  NetworkThrustProblem P;
  P.n = n;
  P.m = m;
  P.positions.resize(n);
  for (int i = 0; i < n; ++i)
    P.positions[i] = plan(net.vertices[i]);
  const VertexData<Point2>& p = P.positions;
  P.incident.resize(n);
  for (int e = 0; e < m; ++e) {
    P.incident[net.edges[e][0]].push_back({e, net.edges[e][1]});
    P.incident[net.edges[e][1]].push_back({e, net.edges[e][0]});
  }
  const bool joint = o.supports == SupportModel::joint;
  const bool thrust_objective = o.objective == AssessmentObjective::min_thrust ||
                                o.objective == AssessmentObjective::max_thrust;
  const bool scale_free = o.objective == AssessmentObjective::min_thickness;
  P.support_normals = outward_normals(net, p);
  P.free_height.assign(n, false);
  for (int i = 0; i < n; ++i) {
    if (P.incident[i].empty()) {
      if (net.supported[i]) continue;  // an unconnected support carries nothing
      throw GeometryError(vertex_name(i, p[i]) +
                          " is free but has no edge: it cannot be in equilibrium");
    }
    if (!net.supported[i]) {
      P.free_vertices.push_back(i);
      P.free_height[i] = true;
    } else {
      P.supports.push_back(i);
      P.free_height[i] = o.supports != SupportModel::fixed;
      // the continuation's first stage: (T4) with a_s = 0, the support at the springing
      if (joint && o.pin_springing_supports && P.support_normals[i] != Point2::Zero() &&
          support_on_springing(envelope, P.positions[i], P.support_normals[i], shortest_edge(P, i)))
        P.free_height[i] = false;
      if ((joint || thrust_objective) && P.support_normals[i] == Point2::Zero())
        throw GeometryError("support " + std::to_string(i) + " at " + format_point(p[i]) +
                            " is not on the boundary of the loaded faces: the joint model and "
                            "the thrust objectives need the outward normal of a boundary "
                            "support");
    }
    if (!envelope.contains(p[i]))
      throw GeometryError(vertex_name(i, p[i]) + " lies outside the envelope's plan");
  }
  if (P.free_vertices.empty()) throw GeometryError("no free vertex: nothing to assess");

  // loads (Q1): self-weight per plan area times the compas_tna tributary area in plan (Eq.
  // A5), or integrated against the hat functions of the loaded faces' fan triangles (Eq. A7;
  // supports get their share, which enters (T4) only)
  P.unit_loads.assign(n, 0.0);
  P.point_loads_z.assign(n, 0.0);
  const bool tributary = o.unit_loads.empty() && o.self_weight == SelfWeight::tributary;
  const VertexData<double> weight = tributary
                                        ? tributary_self_weight(p, loaded_triangles(net), envelope,
                                                                o.density, o.tributary_subdivisions)
                                        : compas_tributary_areas(net, VertexData<double>(n, 0.0));
  if (tributary)
    for (int v : P.supports)
      P.unit_loads[v] = weight[v];
  for (int i : P.free_vertices) {
    P.unit_loads[i] = !o.unit_loads.empty() ? o.unit_loads[i]
                      : tributary           ? weight[i]
                                  : envelope.weight_per_plan_area(p[i], 1.0, o.density) * weight[i];
    P.point_loads_z[i] = net.point_loads[i].z();
    if (!std::isfinite(P.unit_loads[i]) || P.unit_loads[i] < 0)
      throw GeometryError("the load at " + vertex_name(i, p[i]) + " is not finite and >= 0 (" +
                          std::to_string(P.unit_loads[i]) + ")");
  }
  P.target.assign(n, 0.0);
  for (int i = 0; i < n; ++i)
    P.target[i] = o.target.empty() ? envelope.middle(p[i]) : o.target[i];

  // starting point: heights of the stored q (non-positive ones raised to 1e-3 of the mean |q|)
  // with the supports at the springing, q scaled by 1 / k so that the heights z0 + k (z - z0)
  // fit the target best (least squares in k)
  const double z0 = envelope.springing_height();
  EdgeData<double> q_start = net.q;
  double mean_abs_q = 0;
  for (double q : net.q)
    mean_abs_q += std::abs(q);
  mean_abs_q = m > 0 && mean_abs_q > 0 ? mean_abs_q / m : 1.0;
  for (double& q : q_start)
    q = q > 0 ? q : 1e-3 * mean_abs_q;
  PolygonNetwork at_springing = net;
  for (int i = 0; i < n; ++i)
    if (net.supported[i]) at_springing.vertices[i].z() = z0;
  VertexData<double> F(n, 0.0);
  for (int i : P.free_vertices)
    F[i] = P.unit_loads[i] - P.point_loads_z[i];
  const ThrustNetwork start = solve_polygon_network(at_springing, q_start, F);
  double num = 0, den = 0;
  for (int i : P.free_vertices) {
    const double dz = start.vertices[i].z() - z0;
    num += dz * (P.target[i] - z0);
    den += dz * dz;
  }
  double k = den > 0 && num > 0 ? num / den : 1.0;
  // min_thickness: when the stored q balance horizontally (Q2), start feasible, as the
  // weights' formulation does (thrust_start.hpp): the stretch k whose heights fit the
  // thinnest envelope s0, s = 1.05 s0, q scaled by s / k (the loads are s f; point loads,
  // not scaled by s, make it only nearly balanced). A q out of balance (a designer's diagram
  // with q = 1) makes no feasible start: s starts at 1 (radial quads: the feasible-height
  // start ended locally infeasible there)
  double s_start = 1.0;
  const bool feasible_start = scale_free && balanced_horizontally(P, q_start);
  if (feasible_start) {
    VertexData<double> z_start(n, z0);
    for (int i = 0; i < n; ++i)
      z_start[i] = start.vertices[i].z();
    const StartScale fit = feasible_thickness_start(envelope, p, P.free_height, net.supported,
                                                    z_start, z0, k, o.s_min, o.s_max);
    k = fit.k;
    s_start = fit.s;
  }
  // (Q3) q >= 0, not eps (options.eps_relative is the triangulation's): at an unsupported
  // vertex on a free boundary edge horizontal equilibrium itself forces the inward q to 0
  P.eps = 0;

  PolynomialNlp& nlp = P.nlp;
  nlp.num_variables = m + n + 1;
  nlp.x_lo.assign(nlp.num_variables, -PolynomialNlp::infinity);
  nlp.x_hi.assign(nlp.num_variables, PolynomialNlp::infinity);
  nlp.x0.assign(nlp.num_variables, 0.0);
  const auto fix = [&](int var, double value) {
    nlp.x_lo[var] = nlp.x_hi[var] = nlp.x0[var] = value;
  };
  // (Q3)
  for (int e = 0; e < m; ++e) {
    if (net.supported[net.edges[e][0]] && net.supported[net.edges[e][1]]) {
      fix(P.q(e), 0.0);
      continue;
    }
    nlp.x_lo[P.q(e)] = P.eps;
    nlp.x0[P.q(e)] = s_start * q_start[e] / k;
  }
  for (int i = 0; i < n; ++i) {
    nlp.x0[P.z(i)] = net.supported[i] ? z0 : z0 + k * (start.vertices[i].z() - z0);
    if (!P.free_height[i]) {
      fix(P.z(i), net.supported[i] ? z0 : net.vertices[i].z());
    } else if (!scale_free) {
      const EnvelopeBounds b = envelope.bounds(p[i], 1.0);
      nlp.x_lo[P.z(i)] = b.lo;
      nlp.x_hi[P.z(i)] = b.hi;
    }
  }
  if (scale_free) {
    nlp.x_lo[P.s()] = o.s_min;
    nlp.x_hi[P.s()] = o.s_max;
    nlp.x0[P.s()] = s_start;
  } else {
    fix(P.s(), 1.0);
  }

  const auto add_constraint = [&](SparsePolynomial&& g, double lo, double hi) {
    nlp.constraints.push_back(std::move(g));
    nlp.g_lo.push_back(lo);
    nlp.g_hi.push_back(hi);
  };
  for (int i : P.free_vertices) {
    SparsePolynomial vertical, horizontal_x, horizontal_y;  // (Q1), (Q2)
    for (const auto& [e, j] : P.incident[i]) {
      vertical.add(1.0, P.q(e), P.z(i));
      vertical.add(-1.0, P.q(e), P.z(j));
      horizontal_x.add(p[i].x() - p[j].x(), P.q(e));
      horizontal_y.add(p[i].y() - p[j].y(), P.q(e));
    }
    vertical.add(-P.unit_loads[i], P.s());
    add_constraint(std::move(vertical), -P.point_loads_z[i], -P.point_loads_z[i]);
    add_constraint(std::move(horizontal_x), -net.point_loads[i].x(), -net.point_loads[i].x());
    add_constraint(std::move(horizontal_y), -net.point_loads[i].y(), -net.point_loads[i].y());
  }
  // (T3) as constraints when s is a variable (else variable bounds, above)
  if (scale_free) add_envelope_rows(nlp, envelope, p, P.free_height, P.z(0), P.s());
  // min_thickness from the feasible start: the objective s scaled by the number of (T3)
  // rows, as the weights' formulation does (thrust_in_envelope.cpp), else their barrier
  // drives s to s_max first (61-vertex triangulation: s = 10 after 3,000 iterations). Not
  // from s = 1 with unbalanced q (radial quads: locally infeasible with the scaling)
  if (feasible_start) nlp.objective_scale = std::max(1.0, static_cast<double>(nlp.num_univariate));
  // (T4): (z_s - z0) H.n - s a V <= 0 <= (z_s - z0) H.n + s a V, V = sum_j q_sj (z_j - z_s)
  // + s f_s (f_s: the support's own share, tributary loads only)
  if (joint)
    for (int v : P.supports) {
      const double nearest = shortest_edge(P, v);
      // pinned (the continuation's first stage): z_s = z0 meets (T4) for any V >= 0
      if (!P.free_height[v]) continue;
      if (!support_on_springing(envelope, p[v], P.support_normals[v], nearest)) continue;
      const double a = half_joint_width(envelope, p[v], P.support_normals[v], nearest);
      SparsePolynomial upper, lower;
      for (const auto& [e, j] : P.incident[v]) {
        const double d = (p[v] - p[j]).dot(P.support_normals[v]);
        for (SparsePolynomial* g2 : {&upper, &lower}) {
          g2->add(d, P.q(e), P.z(v));
          g2->add(-z0 * d, P.q(e));
        }
        const double sign[2] = {-1.0, 1.0};  // upper: - s a V, lower: + s a V
        SparsePolynomial* both[2] = {&upper, &lower};
        for (int b = 0; b < 2; ++b) {
          both[b]->add(sign[b] * a, P.q(e), P.z(j), P.s());
          both[b]->add(-sign[b] * a, P.q(e), P.z(v), P.s());
        }
      }
      upper.add(-a * P.unit_loads[v], P.s(), P.s());
      lower.add(a * P.unit_loads[v], P.s(), P.s());
      add_constraint(std::move(upper), -PolynomialNlp::infinity, 0.0);
      add_constraint(std::move(lower), 0.0, PolynomialNlp::infinity);
    }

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
        for (const auto& [e, j] : P.incident[v])
          f.add(sign * (p[v] - p[j]).dot(P.support_normals[v]), P.q(e));
      break;
    }
    case AssessmentObjective::min_thickness:
      f.add(1.0, P.s());
      break;
  }
  return P;
}

ThrustAssessment solve_network_thrust_problem(const NetworkThrustProblem& P,
                                              const PolygonNetwork& net, const Envelope& envelope,
                                              const ThrustInEnvelopeOptions& o) {
  const NlpSolution sol = solve_with_ipopt(P.nlp, o.ipopt);
  ThrustAssessment out;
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
  out.solution = sol.x;

  ThrustNetwork& result = out.network;
  const int n = P.n;
  result.vertices.resize(n);
  for (int i = 0; i < n; ++i)
    result.vertices[i] = Point3(P.positions[i].x(), P.positions[i].y(), x[P.z(i)]);
  result.faces = loaded_triangles(net);
  result.edges = net.edges;
  result.force_densities.assign(x, x + P.m);
  result.loads.assign(n, 0.0);
  for (int i : P.free_vertices)
    result.loads[i] = out.thickness_scale * P.unit_loads[i] - P.point_loads_z[i];
  result.supported = net.supported;
  result.hidden.assign(n, false);
  result.power_cell_areas.assign(n, 0.0);
  complete_equilibrium(result);

  // hinges: vertices within 1e-4 of the local thickness of the intrados or extrados
  find_hinges(envelope, P.positions, P.free_height, x, P.z(0), out.thickness_scale,
              out.intrados_contacts, out.extrados_contacts);
  return out;
}

namespace {
auto network_builder(const PolygonNetwork& net, const Envelope& envelope) {
  return [x = &net, env = &envelope](const ThrustInEnvelopeOptions& o) {
    return build_network_thrust_problem(*x, *env, o);
  };
}
auto network_solver(const PolygonNetwork& net, const Envelope& envelope) {
  return
      [x = &net, env = &envelope](const NetworkThrustProblem& P, const ThrustInEnvelopeOptions& o) {
        return solve_network_thrust_problem(P, *x, *env, o);
      };
}
}  // namespace

ThrustAssessment continue_network_to_joint(const ThrustAssessment& pinned,
                                           const PolygonNetwork& net, const Envelope& envelope,
                                           const ThrustInEnvelopeOptions& options) {
  return continue_from_pinned(pinned, options, network_builder(net, envelope),
                              network_solver(net, envelope));
}

ThrustAssessment assess_network_in_envelope(const PolygonNetwork& net, const Envelope& envelope,
                                            const ThrustInEnvelopeOptions& options) {
  return solve_with_joint_continuation(options, network_builder(net, envelope),
                                       network_solver(net, envelope));
}

}  // namespace vaultgraph::geometry
