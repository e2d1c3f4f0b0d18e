// Shared fixtures for the geometry tests: seeded domains, weights and pipelines.
#pragma once

#include <cmath>

#include "geometry/equilibrium/hodge_star.hpp"
#include "geometry/equilibrium/power_diagram.hpp"
#include "geometry/input/point_set.hpp"
#include "geometry/input/weights.hpp"
#include "geometry/triangulation/triangulation.hpp"

namespace fixtures {
using namespace vaultgraph::geometry;

inline PointSet jittered_square(int n, std::uint64_t seed, double size = 1.0) {
  LayoutParams lp;
  lp.layout = Layout::jittered_grid;
  lp.nx = lp.ny = n;
  lp.seed = seed;
  return make_point_set(Domain::rectangle(0, 0, size, size), lp);
}

/// Random weights scaled by h^2: interior in [-s, s] h^2, boundary in [0, 0.2] h^2 (so no
/// boundary point is hidden: a point mid-edge is hidden only for w < avg - h^2/4).
inline VertexData<double> random_scaled_weights(const PointSet& ps, double h, double s,
                                                std::uint64_t seed) {
  Uniform01 rng(seed);
  const auto boundary = ps.boundary_flags();
  VertexData<double> w(ps.size());
  for (int i = 0; i < ps.size(); ++i)
    w[i] = (boundary[i] ? rng(0.0, 0.2) : rng(-s, s)) * h * h;
  return w;
}

/// Interior vertices of a triangulation that are in some face and not on the boundary.
inline std::vector<int> interior_vertices(const PowerDiagram& d) {
  std::vector<int> v;
  for (int i = 0; i < d.topology.num_vertices; ++i)
    if (!d.topology.isolated[i] && !d.topology.on_boundary[i]) v.push_back(i);
  return v;
}

inline std::vector<bool> interior_edges(const PowerDiagram& d) {
  std::vector<bool> in(d.topology.num_edges());
  for (int e = 0; e < d.topology.num_edges(); ++e)
    in[e] = !d.topology.is_boundary_edge(e);
  return in;
}

/// L-shaped domain [0,2]^2 minus [1,2]x[1,2].
inline Domain l_shape() {
  Domain d;
  d.outer = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  return d;
}

inline Domain square_with_hole() {
  Domain d = Domain::rectangle(0, 0, 3, 3);
  d.holes.push_back({{1.1, 1.0}, {2.0, 1.2}, {1.9, 2.0}, {1.0, 1.9}});
  return d;
}

/// The unit square with a concave polyline top y = 1 - 0.3 sin(pi x) - c x^2 (7 interior
/// corners; c != 0: not a circular arc), an 11 x 11 jittered grid with boundary spacing 0.2.
inline PointSet square_with_concave_top(double c = 0.0) {
  Domain dom;
  dom.outer = {{0, 0}, {1, 0}, {1, 1}};
  for (int k = 1; k < 8; ++k) {
    const double x = 1.0 - k / 8.0;
    dom.outer.push_back({x, 1.0 - 0.3 * std::sin(M_PI * x) - c * x * x});
  }
  dom.outer.push_back({0, 1});
  LayoutParams lp;
  lp.layout = Layout::jittered_grid;
  lp.nx = lp.ny = 11;
  lp.boundary_spacing = 0.2;
  lp.seed = 5;
  return make_point_set(dom, lp);
}

}  // namespace fixtures
