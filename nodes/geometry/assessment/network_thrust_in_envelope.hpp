// Thrust within the envelope for a given network (issue 15; docs/assessment.md "Imported
// networks"): an imported form diagram (RhinoVAULT session, COMPAS mesh, quad diagram) keeps
// its plan and connectivity, and its force densities become the variables (compas_tno's
// formulation). One NLP over
//
//   q   one force density per edge (q_e = 0 fixed on edges between two supports: they carry
//       nothing to a free vertex)
//   z   the heights of the vertices (supports: fixed, free or joint, as SupportModel)
//   s   the thickness scale (a variable for min_thickness, else 1)
//
//   (Q1) sum_j q_ij (z_i - z_j) = s f_i - pz_i     every free vertex i (f_i per SelfWeight:
//                                                  vertex: the envelope's self-weight per plan
//                                                  area at p_i times A_i, A_i the plan
//                                                  tributary area of compas_tna; tributary:
//                                                  Eq. A7 on the loaded faces' fan triangles)
//   (Q2) sum_j q_ij (x_i - x_j) = -px_i,
//        sum_j q_ij (y_i - y_j) = -py_i            every free vertex: horizontal equilibrium,
//                                                  linear in q (the plan is fixed)
//   (Q3) q_e >= 0                                  every other edge: compression
//   (T3) lo_i(s) <= z_i <= hi_i(s)                 as thrust_in_envelope.hpp
//   (T4) joint model: |(z_s - z_0) H_s.n_s| <= s a_s V_s with H_s = sum_j q_sj (p_s - p_j),
//        V_s = sum_j q_sj (z_j - z_s) + s f_s (f_s the support's own share with tributary
//        loads), a_s the half joint (envelope_rows.hpp): thrust_in_envelope.hpp's (T4)
//   objectives as thrust_in_envelope.hpp (T = sum_s H_s.n_s).
// Unlike the triangulation's r(w), q satisfying (Q2) need not come from a regular
// triangulation: the network's plan is the designer's, not a power dual.
#pragma once

#include <utility>
#include <vector>

#include "geometry/assessment/thrust_in_envelope.hpp"
#include "geometry/equilibrium/polygon_network.hpp"

namespace vaultgraph::geometry {

/// The assembled NLP and its layout: q_e = x[e], z_i = x[m + i], s = x[m + n].
struct NetworkThrustProblem {
  int m = 0;  ///< edges
  int n = 0;  ///< vertices
  int q(int e) const { return e; }
  int z(int i) const { return m + i; }
  int s() const { return m + n; }
  PolynomialNlp nlp;
  /// per vertex: (edge, neighbour) of every incident edge, in edge order
  std::vector<std::vector<std::pair<int, int>>> incident;
  VertexData<Point2> positions;
  VertexData<double> unit_loads;       ///< f_i (on supports 0 unless tributary: their
                                       ///< share, which enters (T4) only)
  VertexData<double> point_loads_z;    ///< pz_i (+ up, COMPAS), constant in (Q1)
  VertexData<Point2> support_normals;  ///< outward boundary normal at boundary supports
  VertexData<bool> free_height;        ///< z_i is a variable
  VertexData<double> target;           ///< best_fit target
  std::vector<int> free_vertices;      ///< the vertices of (Q1), (Q2)
  std::vector<int> supports;
  double eps = 0;
  /// T(x) = sum_s H_s . n_s
  double thrust(const double* x) const;
};

/// Builds the NLP for network `net` (its stored q and a height solve give the start) inside
/// the envelope. Throws GeometryError (naming the vertex): a free vertex without an edge, a
/// vertex outside the envelope's plan, a support off the boundary for the joint model or the
/// thrust objectives, no free vertex, bad options (as build_thrust_problem).
NetworkThrustProblem build_network_thrust_problem(const PolygonNetwork& net,
                                                  const Envelope& envelope,
                                                  const ThrustInEnvelopeOptions& options);

/// Solves it (Ipopt from the start) and evaluates the answer: the report of
/// thrust_in_envelope.hpp; `weights` is empty (the network's force diagram is its q).
ThrustAssessment solve_network_thrust_problem(const NetworkThrustProblem& problem,
                                              const PolygonNetwork& net, const Envelope& envelope,
                                              const ThrustInEnvelopeOptions& options);
/// The continuation's second stage (continue_to_joint of thrust_in_envelope.hpp) for a
/// network.
ThrustAssessment continue_network_to_joint(const ThrustAssessment& pinned,
                                           const PolygonNetwork& net, const Envelope& envelope,
                                           const ThrustInEnvelopeOptions& options);
/// build + solve (min_thickness with the joint model: two starts, as
/// assess_thrust_in_envelope).
ThrustAssessment assess_network_in_envelope(const PolygonNetwork& net, const Envelope& envelope,
                                            const ThrustInEnvelopeOptions& options);

}  // namespace vaultgraph::geometry
