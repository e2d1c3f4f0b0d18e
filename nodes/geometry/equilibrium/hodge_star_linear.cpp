// Eq. 5 as sparse affine rows (see hodge_star_linear.hpp).
#include "geometry/equilibrium/hodge_star_linear.hpp"

#include <Eigen/LU>
#include <cmath>

#include "geometry/input/polygon.hpp"

namespace vaultgraph::geometry {

Eigen::VectorXd HodgeStarLinear::evaluate(const VertexData<double>& w) const {
  const Eigen::Map<const Eigen::VectorXd> wv(w.data(), Eigen::Index(w.size()));
  return A * wv + c0;
}

HodgeStarLinear hodge_star_linear(const VertexData<Point2>& p, const MeshTopology& topo) {
  HodgeStarLinear h;
  std::vector<Eigen::Triplet<double>> trip;
  std::vector<double> c0;
  auto cot = [&](int at, int u, int v, int face) {
    const Point2 a = p[u] - p[at], b = p[v] - p[at];
    const double cr = std::abs(a.x() * b.y() - a.y() * b.x());
    if (!(cr > 0))
      throw GeometryError("hodge_star_linear: face " + std::to_string(face) +
                          " is degenerate (zero area)");
    return a.dot(b) / cr;
  };
  for (int e = 0; e < topo.num_edges(); ++e) {
    if (topo.is_boundary_edge(e)) continue;
    const auto [i, j] = topo.edges[e];
    const int row = int(h.edges.size());
    h.edges.push_back(e);
    const double e2 = (p[j] - p[i]).squaredNorm();
    double c = 0;
    for (int f : topo.edge_faces[e]) {
      const Face& F = topo.faces[f];
      const int k = F[0] != i && F[0] != j ? F[0] : F[1] != i && F[1] != j ? F[1] : F[2];
      const double ck = cot(k, i, j, f), cj = cot(j, k, i, f), ci = cot(i, j, k, f);
      c += 0.5 * ck;
      trip.emplace_back(row, i, 0.5 * cj / e2);
      trip.emplace_back(row, j, 0.5 * ci / e2);
      trip.emplace_back(row, k, -0.5 * (cj + ci) / e2);
    }
    c0.push_back(c);
  }
  h.A.resize(Eigen::Index(h.edges.size()), topo.num_vertices);
  h.A.setFromTriplets(trip.begin(), trip.end());
  h.c0 = Eigen::Map<Eigen::VectorXd>(c0.data(), Eigen::Index(c0.size()));
  return h;
}

CircumcenterLinear circumcenter_linear(const Point2& p0, const Point2& p1, const Point2& p2) {
  Eigen::Matrix2d M;
  M.row(0) = 2 * (p1 - p0).transpose();
  M.row(1) = 2 * (p2 - p0).transpose();
  const double det = M.determinant();
  if (!(std::abs(det) > 0)) throw GeometryError("circumcenter_linear: degenerate triangle");
  const Eigen::Matrix2d Mi = M.inverse();
  // rhs = [|p1|^2 - |p0|^2 - w1 + w0, |p2|^2 - |p0|^2 - w2 + w0]
  Eigen::Matrix<double, 2, 3> R;
  R << 1, -1, 0, 1, 0, -1;
  CircumcenterLinear c;
  c.C = Mi * R;
  c.c0 = Mi *
         Eigen::Vector2d(p1.squaredNorm() - p0.squaredNorm(), p2.squaredNorm() - p0.squaredNorm());
  return c;
}

PointSet point_set_of(const Triangulation& t) {
  PointSet ps;
  ps.points = t.points;
  ps.loops = t.loops;
  ps.supported = t.supported;
  ps.support_z = t.support_z;
  ps.convex = t.loops.size() == 1;
  if (ps.convex) {
    std::vector<Point2> poly;
    for (int v : t.loops[0])
      poly.push_back(t.points[v]);
    ps.convex = is_convex_polygon(poly);
  }
  return ps;
}

}  // namespace vaultgraph::geometry
