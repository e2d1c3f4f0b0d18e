// The second, independent solve of the hemisphere's minimum thickness (issue 15: "each agrees
// with a second, independent solve of the same problem to 1 %"): the force-density
// formulation (network_thrust_in_envelope.hpp, q and z the variables, horizontal equilibrium
// as rows, its own start) on the same triangulation as the weights' formulation
// (thrust_in_envelope.hpp, r(w) affine in the weights). For a planar triangulation the two
// feasible sets are the same (Maxwell-Cremona: tests/assessment/triangulated_network.hpp), so
// their optima must agree; the radial quad diagram's joint model against its fixed model
// (the (T4) half joint, which was 0 at the springing outline in the q formulation).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "geometry/assessment/network_thrust_in_envelope.hpp"
#include "hemisphere_envelope.hpp"
#include "radial_quad_dome.hpp"
#include "sphere_dome.hpp"
#include "triangulated_network.hpp"

using namespace vaultgraph::geometry;
using fixtures::unit_hemisphere;

namespace {

ThrustInEnvelopeOptions min_thickness(SupportModel supports, SelfWeight self_weight) {
  ThrustInEnvelopeOptions o;
  o.objective = AssessmentObjective::min_thickness;
  o.supports = supports;
  o.self_weight = self_weight;
  return o;
}

}  // namespace

TEST_CASE(
    "Hemisphere t_min: the weights' and the force densities' formulations agree to 1 % on "
    "ring triangulations of 61 and 127 vertices (fixed and joint, vertex and tributary loads)") {
  const auto dome = unit_hemisphere(0.1);
  for (int rings : {4, 6}) {
    const Triangulation tri = fixtures::ring_dome_triangulation(1.0, rings, 0.3);
    const PolygonNetwork net = fixtures::triangulated_network(tri);
    for (SupportModel supports : {SupportModel::fixed, SupportModel::joint})
      for (SelfWeight weight : {SelfWeight::vertex, SelfWeight::tributary}) {
        const ThrustInEnvelopeOptions o = min_thickness(supports, weight);
        const ThrustAssessment w = assess_thrust_in_envelope(tri, *dome, o);
        const ThrustAssessment q = assess_network_in_envelope(net, *dome, o);
        INFO(tri.points.size() << " vertices, " << to_string(supports) << " supports, "
                               << to_string(weight) << " self-weight: weights " << w.status
                               << " s = " << w.thickness_scale << ", force densities " << q.status
                               << " s = " << q.thickness_scale);
        REQUIRE(w.feasible);
        REQUIRE(q.feasible);
        CHECK(q.thickness_scale == Approx(w.thickness_scale).epsilon(0.01));
      }
  }
}

TEST_CASE(
    "Force densities: (T4) rows with the half joint t/2 at the springing and the "
    "support's own weight, evaluated by hand") {
  const PolygonNetwork net = fixtures::radial_quad_dome(1.0, 4, 12);
  const auto dome = unit_hemisphere(0.1);
  ThrustInEnvelopeOptions o = min_thickness(SupportModel::joint, SelfWeight::tributary);
  const NetworkThrustProblem P = build_network_thrust_problem(net, *dome, o);
  std::vector<double> x = P.nlp.x0;
  for (int v : P.supports)
    x[P.z(v)] = 0.01 * (1 + v % 3);  // supports off the springing: the moment is non-zero
  // (T4) rows are the last 2 per support: moment - s a V <= 0, moment + s a V >= 0
  const std::size_t first = P.nlp.constraints.size() - 2 * P.supports.size();
  const double s = x[P.s()], half_joint = 0.05;  // t / 2: the dome is vertical at r = R
  for (std::size_t k = 0; k < P.supports.size(); ++k) {
    const int v = P.supports[k];
    double H = 0, V = 0;
    for (const auto& [e, j] : P.incident[v]) {
      H += x[P.q(e)] * (P.positions[v] - P.positions[j]).dot(P.support_normals[v]);
      V += x[P.q(e)] * (x[P.z(j)] - x[P.z(v)]);
    }
    REQUIRE(P.unit_loads[v] > 0);  // the support's tributary share
    V += s * P.unit_loads[v];
    const double moment = x[P.z(v)] * H;
    CHECK(P.nlp.constraints[first + 2 * k].value(x.data(), {}) ==
          Approx(moment - s * half_joint * V).margin(1e-12));
    CHECK(P.nlp.constraints[first + 2 * k + 1].value(x.data(), {}) ==
          Approx(moment + s * half_joint * V).margin(1e-12));
  }
}

TEST_CASE("Radial quad dome: the joint model relaxes the fixed one (t_min well below)") {
  // before the half-joint fix a_s was 0 at every support on the springing outline and the
  // joint model gave exactly the fixed model's t_min (0.0758 = 0.0758 at 97 vertices)
  const PolygonNetwork quads = fixtures::radial_quad_dome(1.0, 6, 16);
  const auto dome = unit_hemisphere(0.1);
  const ThrustAssessment fixed = assess_network_in_envelope(
      quads, *dome, min_thickness(SupportModel::fixed, SelfWeight::vertex));
  const ThrustAssessment joint = assess_network_in_envelope(
      quads, *dome, min_thickness(SupportModel::joint, SelfWeight::vertex));
  INFO("fixed s = " << fixed.thickness_scale << " (" << fixed.status
                    << "), joint s = " << joint.thickness_scale << " (" << joint.status << ")");
  REQUIRE(fixed.feasible);
  REQUIRE(joint.feasible);
  CHECK(joint.thickness_scale < 0.8 * fixed.thickness_scale);
}

TEST_CASE(
    "Joint min_thickness by continuation: the first stage pins the supports on the springing "
    "(the fixed model on a dome), the answer is the thinner of both starts, between free and "
    "fixed") {
  const auto dome = unit_hemisphere(0.1);
  const Triangulation tri = fixtures::ring_dome_triangulation(1.0, 4, 0.3);
  ThrustInEnvelopeOptions pinned = min_thickness(SupportModel::joint, SelfWeight::tributary);
  pinned.pin_springing_supports = true;
  const ThrustProblem P = build_thrust_problem(tri, *dome, pinned);
  for (int v : P.supports) {  // every support of the hemisphere stands on the springing
    CHECK(P.nlp.x_lo[P.z(v)] == 0.0);
    CHECK(P.nlp.x_hi[P.z(v)] == 0.0);
  }
  const ThrustAssessment first = assess_thrust_in_envelope(tri, *dome, pinned);
  const ThrustAssessment fixed = assess_thrust_in_envelope(
      tri, *dome, min_thickness(SupportModel::fixed, SelfWeight::tributary));
  const ThrustAssessment free = assess_thrust_in_envelope(
      tri, *dome, min_thickness(SupportModel::free, SelfWeight::tributary));
  REQUIRE(first.feasible);
  REQUIRE(fixed.feasible);
  REQUIRE(free.feasible);
  CHECK(first.thickness_scale == Approx(fixed.thickness_scale).epsilon(1e-4));
  CHECK(first.starts.empty());  // the first stage alone is one solve

  const ThrustAssessment joint = assess_thrust_in_envelope(
      tri, *dome, min_thickness(SupportModel::joint, SelfWeight::tributary));
  REQUIRE(joint.feasible);
  REQUIRE(joint.starts.size() == 2);
  CHECK(joint.starts[0].start == "joint_continuation");
  CHECK(joint.starts[1].start == "pipeline");
  double thinnest = INFINITY;
  int iterations = 0;
  for (const StartOutcome& s : joint.starts) {
    if (s.status == "solved") thinnest = std::min(thinnest, s.thickness_scale);
    iterations += s.iterations;
  }
  CHECK(joint.thickness_scale == thinnest);
  CHECK(joint.iterations == iterations);
  // free ⊇ joint ⊇ fixed feasible sets: the optimum s orders the other way
  CHECK(joint.thickness_scale >= free.thickness_scale * (1 - 1e-6));
  CHECK(joint.thickness_scale <= fixed.thickness_scale * (1 + 1e-6));
}

TEST_CASE(
    "Joint min_thickness, the force densities' joint stage from the weights' pinned stage "
    "(bench/safety's q_from_pinned): agrees with the weights' continuation to 1 % at 127 "
    "vertices") {
  const auto dome = unit_hemisphere(0.1);
  const Triangulation tri = fixtures::ring_dome_triangulation(1.0, 6, 0.3);
  const ThrustInEnvelopeOptions o = min_thickness(SupportModel::joint, SelfWeight::tributary);
  const ThrustAssessment weights = assess_thrust_in_envelope(tri, *dome, o);
  const ThrustAssessment mixed = fixtures::network_joint_from_weights_pinned(tri, *dome, o);
  INFO("weights s = " << weights.thickness_scale << " (" << weights.start << "), mixed "
                      << mixed.status << " s = " << mixed.thickness_scale << " (" << mixed.start
                      << ")");
  REQUIRE(weights.feasible);
  REQUIRE(mixed.feasible);
  CHECK(mixed.start == "joint_continuation");  // the pinned stage solved and was continued
  CHECK(mixed.thickness_scale == Approx(weights.thickness_scale).epsilon(0.01));
  CHECK(mixed.weights.empty());  // the network formulation's answer: q, not weights
}
