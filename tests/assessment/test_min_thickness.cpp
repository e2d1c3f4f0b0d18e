// The hemispherical dome's minimum thickness (issue 15's truths) and the objectives around it.
#include <catch2/catch.hpp>
#include <cmath>

#include "geometry/assessment/thrust_in_envelope.hpp"
#include "hemisphere_envelope.hpp"
#include "heyman_dome.hpp"
#include "sphere_dome.hpp"
#include "warm_start.hpp"

using namespace vaultgraph::geometry;
using fixtures::unit_hemisphere;

double t_min_over_R(const Triangulation& tri, SupportModel model) {
  ThrustInEnvelopeOptions o;
  o.objective = AssessmentObjective::min_thickness;
  o.supports = model;
  const ThrustAssessment a = assess_thrust_in_envelope(tri, *unit_hemisphere(0.1), o);
  REQUIRE(a.feasible);
  CHECK(a.gsf == Approx(1 / a.thickness_scale));
  return 0.1 * a.thickness_scale;
}

ThrustAssessment at_thickness(const Triangulation& tri, double t, AssessmentObjective objective,
                              SupportModel model = SupportModel::fixed) {
  ThrustInEnvelopeOptions o;
  o.objective = objective;
  o.supports = model;
  o.ipopt.max_iterations = 1000;
  return assess_thrust_in_envelope(tri, *unit_hemisphere(t), o);
}

TEST_CASE(
    "Hemispherical dome, supports fixed at the springing: t_min / R as the issue's prototype") {
  // prototype (dense SLSQP, same formulation): 0.086 on a triangulation of 127 vertices
  const Triangulation tri = fixtures::ring_dome_triangulation(1.0, 6, 0.3);
  const double t_min = t_min_over_R(tri, SupportModel::fixed);
  INFO("t_min / R = " << t_min);
  CHECK(t_min == Approx(0.086).epsilon(0.05));
}

TEST_CASE("Hemispherical dome, supports free within the shell at r = R: t_min / R ~ 0.020-0.024") {
  const Triangulation tri = fixtures::ring_dome_triangulation(1.0, 4, 0.3);  // 61 vertices
  const double t_min = t_min_over_R(tri, SupportModel::free);
  INFO("t_min / R = " << t_min);
  CHECK(t_min >= 0.019);
  CHECK(t_min <= 0.025);
}

TEST_CASE(
    "min_thickness agrees with a bisection on feasible (a second method) to 1 %, and "
    "feasible succeeds at +5 %, fails at -5 %, for every support model") {
  const Triangulation tri = fixtures::ring_dome_triangulation(1.0, 4, 0.3);  // 61 vertices
  for (const SupportModel model : {SupportModel::fixed, SupportModel::free, SupportModel::joint}) {
    INFO(to_string(model) << " supports");
    const double t_min = t_min_over_R(tri, model);
    const auto feasible_at = [&](double t) {
      return at_thickness(tri, t, AssessmentObjective::feasible, model).feasible;
    };
    CHECK(feasible_at(1.05 * t_min));
    const ThrustAssessment below =
        at_thickness(tri, 0.95 * t_min, AssessmentObjective::feasible, model);
    INFO("at 0.95 t_min: " << below.status << ", violation " << below.violation);
    CHECK_FALSE(below.feasible);
    double lo = 0.5 * t_min, hi = 2 * t_min;  // bisection: feasible(hi), not feasible(lo)
    REQUIRE(feasible_at(hi));
    REQUIRE_FALSE(feasible_at(lo));
    while (hi - lo > 0.002 * t_min) {
      const double mid = 0.5 * (lo + hi);
      (feasible_at(mid) ? hi : lo) = mid;
    }
    INFO("min_thickness " << t_min << ", bisection " << hi);
    CHECK(hi == Approx(t_min).epsilon(0.01));
  }
}

TEST_CASE("min and max thrust approach each other as t -> t_min") {
  const Triangulation tri = fixtures::ring_dome_triangulation(1.0, 4, 0.3);
  const double t_min = t_min_over_R(tri, SupportModel::fixed);
  double previous_gap = INFINITY;
  for (double factor : {2.0, 1.3, 1.05, 1.01}) {
    const ThrustAssessment lo = at_thickness(tri, factor * t_min, AssessmentObjective::min_thrust);
    const ThrustAssessment hi = at_thickness(tri, factor * t_min, AssessmentObjective::max_thrust);
    REQUIRE(lo.feasible);
    REQUIRE(hi.feasible);
    const double gap = (hi.thrust - lo.thrust) / hi.thrust;
    INFO("t = " << factor << " t_min: thrust " << lo.thrust << " .. " << hi.thrust);
    CHECK(gap >= 0);
    CHECK(gap < previous_gap);
    previous_gap = gap;
  }
  CHECK(previous_gap < 0.05);
}

TEST_CASE(
    "Joint model with tributary self-weight: t_min / R within 5 % of Heyman's (the oracle), "
    "below the vertex-lumped figure, the same from a second start (best_fit) to 1 %") {
  const Triangulation tri = fixtures::ring_dome_triangulation(1.0, 6, 0.3);  // 127 vertices
  ThrustInEnvelopeOptions o;
  o.objective = AssessmentObjective::min_thickness;
  o.supports = SupportModel::joint;
  o.self_weight = SelfWeight::tributary;
  const auto dome = unit_hemisphere(0.1);
  const ThrustAssessment a = assess_thrust_in_envelope(tri, *dome, o);
  const ThrustAssessment b = fixtures::min_thickness_from_best_fit(tri, *dome, o);
  REQUIRE(a.feasible);
  REQUIRE(b.feasible);
  const double t_min = 0.1 * a.thickness_scale, heyman = fixtures::heyman_dome_min_thickness();
  const double lumped = t_min_over_R(tri, SupportModel::joint);
  INFO("tributary " << t_min << ", second start " << 0.1 * b.thickness_scale << ", vertex-lumped "
                    << lumped << ", Heyman (oracle) " << heyman);
  CHECK(b.thickness_scale == Approx(a.thickness_scale).epsilon(0.01));
  CHECK(t_min == Approx(heyman).epsilon(0.05));  // measured 0.0448 vs 0.0435
  CHECK(t_min < 0.9 * lumped);                   // measured 0.0448 vs 0.0576
}

TEST_CASE("(T4) with tributary loads counts the support's own weight: s a (V_edges + s f_s)") {
  const Triangulation tri = fixtures::ring_dome_triangulation(1.0, 3, 0.3);
  const auto dome = unit_hemisphere(0.1);
  ThrustInEnvelopeOptions o;
  o.supports = SupportModel::joint;
  o.self_weight = SelfWeight::tributary;
  const ThrustProblem P = build_thrust_problem(tri, *dome, o);
  const std::vector<double>& x = P.nlp.x0;
  const EdgeData<double> r = P.force_densities(x.data());
  // (T4) rows follow (T1) and (T2), two per support: moment - s a V <= 0, moment + s a V >= 0
  const std::size_t first = P.free_vertices.size() + P.star.edges.size();
  REQUIRE(P.nlp.constraints.size() == first + 2 * P.supports.size());
  const double s = x[P.s()];
  for (std::size_t k = 0; k < P.supports.size(); ++k) {
    const int v = P.supports[k];
    double H = 0, V = 0;
    for (std::size_t a = 0; a < P.topology.vertex_edges[v].size(); ++a) {
      const int e = P.topology.vertex_edges[v][a], j = P.topology.vertex_neighbors[v][a];
      H += r[e] * (tri.points[v] - tri.points[j]).dot(P.support_normals[v]);
      V += r[e] * (x[P.z(j)] - x[P.z(v)]);
    }
    REQUIRE(P.unit_loads[v] > 0);  // the rim strip's share
    V += s * P.unit_loads[v];
    const double moment = x[P.z(v)] * H, half_joint = 0.05;  // t / 2, vertical middle surface
    CHECK(P.nlp.constraints[first + 2 * k].value(x.data(), {}) ==
          Approx(moment - s * half_joint * V).margin(1e-9));
    CHECK(P.nlp.constraints[first + 2 * k + 1].value(x.data(), {}) ==
          Approx(moment + s * half_joint * V).margin(1e-9));
  }
}
