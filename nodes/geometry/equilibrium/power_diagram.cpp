// Power dual (see power_diagram.hpp).
#include "geometry/equilibrium/power_diagram.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "geometry/input/boundary_segments.hpp"
#include "geometry/input/polygon.hpp"
#include "geometry/triangulation/predicates.hpp"

namespace vaultgraph::geometry {

Point2 weighted_circumcenter(const Point2& p0, double w0, const Point2& p1, double w1,
                             const Point2& p2, double w2) {
  // |c - p_i|^2 - w_i = |c - p_0|^2 - w_0, relative to p0 (c' = c - p0, a = p1 - p0, b = p2 - p0):
  //   2 c'.a = |a|^2 - w1 + w0,   2 c'.b = |b|^2 - w2 + w0   (Cramer's rule)
  const Point2 a = p1 - p0, b = p2 - p0;
  const double det = 2.0 * (a.x() * b.y() - a.y() * b.x());
  if (det == 0.0) throw GeometryError("weighted circumcenter of a degenerate triangle");
  const double ra = a.squaredNorm() - w1 + w0, rb = b.squaredNorm() - w2 + w0;
  return p0 + Point2((ra * b.y() - rb * a.y()) / det, (a.x() * rb - b.x() * ra) / det);
}

PowerDiagram power_dual(const Triangulation& t, const PowerDualOptions& opt) {
  return power_dual(Triangulation(t), opt);
}

PowerDiagram power_dual(Triangulation&& triangulation, const PowerDualOptions& opt) {
  PowerDiagram d;
  d.triangulation = std::move(triangulation);
  const Triangulation& t = d.triangulation;
  const int nv = static_cast<int>(t.points.size());
  d.topology = build_topology(nv, t.faces);
  const MeshTopology& topo = d.topology;
  const auto& p = t.points;
  const auto& w = t.weights;

  d.circumcenters.resize(t.faces.size());
  for (std::size_t f = 0; f < t.faces.size(); ++f) {
    const Face& F = t.faces[f];
    try {
      d.circumcenters[f] =
          weighted_circumcenter(p[F[0]], w[F[0]], p[F[1]], w[F[1]], p[F[2]], w[F[2]]);
    } catch (const GeometryError&) {
      throw GeometryError("face " + std::to_string(f) + " (" + std::to_string(F[0]) + ", " +
                          std::to_string(F[1]) + ", " + std::to_string(F[2]) +
                          ") is degenerate (zero area)");
    }
  }

  // --- boundary conditions and segments (Sec. 3.4) ---
  double diameter = 0.0;
  {
    Eigen::AlignedBox2d box;
    for (const auto& q : p)
      box.extend(q);
    diameter = box.diagonal().norm();
  }
  d.vertex_segment.assign(nv, -1);
  d.edge_segment.assign(topo.num_edges(), -1);
  for (std::size_t l = 0; l < t.loops.size(); ++l) {
    const auto& L = t.loops[l];
    const int m = static_cast<int>(L.size());
    // convex corners must be supported: the domain is on the left of every loop edge, so a
    // left turn (or straight) at L[k] is convex (outside angle >= pi)
    for (int k = 0; k < m; ++k) {
      const int v = L[k];
      if (t.supported[v]) continue;
      if (orientation(p[L[(k + m - 1) % m]], p[v], p[L[(k + 1) % m]]) >= 0)
        throw GeometryError("boundary vertex " + std::to_string(v) + " " + format_point(p[v]) +
                            " is convex (outside angle >= pi) but unsupported; convex boundary "
                            "vertices cannot be in horizontal equilibrium and must be supported");
    }
    std::vector<std::vector<int>> chains;  // each: vertices whose consecutive pairs are edges
    bool cyclic = false;
    for (const auto& bs : loop_segments(static_cast<int>(l), L, t.supported)) {
      chains.push_back(bs.vertices);
      cyclic = bs.cyclic;
    }
    for (auto& c : chains) {
      SegmentTuple s;
      s.loop = static_cast<int>(l);
      s.cyclic = cyclic;
      s.vertices = c;
      const int seg = static_cast<int>(d.segments.size());
      // the segment's edges (u, v): consecutive vertices, closing the cycle if cyclic
      std::vector<std::pair<int, int>> edges;
      for (std::size_t k = 0; k + 1 < c.size(); ++k)
        edges.push_back({c[k], c[k + 1]});
      if (cyclic) edges.push_back({c.back(), c.front()});
      // bisector of (u, v): 2 c.(p_v - p_u) = |p_v|^2 - w_v - |p_u|^2 + w_u; least squares
      Eigen::MatrixXd A(edges.size(), 2);
      Eigen::VectorXd rhs(edges.size());
      for (std::size_t k = 0; k < edges.size(); ++k) {
        const auto [u, v] = edges[k];
        const Point2 dv = p[v] - p[u];
        A.row(k) << 2 * dv.x(), 2 * dv.y();
        rhs(k) = p[v].squaredNorm() - w[v] - p[u].squaredNorm() + w[u];
      }
      const Eigen::Vector2d ck = A.colPivHouseholderQr().solve(rhs);
      s.a = ck.x();
      s.b = ck.y();
      const int first = c.front();
      s.h = 0.5 * (p[first].squaredNorm() - w[first]) - ck.dot(p[first]);
      int worst = c.size() > 2 ? c[1] : c[0];
      for (std::size_t k = 0; k < edges.size(); ++k) {
        const double off = std::abs(A.row(k).dot(ck) - rhs(k)) / A.row(k).norm();
        if (off > s.residual)
          s.residual = off, worst = t.supported[edges[k].first] ? edges[k].second : edges[k].first;
      }
      if (s.residual > opt.segment_tolerance * diameter)
        throw GeometryError(
            "unsupported boundary segment " + std::to_string(seg) + " (loop " + std::to_string(l) +
            ", vertices " + std::to_string(c.front()) + " .. " + std::to_string(c.back()) +
            "): the weighted bisectors of its edges do not meet at "
            "one point (vertex " +
            std::to_string(worst) + " is off by " + std::to_string(s.residual) +
            "); apply close_segments() to the weights, or set them from a segment tuple (a, b, h)");
      for (int v : c)
        if (!t.supported[v]) d.vertex_segment[v] = seg;
      for (const auto& [u, v] : edges) {
        const int e = topo.find_edge(u, v);
        if (e < 0 || !topo.is_boundary_edge(e))
          throw GeometryError("segment edge (" + std::to_string(u) + ", " + std::to_string(v) +
                              ") is not a boundary edge of the triangulation");
        d.edge_segment[e] = seg;
      }
      d.segments.push_back(std::move(s));
    }
  }

  // --- dual edges ---
  d.dual_edges.resize(topo.num_edges());
  for (int e = 0; e < topo.num_edges(); ++e) {
    const auto [fl, fr] = topo.edge_faces[e];
    if (fl >= 0 && fr >= 0) {
      d.dual_edges[e] = {d.circumcenters[fl], d.circumcenters[fr]};
    } else {
      const Point2 cf = d.circumcenters[fl >= 0 ? fl : fr];
      Point2 out = cf;
      if (d.edge_segment[e] >= 0) {
        const auto& s = d.segments[d.edge_segment[e]];
        out = Point2(s.a, s.b);
      }
      d.dual_edges[e] = fl >= 0 ? std::array<Point2, 2>{cf, out} : std::array<Point2, 2>{out, cf};
    }
  }

  // --- cells in ring order ---
  d.cells.reserve(nv, 3 * t.faces.size() + nv);
  d.cell_areas.assign(nv, 0.0);
  for (int i = 0; i < nv; ++i) {
    d.cells.start_list();
    if (topo.isolated[i]) continue;
    for (int f : topo.vertex_faces[i])
      d.cells.push(d.circumcenters[f]);
    if (d.vertex_segment[i] >= 0) {
      const auto& s = d.segments[d.vertex_segment[i]];
      d.cells.push(Point2(s.a, s.b));
    }
    // signed shoelace area A_i = 1/2 sum_k (x_k y_{k+1} - x_{k+1} y_k), ring order
    const auto cell = d.cells[i];
    double a2 = 0.0;
    for (std::size_t k = 0; k < cell.size(); ++k) {
      const Point2& u = cell[k];
      const Point2& v = cell[(k + 1) % cell.size()];
      a2 += u.x() * v.y() - v.x() * u.y();
    }
    d.cell_areas[i] = 0.5 * a2;
  }
  return d;
}

}  // namespace vaultgraph::geometry
