// Test fixture: a plan triangulation as an imported network (PolygonNetwork), for the second,
// independent solve of the same thrust-in-envelope problem by the force-density formulation
// (network_thrust_in_envelope.hpp) instead of the weights' (thrust_in_envelope.hpp). For a
// planar triangulation, q >= 0 in horizontal equilibrium at the free vertices is exactly a
// power diagram's r(w) (Maxwell-Cremona; both spaces have dimension n - 3), so the two NLPs
// have the same feasible set and optimum; their variables, rows and starts differ.
#pragma once

#include "geometry/assessment/network_thrust_in_envelope.hpp"
#include "geometry/equilibrium/hodge_star_linear.hpp"
#include "geometry/equilibrium/polygon_network.hpp"
#include "geometry/triangulation/mesh_topology.hpp"
#include "geometry/triangulation/triangulation.hpp"

namespace fixtures {
using namespace vaultgraph::geometry;

/// The triangles as loaded faces, every edge a force edge; the stored q = r(w) of the
/// triangulation's weights on interior edges, 0 on boundary edges (the weights' formulation
/// has r = 0 there); supports as the triangulation's, at z = 0.
inline PolygonNetwork triangulated_network(const Triangulation& t) {
  const int n = static_cast<int>(t.points.size());
  const MeshTopology topology = build_topology(n, t.faces);
  const HodgeStarLinear star = hodge_star_linear(t.points, topology);
  const Eigen::VectorXd r = star.evaluate(t.weights);
  PolygonNetwork net;
  for (const Point2& p : t.points)
    net.vertices.push_back(Point3(p.x(), p.y(), 0));
  for (const Face& f : t.faces)
    net.faces.push_back({f[0], f[1], f[2]});
  net.face_loaded.assign(net.faces.size(), true);
  net.edges = topology.edges;
  net.q.assign(net.edges.size(), 0.0);
  for (std::size_t row = 0; row < star.edges.size(); ++row)
    net.q[star.edges[row]] = r[static_cast<Eigen::Index>(row)];
  net.supported = t.supported;
  net.thickness.assign(n, 1.0);
  net.point_loads.assign(n, Point3::Zero());
  return net;
}

/// An answer of the weights' formulation (thrust_in_envelope.hpp) in the layout of the
/// force-density formulation's problem on triangulated_network(t): q = r on every edge, the
/// same heights and s (network_thrust_in_envelope.hpp: q_e = x[e], z_i = x[m + i], s =
/// x[m + n]).
inline ThrustAssessment as_network_answer(ThrustAssessment a, const PolygonNetwork& net) {
  const int m = static_cast<int>(net.edges.size()), n = static_cast<int>(net.vertices.size());
  std::vector<double> x(m + n + 1, 0.0);
  for (int e = 0; e < m; ++e)
    x[e] = a.network.force_densities[e];
  for (int i = 0; i < n; ++i)
    x[m + i] = a.network.vertices[i].z();
  x[m + n] = a.thickness_scale;
  a.solution = std::move(x);
  return a;
}

/// The joint model's min_thickness by the other method from a point of the weights'
/// formulation: `from` (an answer over the weights: the continuation's pinned stage, or a
/// joint answer) as the start of the joint model over the force densities at 1.05 s
/// (continue_network_to_joint: its own rows, variables and iterations; the iterations
/// reported include `from`'s).
inline ThrustAssessment network_joint_from(const ThrustAssessment& from, const Triangulation& t,
                                           const Envelope& envelope, ThrustInEnvelopeOptions o) {
  const PolygonNetwork net = triangulated_network(t);
  o.pin_springing_supports = false;
  return continue_network_to_joint(as_network_answer(from, net), net, envelope, o);
}

/// The continuation's pinned stage over the weights (its first stage), then the joint stage
/// over the force densities. The force-density formulation's own pinned stage stops at
/// max_iterations on the fine radial diagrams (docs/assessment.md).
inline ThrustAssessment network_joint_from_weights_pinned(const Triangulation& t,
                                                          const Envelope& envelope,
                                                          ThrustInEnvelopeOptions o) {
  o.pin_springing_supports = true;
  return network_joint_from(assess_thrust_in_envelope(t, envelope, o), t, envelope, o);
}

}  // namespace fixtures
