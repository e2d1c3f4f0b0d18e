// Exact tributary self-weight (Eq. A7 of tributary_loads.hpp): each plan triangle cut into
// m^2 similar triangles (barycentric grid), each lifted onto the middle surface.
#include "geometry/assessment/tributary_loads.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace vaultgraph::geometry {

VertexData<double> tributary_self_weight(const VertexData<Point2>& points,
                                         const std::vector<Face>& faces, const Envelope& envelope,
                                         double density, int subdivisions) {
  if (subdivisions < 1) throw GeometryError("tributary load subdivisions must be >= 1");
  const int m = subdivisions;
  VertexData<double> f(points.size(), 0.0);
  for (const Face& face : faces) {
    const Point2 &a = points[face[0]], &b = points[face[1]], &c = points[face[2]];
    // grid point (i, j) = a + (i (b - a) + j (c - a)) / m lifted onto z_m, i + j <= m
    const auto lifted = [&](int i, int j) {
      const Point2 p = a + (static_cast<double>(i) * (b - a) + static_cast<double>(j) * (c - a)) /
                               static_cast<double>(m);
      return Point3(p.x(), p.y(), envelope.middle(p));
    };
    // one small triangle: area of the lifted triangle * t at its centroid, shared by the hat
    // functions phi = barycentric coordinates of the centroid (sum 1)
    const auto add = [&](int i0, int j0, int i1, int j1, int i2, int j2) {
      const Point3 p0 = lifted(i0, j0), p1 = lifted(i1, j1), p2 = lifted(i2, j2);
      const double area = 0.5 * (p1 - p0).cross(p2 - p0).norm();
      const double bi = (i0 + i1 + i2) / (3.0 * m), bj = (j0 + j1 + j2) / (3.0 * m);
      const Point2 centroid = a + bi * (b - a) + bj * (c - a);
      const double w = density * envelope.thickness(centroid) * area;
      f[face[0]] += w * (1 - bi - bj);
      f[face[1]] += w * bi;
      f[face[2]] += w * bj;
    };
    for (int i = 0; i < m; ++i)
      for (int j = 0; i + j < m; ++j) {
        add(i, j, i + 1, j, i, j + 1);
        if (i + j + 1 < m) add(i + 1, j, i + 1, j + 1, i, j + 1);
      }
  }
  return f;
}

}  // namespace vaultgraph::geometry
