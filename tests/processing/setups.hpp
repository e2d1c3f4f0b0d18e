// Shared set-ups of the processing tests: the paper's figure configurations, seeded.
#pragma once

#include <cmath>

#include "geometry/hodge_star.hpp"
#include "geometry/point_set.hpp"
#include "geometry/power_diagram.hpp"
#include "geometry/triangulation.hpp"
#include "geometry/weights.hpp"

namespace setups {
using namespace vaultgraph::geometry;

/// Jittered n x n grid of [0, size]^2, boundary supported at z = 0.
inline PointSet grid(int n, double size, std::uint64_t seed, double jitter = 0.3) {
  LayoutParams lp;
  lp.layout = Layout::jittered_grid;
  lp.nx = lp.ny = n;
  lp.seed = seed;
  lp.jitter = jitter;
  return make_point_set(Domain::rectangle(0, 0, size, size), lp);
}

/// Interior weights uniform in [-s, s] h^2, boundary weights 0.
inline VertexData<double> rough_weights(const PointSet& ps, double h, double s,
                                        std::uint64_t seed) {
  Uniform01 rng(seed);
  const auto b = ps.boundary_flags();
  VertexData<double> w(ps.size(), 0.0);
  for (int i = 0; i < ps.size(); ++i)
    w[i] = b[i] ? 0.0 : rng(-s, s) * h * h;
  return w;
}

/// Fig. 5: supported boundary, all F_i = 0.03 (H = 1 wants A_i = 0.06), 13 x 13 points on
/// [0, 3]^2 (h = 0.25, h^2 = 0.0625; 169 vertices vs the paper's 172), rough weights.
struct Fig5 {
  PointSet ps;
  Triangulation t;
  VertexData<double> F;
};
inline Fig5 fig5(double s = 0.3, std::uint64_t seed = 5) {
  Fig5 f;
  f.ps = grid(13, 3.0, seed);
  f.t = regular_triangulation(f.ps, rough_weights(f.ps, 0.25, s, seed + 1));
  f.F.assign(f.ps.size(), 0.0);
  const auto b = f.ps.boundary_flags();
  for (int i = 0; i < f.ps.size(); ++i)
    if (!b[i]) f.F[i] = 0.03;
  return f;
}

inline double mean_interior(const EdgeData<double>& r, const PowerDiagram& d) {
  double s = 0;
  int c = 0;
  for (int e = 0; e < d.topology.num_edges(); ++e)
    if (!d.topology.is_boundary_edge(e)) {
      s += r[e];
      ++c;
    }
  return c ? s / c : 0;
}

}  // namespace setups
