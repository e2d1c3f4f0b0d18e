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
  std::vector<std::vector<int>> buckets;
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
    buckets.assign(std::size_t(nx) * ny, {});
    for (int i = 0; i < int(p.size()); ++i)
      buckets[cell(p[i])].push_back(i);
  }
  std::size_t cell(const Point2& q) const {
    const int x = std::clamp(int((q.x() - lo.x()) / radius), 0, nx - 1);
    const int y = std::clamp(int((q.y() - lo.y()) / radius), 0, ny - 1);
    return std::size_t(y) * nx + x;
  }
  double operator()(const Point2& q) const {
    const int cx = std::clamp(int((q.x() - lo.x()) / radius), 0, nx - 1);
    const int cy = std::clamp(int((q.y() - lo.y()) / radius), 0, ny - 1);
    Eigen::Matrix<double, 6, 6> M = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
    int used = 0;
    const double s = radius / 2;
    for (int y = std::max(0, cy - 1); y <= std::min(ny - 1, cy + 1); ++y)
      for (int x = std::max(0, cx - 1); x <= std::min(nx - 1, cx + 1); ++x)
        for (int i : buckets[std::size_t(y) * nx + x]) {
          const Point2 d = (p[i] - q) / radius;
          const double r2 = d.squaredNorm();
          if (r2 > 1) continue;
          const double wgt = std::exp(-r2 * radius * radius / (s * s));
          Eigen::Matrix<double, 6, 1> phi;
          phi << 1, d.x(), d.y(), d.x() * d.x(), d.x() * d.y(), d.y() * d.y();
          M += wgt * phi * phi.transpose();
          b += wgt * z[i] * phi;
          ++used;
        }
    if (used >= 6) {
      Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(M);
      if (ldlt.info() == Eigen::Success &&
          std::abs(ldlt.vectorD().minCoeff()) > 1e-10 * M.trace()) {
        const Eigen::Matrix<double, 6, 1> c = ldlt.solve(b);
        if (c.allFinite()) return c[0];
      }
    }
    return fallback->interpolate(z, q, true);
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
    s.description = "butterfly x" + std::to_string(levels) + ", mls";
  } else {
    auto zz = std::make_shared<VertexData<double>>(std::move(z));
    s.phi = [loc, zz](const Point2& q) { return loc->interpolate(*zz, q, true); };
    s.description = "butterfly x" + std::to_string(levels) + ", linear";
  }
  return s;
}

}  // namespace vaultgraph::geometry
