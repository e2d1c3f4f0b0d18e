// Imported networks assessed with their force densities as variables (issue 15; compas_tno's
// formulation, network_thrust_in_envelope.hpp) against independent truths: the hemispherical
// dome on a radial quad diagram against the dense prototype (16 meridians, 6 and 12
// hoops: 97 and 193 vertices) and against the same dome on a triangulation; the +-5 % sides
// of t_min; best fit to an exactly funicular paraboloid returned to round-off, with horizontal
// equilibrium recomputed here from the answer's q.
#include <catch2/catch.hpp>
#include <cmath>

#include "geometry/assessment/network_thrust_in_envelope.hpp"
#include "hemisphere_envelope.hpp"
#include "radial_quad_dome.hpp"
#include "sphere_dome.hpp"

using namespace vaultgraph::geometry;
using fixtures::unit_hemisphere;

namespace {

/// t_min / R of the unit hemisphere (nominal t = 0.1) on `net`; s0 > 0: Ipopt's starting s
/// instead of the problem's (feasible) start.
double t_min_over_R(const PolygonNetwork& net, SupportModel model, double s0 = 0) {
  ThrustInEnvelopeOptions o;
  o.objective = AssessmentObjective::min_thickness;
  o.supports = model;
  const auto dome = unit_hemisphere(0.1);
  NetworkThrustProblem P = build_network_thrust_problem(net, *dome, o);
  if (s0 > 0) P.nlp.x0[P.s()] = s0;
  const ThrustAssessment a = solve_network_thrust_problem(P, net, *dome, o);
  INFO(to_string(model) << ": " << a.status << " after " << a.iterations << " iterations");
  REQUIRE(a.feasible);
  CHECK(a.gsf == Approx(1 / a.thickness_scale));
  return 0.1 * a.thickness_scale;
}

/// max over free vertices of |sum_j q_ij (p_i - p_j)| (horizontal equilibrium, no
/// horizontal loads) and of |sum_j q_ij (z_i - z_j) - F_i|, from the network's own arrays
std::pair<double, double> equilibrium_residuals(const ThrustNetwork& net) {
  std::vector<Point3> sum(net.vertices.size(), Point3::Zero());
  for (std::size_t e = 0; e < net.edges.size(); ++e) {
    const int i = net.edges[e][0], j = net.edges[e][1];
    const Point3 d = net.force_densities[e] * (net.vertices[i] - net.vertices[j]);
    sum[i] += d;
    sum[j] -= d;
  }
  double horizontal = 0, vertical = 0;
  for (std::size_t i = 0; i < sum.size(); ++i)
    if (!net.supported[i]) {
      horizontal = std::max({horizontal, std::abs(sum[i].x()), std::abs(sum[i].y())});
      vertical = std::max(vertical, std::abs(sum[i].z() - net.loads[i]));
    }
  return {horizontal, vertical};
}

}  // namespace

TEST_CASE("Radial quad dome, supports fixed: t_min / R = 0.082 at 193 vertices (prototype)") {
  const PolygonNetwork quads = fixtures::radial_quad_dome(1.0, 12, 16);
  const double on_quads = t_min_over_R(quads, SupportModel::fixed);
  INFO("radial quads (193 vertices): t_min / R = " << on_quads);
  CHECK(on_quads == Approx(0.082).epsilon(0.02));
  // the same dome on a triangulation (the weights' formulation, 127 vertices): close
  ThrustInEnvelopeOptions o;
  o.objective = AssessmentObjective::min_thickness;
  o.supports = SupportModel::fixed;
  const ThrustAssessment tri = assess_thrust_in_envelope(
      fixtures::ring_dome_triangulation(1.0, 6, 0.3), *unit_hemisphere(0.1), o);
  REQUIRE(tri.feasible);
  INFO("ring triangulation (127 vertices): t_min / R = " << 0.1 * tri.thickness_scale);
  CHECK(on_quads == Approx(0.1 * tri.thickness_scale).epsilon(0.1));
}

TEST_CASE("Radial quad dome, supports free: t_min / R = 0.021 at 193 vertices (prototype)") {
  // the free model is degenerate (docs/assessment.md): from s = 1 Ipopt stops at a
  // stationary point near s = 5; from s = 0.5 it finds the prototype's minimum
  const double t_min =
      t_min_over_R(fixtures::radial_quad_dome(1.0, 12, 16), SupportModel::free, 0.5);
  INFO("t_min / R = " << t_min);
  CHECK(t_min == Approx(0.021).epsilon(0.05));
}

TEST_CASE("Radial quad dome: feasible at +5 % of t_min, infeasible at -5 %") {
  const PolygonNetwork quads = fixtures::radial_quad_dome(1.0, 6, 16);
  const double t_min = t_min_over_R(quads, SupportModel::fixed);
  const auto feasible_at = [&](double t) {
    ThrustInEnvelopeOptions o;
    o.objective = AssessmentObjective::feasible;
    o.supports = SupportModel::fixed;
    o.ipopt.max_iterations = 1000;
    return assess_network_in_envelope(quads, *unit_hemisphere(t), o);
  };
  const ThrustAssessment above = feasible_at(1.05 * t_min);
  CHECK(above.feasible);
  CHECK(equilibrium_residuals(above.network).first <= 1e-8);
  CHECK(equilibrium_residuals(above.network).second <= 1e-8);
  const ThrustAssessment below = feasible_at(0.95 * t_min);
  INFO("below: " << below.status << ", violation " << below.violation);
  CHECK_FALSE(below.feasible);
  CHECK(below.violation > 1e-6);
}

TEST_CASE("Network best_fit returns an exactly funicular paraboloid to round-off") {
  // a 9 x 9 grid of spacing d over [-1, 1]^2, boundary supported; with one q on every edge,
  // z = h (1 - |p|^2 / R^2) has sum_j q (z_i - z_j) = 4 q h d^2 / R^2: funicular for loads
  // proportional to the plan areas d^2 (q = R^2 / (4 h) for F_i = A_i). Start: random q.
  const int k = 9;
  const double d = 2.0 / (k - 1), h = 0.4, R = 1.5;
  PolygonNetwork net;
  const auto id = [&](int a, int b) { return a * k + b; };
  for (int a = 0; a < k; ++a)
    for (int b = 0; b < k; ++b)
      net.vertices.push_back(Point3(-1 + a * d, -1 + b * d, 0));
  for (int a = 0; a + 1 < k; ++a)
    for (int b = 0; b + 1 < k; ++b)
      net.faces.push_back({id(a, b), id(a + 1, b), id(a + 1, b + 1), id(a, b + 1)});
  for (int a = 0; a < k; ++a)
    for (int b = 0; b < k; ++b) {
      if (a + 1 < k) net.edges.push_back({id(a, b), id(a + 1, b)});
      if (b + 1 < k) net.edges.push_back({id(a, b), id(a, b + 1)});
    }
  std::sort(net.edges.begin(), net.edges.end());
  const int n = k * k;
  net.face_loaded.assign(net.faces.size(), true);
  Uniform01 rng(5);
  for (std::size_t e = 0; e < net.edges.size(); ++e)
    net.q.push_back(rng(0.5, 1.5));
  net.supported.assign(n, false);
  for (int a = 0; a < k; ++a)
    for (int b = 0; b < k; ++b)
      net.supported[id(a, b)] = a == 0 || b == 0 || a == k - 1 || b == k - 1;
  net.thickness.assign(n, 1.0);
  net.point_loads.assign(n, Point3::Zero());
  ThrustInEnvelopeOptions o;
  o.objective = AssessmentObjective::best_fit;
  o.supports = SupportModel::free;
  o.ipopt.tolerance = 1e-12;
  for (int i = 0; i < n; ++i) {
    const Point3& p = net.vertices[i];
    o.target.push_back(h * (1 - (p.x() * p.x() + p.y() * p.y()) / (R * R)));
    o.unit_loads.push_back(d * d);
  }
  const ThrustAssessment a = assess_network_in_envelope(net, fixtures::BandEnvelope(-1, 1), o);
  REQUIRE(a.feasible);
  double worst = 0;
  for (int i = 0; i < n; ++i)
    worst = std::max(worst, std::abs(a.network.vertices[i].z() - o.target[i]));
  INFO("max |z - paraboloid| = " << worst << " after " << a.iterations << " iterations");
  CHECK(worst <= 1e-9);
  const auto [horizontal, vertical] = equilibrium_residuals(a.network);
  CHECK(horizontal <= 1e-10);
  CHECK(vertical <= 1e-10);
  for (double q : a.network.force_densities)
    CHECK(q >= -1e-12);
}
