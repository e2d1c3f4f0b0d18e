// Ipopt's acceptable point (status solved_to_acceptable_level, polynomial_nlp.hpp): reported
// as such, never as "solved". Its constraints are held to the requested constraint tolerance
// (acceptable_constr_viol_tol), so it counts as feasible: a network within the envelope. Forced
// here with a tolerance Ipopt cannot reach (1e-30): it then stops after acceptable_iterations
// iterations within acceptable_tolerance.
#include <algorithm>
#include <catch2/catch.hpp>

#include "geometry/assessment/thrust_in_envelope.hpp"
#include "hemisphere_envelope.hpp"
#include "sphere_dome.hpp"

using namespace vaultgraph::geometry;

namespace {
ThrustInEnvelopeOptions fixed_min_thickness() {
  ThrustInEnvelopeOptions o;
  o.objective = AssessmentObjective::min_thickness;
  o.supports = SupportModel::fixed;
  return o;
}
}  // namespace

TEST_CASE("An acceptable point is reported as solved_to_acceptable_level, with its tolerances") {
  const auto dome = fixtures::unit_hemisphere(0.1);
  const Triangulation tri = fixtures::ring_dome_triangulation(1.0, 4, 0.3);
  const ThrustAssessment solved = assess_thrust_in_envelope(tri, *dome, fixed_min_thickness());
  REQUIRE(solved.status == "solved");
  REQUIRE(solved.feasible);

  ThrustInEnvelopeOptions o = fixed_min_thickness();
  o.ipopt.tolerance = 1e-30;  // unreachable: Ipopt can only stop at the acceptable level
  o.ipopt.acceptable_iterations = 3;
  const ThrustAssessment acceptable = assess_thrust_in_envelope(tri, *dome, o);
  INFO("status " << acceptable.status << ", violation " << acceptable.violation << ", dual "
                 << acceptable.dual_infeasibility << ", complementarity "
                 << acceptable.complementarity << ", s = " << acceptable.thickness_scale);
  CHECK(acceptable.status == "solved_to_acceptable_level");
  // its constraints hold as a solved point's (acceptable_constr_viol_tol = constr_viol_tol):
  // a network within the envelope, up to Ipopt's bound relaxation (1e-8) as for solved
  CHECK(acceptable.violation <= std::max(2 * solved.violation, 1e-9));
  CHECK(acceptable.feasible);
  // the optimality reached is reported: small, within the acceptable level
  CHECK(acceptable.dual_infeasibility >= 0);
  CHECK(acceptable.complementarity >= 0);
  CHECK(acceptable.complementarity < 1e-3);
  // a feasible point of the same NLP: its s is no smaller than the minimum (to round-off)
  CHECK(acceptable.thickness_scale >= solved.thickness_scale * (1 - 1e-6));
  CHECK(acceptable.thickness_scale == Approx(solved.thickness_scale).epsilon(1e-2));

  // when the constraints cannot be met to the (unreachable) constraint tolerance there is no
  // acceptable point: Ipopt runs out of iterations, not feasible (Ipopt's default
  // acceptable_constr_viol_tol 0.01 would have accepted it)
  o.ipopt.constraint_tolerance = 1e-30;
  o.ipopt.max_iterations = 60;
  const ThrustAssessment loose = assess_thrust_in_envelope(tri, *dome, o);
  CHECK(loose.status != "solved_to_acceptable_level");
  CHECK_FALSE(loose.feasible);
}
