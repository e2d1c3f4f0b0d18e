// A second, independent solve of min_thickness for the tests and bench/safety: Ipopt started
// from a point inside the envelope (the best_fit answer at the nominal thickness, s = 1)
// instead of the pipeline's start (a height solve scaled to the middle surface, usually
// outside it). The same NLP, another start: agreement of the two is evidence of a minimum.
// The joint model's min_thickness takes two starts as the node does (thrust_in_envelope.hpp,
// joint_continuation), each from a best_fit: the continuation and the direct one.
#pragma once

#include "geometry/assessment/thrust_in_envelope.hpp"

namespace fixtures {
using namespace vaultgraph::geometry;

/// target: best_fit's target heights (empty: the middle surface).
inline ThrustAssessment min_thickness_from_best_fit(const Triangulation& t, const Envelope& env,
                                                    ThrustInEnvelopeOptions o,
                                                    const VertexData<double>& target = {}) {
  if (uses_joint_continuation(o)) {  // the same two starts, each from best_fit
    ThrustInEnvelopeOptions first = o, direct = o;
    first.pin_springing_supports = true;
    direct.joint_continuation = false;
    return keep_thinner(
        continue_to_joint(min_thickness_from_best_fit(t, env, first, target), t, env, o),
        min_thickness_from_best_fit(t, env, direct, target));
  }
  o.target = target;
  o.objective = AssessmentObjective::best_fit;
  const ThrustAssessment fit = assess_thrust_in_envelope(t, env, o);
  o.objective = AssessmentObjective::min_thickness;
  o.target.clear();
  ThrustProblem P = build_thrust_problem(t, env, o);
  for (int i = 0; i < P.n; ++i) {
    if (P.nlp.x_lo[P.w(i)] < P.nlp.x_hi[P.w(i)]) P.nlp.x0[P.w(i)] = fit.weights[i];
    if (P.nlp.x_lo[P.z(i)] < P.nlp.x_hi[P.z(i)]) P.nlp.x0[P.z(i)] = fit.network.vertices[i].z();
  }
  P.nlp.x0[P.s()] = 1.0;
  P.start_force_densities_from_weights();
  ThrustAssessment out = solve_thrust_problem(P, t, env, o);
  out.iterations += fit.iterations;
  out.feasible = out.feasible && fit.feasible;
  return out;
}

}  // namespace fixtures
