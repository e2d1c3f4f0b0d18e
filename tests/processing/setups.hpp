// Shared set-ups of the processing tests: the paper's figure configurations, seeded.
#pragma once

#include <Eigen/Sparse>
#include <cmath>
#include <random>
#include <vector>

#include "geometry/equilibrium/hodge_star.hpp"
#include "geometry/equilibrium/power_diagram.hpp"
#include "geometry/input/boundary_segments.hpp"
#include "geometry/input/point_set.hpp"
#include "geometry/input/weights.hpp"
#include "geometry/triangulation/triangulation.hpp"

namespace setups {
using namespace vaultgraph::geometry;

/// QPEdit-shaped sparse rows: one row per cell of a k x k vertex grid (vertex i * k + j) on the
/// cell's four corners, as a *1 row couples the vertices of an edge's two triangles; N(0, 1)
/// values. Appended to `t` from row `row` on; returns the next free row.
inline int grid_cell_rows(int k, std::mt19937& rng, std::vector<Eigen::Triplet<double>>& t,
                          int row = 0) {
  std::normal_distribution<double> N(0, 1);
  for (int i = 0; i + 1 < k; ++i)
    for (int j = 0; j + 1 < k; ++j, ++row)
      for (int c : {i * k + j, (i + 1) * k + j, i * k + j + 1, (i + 1) * k + j + 1})
        t.emplace_back(row, c, N(rng));
  return row;
}

/// Issue 13's oculus plan: [-4, 4]^2 with a 32-gon hole of radius 1.2, an nx x nx grid, the
/// hole's rim unsupported (its points along the 32-gon's edges as the layout placed them).
inline PointSet oculus(int nx) {
  Domain dom = Domain::rectangle(-4, -4, 4, 4);
  std::vector<Point2> hole;
  for (int k = 0; k < 32; ++k)
    hole.emplace_back(1.2 * std::cos(2 * M_PI * k / 32), 1.2 * std::sin(2 * M_PI * k / 32));
  dom.holes.push_back(hole);
  LayoutParams lp;
  lp.nx = lp.ny = nx;
  PointSet ps = make_point_set(dom, lp);
  for (int v : ps.loops[1])
    ps.supported[v] = false;
  return ps;
}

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
// The paper's Sec. 5 inset size: a jittered 27 x 28 grid of the unit square (758 points,
// graphs/sec5_qp_edit.json; bench_processing qprand's weight-slider set-up).
inline PointSet sec5_grid() {
  LayoutParams lp;
  lp.layout = Layout::jittered_grid;
  lp.nx = 27;
  lp.ny = 28;
  lp.seed = 5;
  return make_point_set(Domain::rectangle(0, 0, 1, 1), lp);
}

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

/// Fig. 10 (graphs/fig10_segment_edit.json, up to the exact arc points): [-1, 1]^2 whose top
/// edge is the concave arc of the circle about (0, 2.5) through (+-1, 1), 24 equal angle
/// steps, unsupported; a jittered nx x nx grid (seed 2, jitter 0.2); weights of
/// Phi = (x^2 + y^2)/2 + 0.02 xy (w = -0.04 xy) with the segment closed.
struct Fig10 {
  PointSet ps;
  Triangulation t;
};
/// arc_steps: chords of the arc; they must be shorter than the grid spacing 2 / (nx - 1), or
/// the layout puts a vertex on a chord, collinear and so not allowed to be unsupported.
inline Fig10 fig10(int nx, int arc_steps = 24) {
  Domain dom;
  dom.outer = {Point2(-1, -1), Point2(1, -1)};
  const double R = std::sqrt(1 + 1.5 * 1.5), phi = std::atan2(1.0, 1.5);
  for (int k = 0; k <= arc_steps; ++k) {
    const double a = phi * (1 - 2.0 * k / arc_steps);
    dom.outer.emplace_back(R * std::sin(a), 2.5 - R * std::cos(a));
  }
  LayoutParams lp;
  lp.layout = Layout::jittered_grid;
  lp.nx = lp.ny = nx;
  lp.seed = 2;
  lp.jitter = 0.2;
  Fig10 f;
  f.ps = make_point_set(dom, lp);
  for (int v : f.ps.loops[0])
    if (f.ps.points[v].y() > 0.5 && std::abs(f.ps.points[v].x()) < 0.999) f.ps.supported[v] = false;
  VertexData<double> w(f.ps.size());
  for (int i = 0; i < f.ps.size(); ++i)
    w[i] = -0.04 * f.ps.points[i].x() * f.ps.points[i].y();
  f.t = regular_triangulation(f.ps, close_segments(f.ps, w));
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
