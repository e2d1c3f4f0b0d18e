// The stability domain [min_thrust, max_thrust] closes on the min_thickness answer (issue 15:
// "the min and max thrust approach each other as t -> t_min, and coincide at t_min"). An exact
// identity makes it testable: the min_thickness network N* (thrust T*, loads s* f) lies within
// the envelope of thickness t_min = s* t; with its force densities times k = t' / t_min it
// carries the loads of a vault of thickness t' >= t_min with the same heights, inside that
// vault's (larger, concentric) envelope, and the joint condition (T4) scales with it (H, V and
// the half joint all by k). So at every t' >= t_min
//     min_thrust(t') <= k T* <= max_thrust(t'),
// and both ends tend to k T* as t' -> t_min: the thrust range shrinks to the single network.
#include <catch2/catch.hpp>
#include <cmath>

#include "geometry/assessment/parametric_envelopes.hpp"
#include "geometry/assessment/thrust_in_envelope.hpp"
#include "sphere_dome.hpp"

using namespace vaultgraph::geometry;

namespace {
ThrustAssessment solve(const Triangulation& tri, double t, AssessmentObjective objective,
                       SupportModel model) {
  DomeParams d;
  d.radius = d.rise = 1;
  d.thickness = t;
  ThrustInEnvelopeOptions o;
  o.objective = objective;
  o.supports = model;
  o.ipopt.max_iterations = 1000;
  const ThrustAssessment a = assess_thrust_in_envelope(tri, *make_dome_envelope(d), o);
  INFO(to_string(objective) << " at t = " << t << ": " << a.status);
  REQUIRE(a.feasible);
  return a;
}
}  // namespace

TEST_CASE("min and max thrust bracket the min_thickness network's thrust and close on it") {
  const Triangulation tri = fixtures::ring_dome_triangulation(1.0, 4, 0.3);  // 61 vertices
  for (const SupportModel model : {SupportModel::fixed, SupportModel::joint}) {
    const ThrustAssessment thinnest = solve(tri, 0.1, AssessmentObjective::min_thickness, model);
    const double t_min = 0.1 * thinnest.thickness_scale;
    double previous = INFINITY;
    for (const double k : {1.3, 1.05, 1.01}) {
      const double t = k * t_min, reference = k * thinnest.thrust;
      const double lo = solve(tri, t, AssessmentObjective::min_thrust, model).thrust;
      const double hi = solve(tri, t, AssessmentObjective::max_thrust, model).thrust;
      INFO(to_string(model) << " supports, t = " << k << " t_min: thrust " << lo << " .. " << hi
                            << ", k T* = " << reference);
      CHECK(lo <= reference * (1 + 1e-6));
      CHECK(hi >= reference * (1 - 1e-6));
      const double range = (hi - lo) / reference;
      CHECK(range < previous);
      previous = range;
    }
    // at t = 1.01 t_min both ends lie within a few per cent of the one network
    INFO(to_string(model) << ": range at 1.01 t_min " << previous);
    CHECK(previous < 0.05);
  }
}
