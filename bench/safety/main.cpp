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
#include "geometry/input/point_set.hpp"
#include "geometry/triangulation/triangulation.hpp"

using namespace vaultgraph::geometry;

int main(int argc, char** argv) {
  const int rings = argc > 1 ? std::stoi(argv[1]) : 18;
  const std::string objective = argc > 2 ? argv[2] : "min_thickness";
  const std::string model = argc > 3 ? argv[3] : "fixed";
  const double R = 5, t = 0.5;
  PointSet ps;
  ps.points.push_back(Point2::Zero());
  for (int k = 1; k <= rings; ++k)
    for (int a = 0; a < 6 * k; ++a) {
      const double phi = 2 * M_PI * (a + (k % 2) * 0.3) / (6 * k);
      ps.points.push_back(R * k / rings * Point2(std::cos(phi), std::sin(phi)));
    }
  const int n = static_cast<int>(ps.points.size());
  std::vector<int> outer;
  for (int i = n - 6 * rings; i < n; ++i)
    outer.push_back(i);
  ps.loops = {outer};
  ps.supported.assign(n, false);
  for (int i : outer)
    ps.supported[i] = true;
  ps.support_z.assign(n, 0.0);
  const Triangulation tri = regular_triangulation(ps, VertexData<double>(n, 0.0));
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
