// Target stress potentials (see stress_potential.hpp).
// OpenMesh's VectorT default constructor leaves its data uninitialized on purpose; GCC 12 flags
// the instantiation inside PropertyT::push_back. Silence only that, only in this file.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
// clang-format off
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/ModifiedButterFlyT.hh>
// clang-format on

#include "geometry/stress_potential.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "geometry/point_location.hpp"
#include "geometry/weights.hpp"

namespace vaultgraph::geometry {

using OMesh = OpenMesh::TriMesh_ArrayKernelT<OpenMesh::DefaultTraitsDouble>;

Point2 StressPotential::grad(const Point2& q) const {
  if (gradient) return gradient(q);
  const double h = fd_step;
  const Point2 ex(h, 0), ey(0, h);
  return Point2((phi(q + ex) - phi(q - ex)) / (2 * h), (phi(q + ey) - phi(q - ey)) / (2 * h));
}

StressPotential analytic_stress_potential(const Expression& phi, double fd_step) {
  StressPotential s;
  auto f = std::make_shared<Expression>(phi);
  s.phi = [f](const Point2& q) { return (*f)(q.x(), q.y()); };
  s.fd_step = fd_step;
  s.description = "analytic";
  return s;
}

namespace {

// Moving least squares over scattered (p, z): quadratic in (q - x), Gaussian weights.
struct Mls {
  VertexData<Point2> p;
  VertexData<double> z;
  double radius = 1;
  Point2 lo;
  int nx = 1, ny = 1;
  // the points sorted by bucket (row-major, buckets of size radius): bucket k holds
  // sorted[start[k] .. start[k + 1]), so a row of neighbouring buckets is one range
  struct Site {
    double x, y, z;
  };
  std::vector<Site> sorted;
  std::vector<int> start;
  std::shared_ptr<FaceLocator> fallback;

  void build() {
    lo = p[0];
    Point2 hi = p[0];
    for (const Point2& q : p) {
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
    nx = std::max(1, int((hi.x() - lo.x()) / radius) + 1);
    ny = std::max(1, int((hi.y() - lo.y()) / radius) + 1);
    start.assign(std::size_t(nx) * ny + 1, 0);
    for (const Point2& q : p)
      ++start[cell(q) + 1];
    for (std::size_t k = 0; k + 1 < start.size(); ++k)
      start[k + 1] += start[k];
    sorted.resize(p.size());
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < p.size(); ++i)
      sorted[fill[cell(p[i])]++] = {p[i].x(), p[i].y(), z[i]};
  }
  std::size_t cell(const Point2& q) const {
    const int x = std::clamp(int((q.x() - lo.x()) / radius), 0, nx - 1);
    const int y = std::clamp(int((q.y() - lo.y()) / radius), 0, ny - 1);
    return std::size_t(y) * nx + x;
  }
  double operator()(const Point2& q) const {
    double v;
    return fit(q, v, nullptr) ? v : fallback->interpolate(z, q, true);
  }
  // gradient of the quadratic fitted at q (its linear coefficients): one fit instead of the
  // four of central differences; central differences of operator() where the fit fails
  Point2 gradient(const Point2& q, double fd_step) const {
    double v;
    Point2 g;
    if (fit(q, v, &g)) return g;
    const Point2 ex(fd_step, 0), ey(0, fd_step);
    return Point2(((*this)(q + ex) - (*this)(q - ex)) / (2 * fd_step),
                  ((*this)(q + ey) - (*this)(q - ey)) / (2 * fd_step));
  }
  // the weighted least-squares quadratic around q: its value (and gradient) at q; false when
  // fewer than 6 points are near or the system is singular. Basis phi = (1, x, y, x^2, xy,
  // y^2) of d = (p - q) / radius, Gaussian weights exp(-|d|^2 radius^2 / s^2), s = radius / 2,
  // cut off at |d| = 1. M = sum w phi phi^T has only 15 distinct entries: the moments
  // sum w x^a y^b, a + b <= 4.
  bool fit(const Point2& q, double& value, Point2* grad) const {
    const int cx = std::clamp(int((q.x() - lo.x()) / radius), 0, nx - 1);
    const int cy = std::clamp(int((q.y() - lo.y()) / radius), 0, ny - 1);
    const int x0 = std::max(0, cx - 1), x1 = std::min(nx - 1, cx + 1);
    const double inv = 1 / radius;
    double m00 = 0, m10 = 0, m01 = 0, m20 = 0, m11 = 0, m02 = 0, m30 = 0, m21 = 0, m12 = 0, m03 = 0,
           m40 = 0, m31 = 0, m22 = 0, m13 = 0, m04 = 0;
    double b0 = 0, b1 = 0, b2 = 0, b3 = 0, b4 = 0, b5 = 0;
    int used = 0;
    for (int y = std::max(0, cy - 1); y <= std::min(ny - 1, cy + 1); ++y) {
      const int k0 = start[std::size_t(y) * nx + x0], k1 = start[std::size_t(y) * nx + x1 + 1];
      for (int k = k0; k < k1; ++k) {
        const Site& S = sorted[k];
        const double dx = (S.x - q.x()) * inv, dy = (S.y - q.y()) * inv;
        const double r2 = dx * dx + dy * dy;
        if (r2 > 1) continue;
        const double w = std::exp(-4 * r2);
        const double xx = dx * dx, xy = dx * dy, yy = dy * dy;
        m00 += w;
        m10 += w * dx;
        m01 += w * dy;
        m20 += w * xx;
        m11 += w * xy;
        m02 += w * yy;
        m30 += w * xx * dx;
        m21 += w * xx * dy;
        m12 += w * yy * dx;
        m03 += w * yy * dy;
        m40 += w * xx * xx;
        m31 += w * xx * xy;
        m22 += w * xx * yy;
        m13 += w * xy * yy;
        m04 += w * yy * yy;
        const double wz = w * S.z;
        b0 += wz;
        b1 += wz * dx;
        b2 += wz * dy;
        b3 += wz * xx;
        b4 += wz * xy;
        b5 += wz * yy;
        ++used;
      }
    }
    Eigen::Matrix<double, 6, 6> M;
    M << m00, m10, m01, m20, m11, m02,  //
        m10, m20, m11, m30, m21, m12,   //
        m01, m11, m02, m21, m12, m03,   //
        m20, m30, m21, m40, m31, m22,   //
        m11, m21, m12, m31, m22, m13,   //
        m02, m12, m03, m22, m13, m04;
    Eigen::Matrix<double, 6, 1> b;
    b << b0, b1, b2, b3, b4, b5;
    if (used >= 6) {
      Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(M);
      if (ldlt.info() == Eigen::Success &&
          std::abs(ldlt.vectorD().minCoeff()) > 1e-10 * M.trace()) {
        const Eigen::Matrix<double, 6, 1> c = ldlt.solve(b);
        if (c.allFinite()) {
          value = c[0];
          if (grad) *grad = Point2(c[1], c[2]) / radius;  // d = (p - q) / radius
          return true;
        }
      }
    }
    return false;
  }
};

}  // namespace

StressPotential butterfly_stress_potential(const Triangulation& t, int levels,
                                           ButterflyEvaluation eval) {
  if (levels < 0) throw GeometryError("butterfly_stress_potential: levels must be >= 0");
  const VertexData<double> Phi = lifted_heights(t.points, t.weights);  // Eq. 9
  OMesh mesh;
  std::vector<OMesh::VertexHandle> vh(t.points.size());
  std::vector<bool> used(t.points.size(), false);
  for (const Face& f : t.faces)
    for (int v : f)
      used[v] = true;
  for (std::size_t i = 0; i < t.points.size(); ++i)
    if (used[i]) vh[i] = mesh.add_vertex(OMesh::Point(t.points[i].x(), t.points[i].y(), Phi[i]));
  for (std::size_t k = 0; k < t.faces.size(); ++k) {
    const Face& f = t.faces[k];
    if (!mesh.add_face(vh[f[0]], vh[f[1]], vh[f[2]]).is_valid())
      throw GeometryError("butterfly_stress_potential: face " + std::to_string(k) +
                          " is not manifold");
  }
  if (levels > 0) {
    OpenMesh::Subdivider::Uniform::ModifiedButterflyT<OMesh> sub;
    sub.attach(mesh);
    sub(std::size_t(levels));
    sub.detach();
  }
  VertexData<Point2> p;
  VertexData<double> z;
  for (auto v : mesh.vertices()) {
    const auto q = mesh.point(v);
    p.emplace_back(q[0], q[1]);
    z.push_back(q[2]);
  }
  std::vector<Face> faces;
  double len = 0;
  int ne = 0;
  for (auto f : mesh.faces()) {
    Face F{};
    int k = 0;
    for (auto v : mesh.fv_range(f))
      F[k++] = v.idx();
    faces.push_back(F);
  }
  for (auto e : mesh.edges()) {  // xy length (the z of this mesh is Phi)
    const auto h = mesh.halfedge_handle(e, 0);
    const auto a = mesh.point(mesh.from_vertex_handle(h)), b = mesh.point(mesh.to_vertex_handle(h));
    len += std::hypot(a[0] - b[0], a[1] - b[1]);
    ++ne;
  }
  auto loc = std::make_shared<FaceLocator>(p, faces);
  StressPotential s;
  s.fd_step = ne ? 0.5 * len / ne : 1e-6;
  if (eval == ButterflyEvaluation::mls) {
    auto m = std::make_shared<Mls>();
    m->p = p;
    m->z = z;
    m->radius = 4 * s.fd_step;  // 2 x the mean subdivided edge
    m->fallback = loc;
    m->build();
    s.phi = [m](const Point2& q) { return (*m)(q); };
    s.gradient = [m, h = s.fd_step](const Point2& q) { return m->gradient(q, h); };
    s.description = "butterfly x" + std::to_string(levels) + ", mls";
  } else {
    auto zz = std::make_shared<VertexData<double>>(std::move(z));
    s.phi = [loc, zz](const Point2& q) { return loc->interpolate(*zz, q, true); };
    s.description = "butterfly x" + std::to_string(levels) + ", linear";
  }
  return s;
}

}  // namespace vaultgraph::geometry
