// Unsupported boundary segments (see boundary_segments.hpp).
#include "geometry/input/boundary_segments.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace vaultgraph::geometry {

std::vector<std::array<int, 2>> BoundarySegment::edges() const {
  std::vector<std::array<int, 2>> e;
  for (std::size_t k = 0; k + 1 < vertices.size(); ++k)
    e.push_back({vertices[k], vertices[k + 1]});
  if (cyclic) e.push_back({vertices.back(), vertices.front()});
  return e;
}

std::vector<BoundarySegment> loop_segments(int loop, const std::vector<int>& L,
                                           const VertexData<bool>& supported) {
  const int m = static_cast<int>(L.size());
  int count = 0;
  for (int v : L)
    count += supported[v] ? 1 : 0;
  std::vector<BoundarySegment> out;
  if (count == m) return out;
  if (count <= 1) {
    BoundarySegment s;
    s.loop = loop;
    s.cyclic = true;
    s.vertices = L;
    for (int k = 0; k < m; ++k)  // start at the supported vertex, if any
      if (supported[L[k]])
        std::rotate(s.vertices.begin(), s.vertices.begin() + k, s.vertices.end());
    out.push_back(std::move(s));
    return out;
  }
  int s0 = 0;
  while (!supported[L[s0]])
    ++s0;
  for (int k = 0; k < m; ++k) {
    const int i = (s0 + k) % m;
    if (!supported[L[i]] || supported[L[(i + 1) % m]]) continue;
    BoundarySegment s;
    s.loop = loop;
    s.vertices.push_back(L[i]);  // supported start
    int j = (i + 1) % m;
    while (!supported[L[j]])
      s.vertices.push_back(L[j]), j = (j + 1) % m;
    s.vertices.push_back(L[j]);  // supported end
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<BoundarySegment> boundary_segments(const std::vector<std::vector<int>>& loops,
                                               const VertexData<bool>& supported) {
  std::vector<BoundarySegment> all;
  for (std::size_t l = 0; l < loops.size(); ++l)
    for (auto& s : loop_segments(static_cast<int>(l), loops[l], supported))
      all.push_back(std::move(s));
  return all;
}

Point2 segment_dual_vertex(const VertexData<Point2>& p, const VertexData<double>& w,
                           const BoundarySegment& s, bool keep_ends, double* residual) {
  const auto edges = s.edges();
  // bisector of (u, v): 2 c.(p_v - p_u) = |p_v|^2 - w_v - |p_u|^2 + w_u
  Eigen::MatrixXd A(edges.size(), 2);
  Eigen::VectorXd rhs(edges.size());
  for (std::size_t k = 0; k < edges.size(); ++k) {
    const auto [u, v] = edges[k];
    const Point2 d = p[v] - p[u];
    A.row(k) << 2 * d.x(), 2 * d.y();
    rhs(k) = p[v].squaredNorm() - w[v] - p[u].squaredNorm() + w[u];
  }
  Eigen::Vector2d c;
  const int first = s.vertices.front(), last = s.vertices.back();
  if (keep_ends && !s.cyclic && first != last) {
    // c on the bisector of the two supported ends: c = c0 + t n, 2 c.u = beta
    const Point2 u = p[last] - p[first];
    const double beta = p[last].squaredNorm() - w[last] - p[first].squaredNorm() + w[first];
    const Eigen::Vector2d c0 = u * (beta / (2 * u.squaredNorm()));
    const Eigen::Vector2d n(-u.y(), u.x());
    const Eigen::VectorXd An = A * n;
    const double t = An.squaredNorm() > 0 ? An.dot(rhs - A * c0) / An.squaredNorm() : 0.0;
    c = c0 + t * n;
  } else {
    c = A.colPivHouseholderQr().solve(rhs);
  }
  if (residual) {
    *residual = 0;
    for (std::size_t k = 0; k < edges.size(); ++k)
      *residual = std::max(*residual, std::abs(A.row(k).dot(c) - rhs(k)) / A.row(k).norm());
  }
  return c;
}

VertexData<double> close_segments(const PointSet& ps, VertexData<double> w) {
  for (const auto& s : boundary_segments(ps.loops, ps.supported)) {
    const Point2 c = segment_dual_vertex(ps.points, w, s, true);
    // plane through the lifted first vertex (supported, or any vertex when none is)
    const int f = s.vertices.front();
    const double h = 0.5 * (ps.points[f].squaredNorm() - w[f]) - c.dot(ps.points[f]);
    for (int v : s.vertices)
      if (!ps.supported[v]) w[v] = ps.points[v].squaredNorm() - 2.0 * (c.dot(ps.points[v]) + h);
  }
  return w;
}

}  // namespace vaultgraph::geometry
