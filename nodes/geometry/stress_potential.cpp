// Target stress potentials (see stress_potential.hpp).
// OpenMesh's VectorT default constructor leaves its data uninitialized on purpose; GCC 12 flags
// the instantiation inside PropertyT::push_back. Silence only that, only in this file.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
// clang-format off
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/ModifiedButterFlyT.hh>
// clang-format on

#include "geometry/stress_potential.hpp"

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

StressPotential butterfly_stress_potential(const Triangulation& t, int levels) {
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
  auto zz = std::make_shared<VertexData<double>>(std::move(z));
  StressPotential s;
  s.phi = [loc, zz](const Point2& q) { return loc->interpolate(*zz, q, true); };
  s.fd_step = ne ? 0.5 * len / ne : 1e-6;
  s.description = "butterfly x" + std::to_string(levels);
  return s;
}

}  // namespace vaultgraph::geometry
