// Test fixture: a plan triangulation as an imported network (PolygonNetwork), for the second,
// independent solve of the same thrust-in-envelope problem by the force-density formulation
// (network_thrust_in_envelope.hpp) instead of the weights' (thrust_in_envelope.hpp). For a
// planar triangulation, q >= 0 in horizontal equilibrium at the free vertices is exactly a
// power diagram's r(w) (Maxwell-Cremona; both spaces have dimension n - 3), so the two NLPs
// have the same feasible set and optimum; their variables, rows and starts differ.
#pragma once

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

}  // namespace fixtures
