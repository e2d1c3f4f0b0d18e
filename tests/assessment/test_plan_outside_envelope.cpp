// A plan that leaves the envelope is an error naming the vertex, for both formulations (the
// triangulation's weights and an imported network's q): outside the envelope's plan there is
// no masonry, so bounds and loads there would be silent garbage (a plan 10 m beside the dome
// was once reported "safe, t = 0 m, GSF 1000").
#include <catch2/catch.hpp>

#include "geometry/assessment/network_thrust_in_envelope.hpp"
#include "geometry/assessment/parametric_envelopes.hpp"
#include "geometry/assessment/thrust_in_envelope.hpp"
#include "radial_quad_dome.hpp"
#include "sphere_dome.hpp"

using namespace vaultgraph::geometry;
using Catch::Matchers::Contains;

namespace {
std::shared_ptr<const Envelope> dome(double radius) {
  DomeParams d;
  d.radius = d.rise = radius;
  d.thickness = 0.1;
  return make_dome_envelope(d);
}

Triangulation shifted(Triangulation t, const Point2& by) {
  for (Point2& p : t.points)
    p += by;
  return t;
}
}  // namespace

TEST_CASE("a triangulation beside the envelope is an error naming a vertex outside the plan") {
  const Triangulation tri = fixtures::ring_dome_triangulation(1.0, 3, 0.3);
  for (const AssessmentObjective objective :
       {AssessmentObjective::feasible, AssessmentObjective::min_thickness}) {
    ThrustInEnvelopeOptions o;
    o.objective = objective;
    CHECK_THROWS_WITH(assess_thrust_in_envelope(shifted(tri, Point2(10, 10)), *dome(1.0), o),
                      Contains("lies outside the envelope's plan") && Contains("vertex 0 at"));
  }
  // only the supported rim outside: a dome of radius 0.8 (plan r <= 0.85) under a plan of
  // radius 1
  ThrustInEnvelopeOptions o;
  CHECK_THROWS_WITH(assess_thrust_in_envelope(tri, *dome(0.8), o),
                    Contains("lies outside the envelope's plan"));
  // the same plan inside is accepted
  CHECK_NOTHROW(build_thrust_problem(tri, *dome(1.0), o));
}

TEST_CASE("an imported network beside the envelope is an error naming a vertex outside the plan") {
  PolygonNetwork net = fixtures::radial_quad_dome(1.0, 3, 8);
  ThrustInEnvelopeOptions o;
  CHECK_NOTHROW(build_network_thrust_problem(net, *dome(1.0), o));
  for (Point3& v : net.vertices)
    v.x() += 10;
  CHECK_THROWS_WITH(assess_network_in_envelope(net, *dome(1.0), o),
                    Contains("lies outside the envelope's plan"));
}
