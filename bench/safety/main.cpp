// Thrust-in-envelope benchmark (issue 15): the hemispherical dome (R = 5 m, t = 0.5 m, 20
// kN/m^3) on hexagonal ring triangulations of its plan (1 + 3 k (k + 1) vertices), objectives
// min_thickness and best_fit, each support model asked for; prints vertices, wall time,
// Ipopt iterations, status and t_min / R. Usage: bench_safety RINGS [objective] [model].
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "geometry/assessment/parametric_envelopes.hpp"
#include "geometry/assessment/thrust_in_envelope.hpp"
#include "sphere_dome.hpp"

using namespace vaultgraph::geometry;

int main(int argc, char** argv) {
  const int rings = argc > 1 ? std::stoi(argv[1]) : 18;
  const std::string objective = argc > 2 ? argv[2] : "min_thickness";
  const std::string model = argc > 3 ? argv[3] : "fixed";
  const double R = 5, t = 0.5;
  // the ring triangulation of the thrust-in-envelope tests (tests/assessment/sphere_dome.hpp)
  const Triangulation tri = fixtures::ring_dome_triangulation(R, rings, /*twist=*/0.3);
  const int n = static_cast<int>(tri.points.size());
  DomeParams d;
  d.radius = R;
  d.rise = R;
  d.thickness = t;
  const auto dome = make_dome_envelope(d);
  ThrustInEnvelopeOptions o;
  o.objective = assessment_objective_from(objective);
  o.supports = support_model_from(model);
  o.density = 20;
  const auto start = std::chrono::steady_clock::now();
  const ThrustAssessment a = assess_thrust_in_envelope(tri, *dome, o);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "%d vertices  %s  %s supports: %.3f s, %d Ipopt iterations, %s, s = %.5f "
      "(t/R = %.5f), objective %.6g\n",
      n, objective.c_str(), model.c_str(), seconds, a.iterations, a.status.c_str(),
      a.thickness_scale, a.thickness_scale * t / R, a.objective_value);
  return 0;
}
