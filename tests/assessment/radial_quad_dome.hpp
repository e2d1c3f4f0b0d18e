// Test fixture: the radial quad form diagram of a dome's plan (compas_tno's "radial" diagram):
// a centre vertex, `rings` hoops of `meridians` vertices at radii R k / rings, quads between
// the hoops and triangles around the centre; meridian and hoop edges carry force, the outer
// hoop is supported. 1 + rings * meridians vertices (97 = 4 x 24, 193 = 8 x 24).
#pragma once

#include <cmath>

#include "geometry/equilibrium/polygon_network.hpp"
#include "geometry/triangulation/mesh_topology.hpp"

namespace fixtures {
using namespace vaultgraph::geometry;

inline PolygonNetwork radial_quad_dome(double R, int rings, int meridians, double q = 1.0) {
  PolygonNetwork net;
  const auto at = [&](int k, int a) { return 1 + (k - 1) * meridians + (a % meridians); };
  net.vertices.push_back(Point3::Zero());
  for (int k = 1; k <= rings; ++k)
    for (int a = 0; a < meridians; ++a) {
      const double phi = 2 * M_PI * a / meridians, r = R * k / rings;
      net.vertices.push_back(Point3(r * std::cos(phi), r * std::sin(phi), 0));
    }
  std::vector<Face> triangles;
  for (int a = 0; a < meridians; ++a) {
    net.faces.push_back({0, at(1, a), at(1, a + 1)});
    for (int k = 1; k < rings; ++k)
      net.faces.push_back({at(k, a), at(k + 1, a), at(k + 1, a + 1), at(k, a + 1)});
  }
  net.face_loaded.assign(net.faces.size(), true);
  const int n = static_cast<int>(net.vertices.size());
  net.edges = build_topology(n, fan_triangulate(net.faces)).edges;  // all, then drop diagonals
  EdgeData<Edge> kept;
  for (const Edge& e : net.edges) {
    const bool diagonal = e[0] > 0 && (e[0] - 1) / meridians != (e[1] - 1) / meridians &&
                          (e[0] - 1) % meridians != (e[1] - 1) % meridians;
    if (!diagonal) kept.push_back(e);
  }
  net.edges = kept;
  net.q.assign(net.edges.size(), q);
  net.supported.assign(n, false);
  for (int a = 0; a < meridians; ++a)
    net.supported[at(rings, a)] = true;
  net.thickness.assign(n, 1.0);
  net.point_loads.assign(n, Point3::Zero());
  return net;
}

}  // namespace fixtures
