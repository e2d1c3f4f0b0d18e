// Thrust-in-envelope benchmark (issue 15): the hemispherical dome (R = 5 m, t = 0.5 m, 20
// kN/m^3) on hexagonal ring triangulations of its plan (1 + 3 k (k + 1) vertices), objectives
// min_thickness and best_fit, each support model and self-weight model asked for; prints vertices,
// wall time, Ipopt iterations, status and t_min / R; min_thickness twice: from the pipeline's start
// and from the best_fit answer (tests/assessment/warm_start.hpp), and by the force-density
// formulation on the same triangulated network (a second method). Usage: bench_safety RINGS
// [objective] [model] [vertex|tributary] [eps_relative (1e-6)] [twist of the odd rings (0.3)];
// BENCH_ONE_START=1: the first solve only (for timing: no second start, no network (q));
// BENCH_REDUCED=1: best_fit / feasible by the reduced method (=only: without Ipopt after it);
// BENCH_ACTIVE=1: the counts of active (T2) rows and hinges of the answer;
// BENCH_SOLVES=pipeline,best_fit,q,q_from_pinned,q_from_answer,heyman: the solves to run, any of
// them (overrides both BENCH_ONE_START and BENCH_HEYMAN_START; e.g. BENCH_SOLVES=q times the second
// method alone); BENCH_R_VARIABLES=1: the weights' formulation with the force densities as
// variables (ThrustInEnvelopeOptions::force_densities_as_variables); BENCH_NO_CONTINUATION=1: the
// joint model's min_thickness in one solve per start, without the continuation
// (thrust_in_envelope.hpp).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "geometry/assessment/network_thrust_in_envelope.hpp"
#include "geometry/assessment/parametric_envelopes.hpp"
#include "geometry/assessment/reduced_best_fit.hpp"
#include "geometry/assessment/thrust_in_envelope.hpp"
#include "geometry/assessment/tributary_loads.hpp"
#include "heyman_dome.hpp"
#include "sphere_dome.hpp"
#include "triangulated_network.hpp"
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
  // meridians > 0: the radial diagram (tests/assessment/sphere_dome.hpp) instead
  const int meridians = argc > 7 ? std::stoi(argv[7]) : 0;
  const bool graded = argc > 8 && std::string(argv[8]) == "graded";
  const Triangulation tri = meridians > 0
                                ? fixtures::radial_dome_triangulation(R, rings, meridians, graded)
                                : fixtures::ring_dome_triangulation(R, rings, twist);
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
  o.joint_continuation = !std::getenv("BENCH_NO_CONTINUATION");  // one solve per start
  // best_fit / feasible: BENCH_REDUCED=1 solves by the reduced method (reduced_best_fit.hpp,
  // Ipopt when it does not solve), else Ipopt on the full NLP
  if (std::getenv("BENCH_REDUCED")) o.best_fit_solver = BestFitSolver::reduced;
  o.force_densities_as_variables = std::getenv("BENCH_R_VARIABLES") != nullptr;
  const auto report = [&](const char* start_name, const auto& solve) {
    const auto start = std::chrono::steady_clock::now();
    const ThrustAssessment a = solve();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf(
        "%d vertices  %s  %s supports, %s self-weight, %s start: %.3f s, %d Ipopt iterations, "
        "%s, s = %.5f (t/R = %.5f), objective %.10g, %s, solver %s\n",
        n, objective.c_str(), model.c_str(), self_weight.c_str(), start_name, seconds, a.iterations,
        a.status.c_str(), a.thickness_scale, a.thickness_scale * t / R, a.objective_value,
        a.start.c_str(), a.solver.c_str());
    // where the answer touches: support heights, the hinge rings (r / R, distinct to 1e-3)
    // and where each support's reaction line meets the springing plane z = 0, as the
    // offset from the support in units of the half joint t_s / 2 (T4 active at +-1)
    double zs_lo = INFINITY, zs_hi = -INFINITY, meet_lo = INFINITY, meet_hi = -INFINITY;
    const VertexData<double> own =
        o.self_weight == SelfWeight::tributary
            ? tributary_self_weight(tri.points, tri.faces, *dome, o.density, 8)
            : VertexData<double>(n, 0.0);
    std::vector<Point2> H(n, Point2::Zero());
    std::vector<double> V(n, 0.0);
    for (std::size_t e = 0; e < a.network.edges.size(); ++e)
      for (int end = 0; end < 2; ++end) {
        const int v = a.network.edges[e][end], j = a.network.edges[e][1 - end];
        const double r = a.network.force_densities[e];
        H[v] += r * (tri.points[v] - tri.points[j]);
        V[v] += r * (a.network.vertices[j].z() - a.network.vertices[v].z());
      }
    for (int i = 0; i < n; ++i)
      if (tri.supported[i]) {
        const double z = a.network.vertices[i].z();
        zs_lo = std::min(zs_lo, z / R);
        zs_hi = std::max(zs_hi, z / R);
        const double vertical = V[i] + a.thickness_scale * own[i];
        const double meet = z * H[i].dot(tri.points[i].normalized()) / vertical;
        const double half_joint = 0.5 * a.thickness_scale * t;
        meet_lo = std::min(meet_lo, meet / half_joint);
        meet_hi = std::max(meet_hi, meet / half_joint);
      }
    const auto rings_of = [&](const std::vector<int>& contacts) {
      std::vector<double> radii;
      for (int i : contacts)
        radii.push_back(std::round(1000 * tri.points[i].norm() / R) / 1000);
      std::sort(radii.begin(), radii.end());
      radii.erase(std::unique(radii.begin(), radii.end()), radii.end());
      std::string text;
      for (double r : radii)
        text += " " + std::to_string(r).substr(0, 5);
      return text;
    };
    std::printf(
        "  support z / R %.4f .. %.4f; reaction meets z = 0 at %.3f .. %.3f half joints outward;"
        " intrados rings r / R%s; extrados rings r / R%s\n",
        zs_lo, zs_hi, meet_lo, meet_hi, rings_of(a.intrados_contacts).c_str(),
        rings_of(a.extrados_contacts).c_str());
    if (std::getenv("BENCH_ACTIVE")) {
      int active = 0, interior = 0;
      for (double r : a.network.force_densities)
        if (r > 0) {
          ++interior;
          if (r <= 10 * a.eps) ++active;
        }
      std::printf("  active: %d of %d (T2) rows with r <= 10 eps (eps %g); %zu + %zu hinges\n",
                  active, interior, a.eps, a.intrados_contacts.size(), a.extrados_contacts.size());
    }
  };
  // BENCH_REDUCED=only: the reduced method alone (no Ipopt after it), at most
  // BENCH_REDUCED_MAX_IT Newton steps (500)
  if (const char* mode = std::getenv("BENCH_REDUCED"); mode && std::string(mode) == "only") {
    const auto start = std::chrono::steady_clock::now();
    const ThrustProblem P = build_thrust_problem(tri, *dome, o);
    const double built =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ReducedBestFitSettings settings;
    if (const char* m = std::getenv("BENCH_REDUCED_MAX_IT")) settings.max_iterations = std::stoi(m);
    const NlpSolution sol = solve_reduced_best_fit(P, settings);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() - built;
    std::printf(
        "%d vertices  %s  %s supports, reduced method alone: %.3f s (+ %.3f s building "
        "the problem), %d Newton steps, %s, objective %.10g, violation %.2e\n",
        n, objective.c_str(), model.c_str(), seconds, built, sol.iterations, sol.status.c_str(),
        sol.objective, sol.constraint_violation);
    return 0;
  }
  // which solves: BENCH_SOLVES (a comma list), else the first three (BENCH_ONE_START: the
  // first alone) and Heyman's with BENCH_HEYMAN_START
  const char* listed = std::getenv("BENCH_SOLVES");
  const bool min_thk = o.objective == AssessmentObjective::min_thickness;
  const auto runs = [&](const std::string& name) {
    if (listed)
      return ("," + std::string(listed) + ",").find("," + name + ",") != std::string::npos;
    if (name == "pipeline") return true;
    if (name == "heyman") return min_thk && std::getenv("BENCH_HEYMAN_START") != nullptr;
    return min_thk && !std::getenv("BENCH_ONE_START");
  };
  if (runs("pipeline"))
    report("pipeline", [&] { return assess_thrust_in_envelope(tri, *dome, o); });
  // the second, independent solve: the same NLP started inside the envelope
  if (runs("best_fit"))
    report("best_fit", [&] { return fixtures::min_thickness_from_best_fit(tri, *dome, o); });
  // a second method: the force-density formulation on the same triangulated network
  // (tests/assessment/triangulated_network.hpp), its own start
  if (runs("q")) {
    const PolygonNetwork net = fixtures::triangulated_network(tri);
    report("network (q)", [&] { return assess_network_in_envelope(net, *dome, o); });
  }
  // the second method's joint stage from the weights' pinned stage (the continuation's first
  // stage shared; triangulated_network.hpp)
  if (runs("q_from_pinned") && uses_joint_continuation(o))
    report("network (q) from the weights' pinned stage",
           [&] { return fixtures::network_joint_from_weights_pinned(tri, *dome, o); });
  // the second method from the weights' answer at 1.05 s: is it a minimum of both?
  if (runs("q_from_answer") && min_thk && o.supports == SupportModel::joint)
    report("network (q) from the weights' answer", [&] {
      return fixtures::network_joint_from(assess_thrust_in_envelope(tri, *dome, o), tri, *dome, o);
    });
  // a third start for the dome: best_fit to Heyman's thrust surface at 1.1 x its t_min (the
  // axisymmetric oracle, tests/assessment/heyman_dome.hpp), then min_thickness from there
  if (runs("heyman")) {
    const auto section =
        fixtures::heyman_dome_section(1.0, 1.1 * fixtures::heyman_dome_min_thickness());
    VertexData<double> target(n, 0.0);
    for (int i = 0; i < n; ++i)
      target[i] = R * fixtures::heyman_thrust_height(section, tri.points[i].norm() / R);
    report("Heyman", [&] { return fixtures::min_thickness_from_best_fit(tri, *dome, o, target); });
  }
  return 0;
}
