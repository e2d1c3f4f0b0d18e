// The joint model's min_thickness by continuation in the joint (docs/assessment.md "Starting
// point"), for either formulation (thrust_in_envelope.hpp over weights,
// network_thrust_in_envelope.hpp over force densities): first the supports on the springing
// pinned at its height (a_s = 0 in (T4)), then the joint model from that answer; the thinner
// of it and the problem's own start is the answer (keep_thinner). Problem: ThrustProblem or
// NetworkThrustProblem; build(options) -> Problem, solve(problem, options) -> assessment.
#pragma once

#include <utility>

#include "geometry/assessment/envelope_rows.hpp"
#include "geometry/assessment/thrust_in_envelope.hpp"

namespace vaultgraph::geometry {

/// The second stage: the joint model of `options` from `pinned` (same variable layout) at s
/// = 1.05 s_pinned, or from the problem's own start when `pinned` did not solve.
template <class Build, class Solve>
ThrustAssessment continue_from_pinned(const ThrustAssessment& pinned,
                                      const ThrustInEnvelopeOptions& options, Build build,
                                      Solve solve) {
  auto problem = build(options);
  if (pinned.feasible)
    warm_start(problem.nlp, pinned.solution, problem.s(), 1.05 * pinned.thickness_scale);
  ThrustAssessment out = solve(problem, options);
  out.iterations += pinned.iterations;
  out.start =
      pinned.feasible ? "joint_continuation" : "pipeline (first stage " + pinned.status + ")";
  return out;
}

/// build + solve; with uses_joint_continuation(options) both starts, keep_thinner of them.
template <class Build, class Solve>
ThrustAssessment solve_with_joint_continuation(const ThrustInEnvelopeOptions& options, Build build,
                                               Solve solve) {
  if (!uses_joint_continuation(options)) return solve(build(options), options);
  ThrustInEnvelopeOptions first = options;
  first.pin_springing_supports = true;
  const ThrustAssessment pinned = solve(build(first), first);
  ThrustAssessment direct = solve(build(options), options);
  if (!pinned.feasible) {  // the continuation would repeat the direct start: skip it
    direct.iterations += pinned.iterations;
    direct.start = "pipeline (first stage " + pinned.status + ")";
    return direct;
  }
  return keep_thinner(continue_from_pinned(pinned, options, build, solve), std::move(direct));
}

}  // namespace vaultgraph::geometry
