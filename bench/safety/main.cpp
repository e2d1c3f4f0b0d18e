// Thrust-in-envelope benchmark (issue 15): the hemispherical dome (R = 5 m, t = 0.5 m, 20
// kN/m^3) on hexagonal ring triangulations of its plan (1 + 3 k (k + 1) vertices), objectives
// min_thickness and best_fit, each support model and self-weight model asked for; prints vertices,
// wall time, Ipopt iterations, status and t_min / R; min_thickness twice: from the pipeline's start
// and from the best_fit answer (tests/assessment/warm_start.hpp). Usage: bench_safety RINGS
// [objective] [model] [vertex|tributary] [eps_relative (1e-6)] [twist of the odd rings (0.3)].
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "geometry/assessment/parametric_envelopes.hpp"
#include "geometry/assessment/thrust_in_envelope.hpp"
#include "sphere_dome.hpp"
#include "warm_start.hpp"

using namespace vaultgraph::geometry;

int main(int argc, char** argv) {
  const int rings = argc > 1 ? std::stoi(argv[1]) : 18;
  const std::string objective = argc > 2 ? argv[2] : "min_thickness";
  const std::string model = argc > 3 ? argv[3] : "fixed";
  const std::string self_weight = argc > 4 ? argv[4] : "vertex";
  const double eps_relative = argc > 5 ? std::stod(argv[5]) : 1e-6;
  const double twist = argc > 6 ? std::stod(argv[6]) : 0.3;
  const double R = 5, t = 0.5;
  // the ring triangulation of the thrust-in-envelope tests (tests/assessment/sphere_dome.hpp)
  const Triangulation tri = fixtures::ring_dome_triangulation(R, rings, twist);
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
  o.self_weight = self_weight_from(self_weight);
  o.eps_relative = eps_relative;
  const auto report = [&](const char* start_name, const auto& solve) {
    const auto start = std::chrono::steady_clock::now();
    const ThrustAssessment a = solve();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf(
        "%d vertices  %s  %s supports, %s self-weight, %s start: %.3f s, %d Ipopt iterations, "
        "%s, s = %.5f (t/R = %.5f), objective %.6g\n",
        n, objective.c_str(), model.c_str(), self_weight.c_str(), start_name, seconds, a.iterations,
        a.status.c_str(), a.thickness_scale, a.thickness_scale * t / R, a.objective_value);
  };
  report("pipeline", [&] { return assess_thrust_in_envelope(tri, *dome, o); });
  // the second, independent solve: the same NLP started inside the envelope
  if (o.objective == AssessmentObjective::min_thickness)
    report("best_fit", [&] { return fixtures::min_thickness_from_best_fit(tri, *dome, o); });
  return 0;
}
