// Target stress potentials (see stress_potential.hpp).
// OpenMesh's VectorT default constructor leaves its data uninitialized on purpose; GCC 12 flags
// the instantiation inside PropertyT::push_back. Silence only that, only in this file.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
// clang-format off
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/ModifiedButterFlyT.hh>
// clang-format on

#include "geometry/processing/stress_potential.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/core/parallel.hpp"
#include "geometry/input/weights.hpp"
#include "geometry/triangulation/point_location.hpp"

namespace vaultgraph::geometry {

using OMesh = OpenMesh::TriMesh_ArrayKernelT<OpenMesh::DefaultTraitsDouble>;

// The moving-least-squares radius in median input edge lengths, and the node spacing of the
// tabulated estimate in radii (see ButterflyEvaluation::mls). Subdivision adds no information
// below the input's spacing, so the fit spans about one input edge: on the Fig. 6 set-up
// (exact quadratic Phi, 8 seeds) radius 0.5 / 1 / 1.25 / 1.5 input edges gave ODT mean force
// density changes of -18..-22 / -24..-25 / -25..-26 / -25..-27 % (analytic Phi: -26..-27 %);
// a spacing of one radius lost the C1 interpolant's accuracy (one seed: +17 %).
constexpr double kMlsRadius = 1.25;
constexpr double kTableSpacing = 0.5;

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
  double bucket = 1;  // >= radius, and at most 2048 buckets per side (a huge bounding box)
  Point2 lo;
  int nx = 1, ny = 1;
  // the points sorted by bucket (row-major, buckets of size `bucket`): bucket k holds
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
    bucket = std::max(radius, std::max(hi.x() - lo.x(), hi.y() - lo.y()) / 2048);
    nx = std::max(1, int((hi.x() - lo.x()) / bucket) + 1);
    ny = std::max(1, int((hi.y() - lo.y()) / bucket) + 1);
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
  // the bucket index of coordinate v along an axis of n buckets from v0 (clamped in double:
  // no int conversion of a huge or NaN value)
  int index(double v, double v0, int n) const {
    const double t = (v - v0) / bucket;
    return t >= 0 ? (t < n - 1 ? int(t) : n - 1) : 0;
  }
  std::size_t cell(const Point2& q) const {
    return std::size_t(index(q.y(), lo.y(), ny)) * nx + index(q.x(), lo.x(), nx);
  }
  double operator()(const Point2& q) const {
    Jet2 j;
    return fit(q, 1, j) ? j.value : fallback->interpolate(z, q, true);
  }
  // gradient of the quadratic fitted at q (its linear coefficients): one fit instead of the
  // four of central differences; central differences of operator() where the fit fails
  Point2 gradient(const Point2& q, double fd_step) const {
    Jet2 j;
    if (fit(q, 1, j)) return j.gradient;
    const Point2 ex(fd_step, 0), ey(0, fd_step);
    return Point2(((*this)(q + ex) - (*this)(q - ex)) / (2 * fd_step),
                  ((*this)(q + ey) - (*this)(q - ey)) / (2 * fd_step));
  }
  // the fit at q with the radius widened 1x, 2x, 4x, ... until it succeeds (grid nodes in
  // holes or beyond the domain), at most to the whole point set; the mean z with zero
  // derivatives when even that fails (fewer than 6 points, or all collinear)
  Jet2 widening_fit(const Point2& q) const {
    Jet2 j;
    for (int scale = 1;; scale *= 2) {
      if (fit(q, scale, j)) return j;
      if (scale * radius > 2 * std::max(nx, ny) * bucket) break;
    }
    j = Jet2{};
    for (double v : z)
      j.value += v / double(z.size());
    return j;
  }

  // the weighted least-squares quadratic around q, its value, gradient and Hessian at q;
  // false when fewer than 6 points are near or the system is singular. Basis (1, x, y, x^2,
  // xy, y^2) of d = (p - q) / R, R = scale x radius, Gaussian weights exp(-4 |d|^2) cut off
  // at |d| = 1. M = sum w phi phi^T has only 15 distinct entries: the moments sum w x^a y^b,
  // a + b <= 4.
  bool fit(const Point2& q, int scale, Jet2& out) const {
    const double R = scale * radius;
    const int cx = index(q.x(), lo.x(), nx), cy = index(q.y(), lo.y(), ny);
    const int reach = int(std::ceil(R / bucket));  // buckets each side within R
    const int x0 = std::max(0, cx - reach), x1 = std::min(nx - 1, cx + reach);
    const double inv = 1 / R;
    double m00 = 0, m10 = 0, m01 = 0, m20 = 0, m11 = 0, m02 = 0, m30 = 0, m21 = 0, m12 = 0, m03 = 0,
           m40 = 0, m31 = 0, m22 = 0, m13 = 0, m04 = 0;
    double b0 = 0, b1 = 0, b2 = 0, b3 = 0, b4 = 0, b5 = 0;
    int used = 0;
    for (int y = std::max(0, cy - reach); y <= std::min(ny - 1, cy + reach); ++y) {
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
    if (used < 6) return false;
    Eigen::Matrix<double, 6, 6> M;
    M << m00, m10, m01, m20, m11, m02,  //
        m10, m20, m11, m30, m21, m12,   //
        m01, m11, m02, m21, m12, m03,   //
        m20, m30, m21, m40, m31, m22,   //
        m11, m21, m12, m31, m22, m13,   //
        m02, m12, m03, m22, m13, m04;
    Eigen::Matrix<double, 6, 1> b;
    b << b0, b1, b2, b3, b4, b5;
    const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(M);
    if (ldlt.info() != Eigen::Success || !(std::abs(ldlt.vectorD().minCoeff()) > 1e-10 * M.trace()))
      return false;
    const Eigen::Matrix<double, 6, 1> c = ldlt.solve(b);
    if (!c.allFinite()) return false;
    // back from d = (p - q) / R: c0 + c1 dx + c2 dy + c3 dx^2 + c4 dx dy + c5 dy^2
    out.value = c[0];
    out.gradient = Point2(c[1], c[2]) * inv;
    out.hessian << 2 * c[3], c[4], c[4], 2 * c[5];
    out.hessian *= inv * inv;
    return true;
  }
};

}  // namespace

StressPotential butterfly_stress_potential(const Triangulation& t, int levels,
                                           ButterflyEvaluation eval) {
  if (levels < 0) throw GeometryError("butterfly_stress_potential: levels must be >= 0");
  if (t.faces.empty())
    throw GeometryError("butterfly_stress_potential: the triangulation has no faces");
  const VertexData<double> Phi = lifted_heights(t.points, t.weights);  // Eq. 9
  // the typical xy edge: the median over the faces' edges (a mean is dragged up by the long
  // edges that a sparsely sampled boundary makes: 0.45 for h = 0.1 on a thin diagonal strip)
  std::vector<double> edges;
  edges.reserve(3 * t.faces.size());
  for (const Face& f : t.faces)
    for (int k = 0; k < 3; ++k)
      edges.push_back((t.points[f[k]] - t.points[f[(k + 1) % 3]]).norm());
  double input_edge = 1;
  if (!edges.empty()) {
    std::nth_element(edges.begin(), edges.begin() + edges.size() / 2, edges.end());
    input_edge = edges[edges.size() / 2];
  }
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
    // room for the subdivided mesh up front: each level adds a vertex per edge, and turns
    // E, F into 2E + 3F, 4F
    std::size_t nv = mesh.n_vertices(), ne = mesh.n_edges(), nf = mesh.n_faces();
    for (int l = 0; l < levels; ++l) {
      nv += ne;
      ne = 2 * ne + 3 * nf;
      nf *= 4;
    }
    mesh.reserve(nv, ne, nf);
    OpenMesh::Subdivider::Uniform::ModifiedButterflyT<OMesh> sub;
    sub.attach(mesh);
    sub(std::size_t(levels));
    sub.detach();
  }
  VertexData<Point2> p;
  VertexData<double> z;
  p.reserve(mesh.n_vertices());
  z.reserve(mesh.n_vertices());
  for (auto v : mesh.vertices()) {
    const auto q = mesh.point(v);
    p.emplace_back(q[0], q[1]);
    z.push_back(q[2]);
  }
  double len = 0;
  for (auto e : mesh.edges()) {  // xy length (the z of this mesh is Phi)
    const auto h = mesh.halfedge_handle(e, 0);
    const auto a = mesh.point(mesh.from_vertex_handle(h)), b = mesh.point(mesh.to_vertex_handle(h));
    len += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]));
  }
  StressPotential s;
  s.fd_step = mesh.n_edges() ? 0.5 * len / double(mesh.n_edges()) : 1e-6;
  // point location in the subdivided mesh (the linear evaluation, and the direct fit's
  // fallback where it fails)
  auto locator = [&] {
    std::vector<Face> faces;
    faces.reserve(mesh.n_faces());
    for (auto f : mesh.faces()) {
      Face F{};
      int k = 0;
      for (auto v : mesh.fv_range(f))
        F[k++] = v.idx();
      faces.push_back(F);
    }
    return std::make_shared<FaceLocator>(p, faces);
  };
  if (eval == ButterflyEvaluation::linear) {
    auto loc = locator();
    auto zz = std::make_shared<VertexData<double>>(std::move(z));
    s.phi = [loc, zz](const Point2& q) { return loc->interpolate(*zz, q, true); };
    s.description = "butterfly x" + std::to_string(levels) + ", linear";
    return s;
  }
  auto m = std::make_shared<Mls>();
  m->radius = kMlsRadius * input_edge;
  // tabulated: nodes every kTableSpacing x radius over the bounding box, one cell beyond it;
  // only those near a vertex are fitted (the two rings of cells around every vertex's cell):
  // the cost follows the mesh, not its bounding box (a thin diagonal strip, an L-shape)
  const double spacing = kTableSpacing * m->radius;
  Point2 lo = p[0], hi = p[0];
  for (const Point2& q : p) {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  lo -= Point2(spacing, spacing);
  const double gxd = std::ceil((hi.x() - lo.x()) / spacing) + 2;
  const double gyd = std::ceil((hi.y() - lo.y()) / spacing) + 2;
  // beyond 2e7 nodes (640 MB, a tiny mesh in a huge bounding box) the fit runs per point
  const bool too_large = !(gxd * gyd <= 2e7);
  if (eval == ButterflyEvaluation::mls_direct || too_large) {
    m->fallback = locator();
    m->p = std::move(p);
    m->z = std::move(z);
    m->build();
    s.phi = [m](const Point2& q) { return (*m)(q); };
    s.gradient = [m, h = s.fd_step](const Point2& q) { return m->gradient(q, h); };
    s.description =
        "butterfly x" + std::to_string(levels) + ", mls (direct" +
        (eval == ButterflyEvaluation::mls_direct ? ")" : ": the grid would be too large)");
    return s;
  }
  m->p = std::move(p);
  m->z = std::move(z);
  m->build();
  const int gx = int(gxd), gy = int(gyd);
  auto grid = std::make_shared<HermiteGrid>(lo, spacing, gx, gy);
  std::vector<char> near(std::size_t(gx) * gy, 0);
  for (const Point2& q : m->p) {
    const int ci = int((q.x() - lo.x()) / spacing), cj = int((q.y() - lo.y()) / spacing);
    for (int j = std::max(0, cj - 2); j <= std::min(gy - 1, cj + 3); ++j)
      for (int i = std::max(0, ci - 2); i <= std::min(gx - 1, ci + 3); ++i)
        near[std::size_t(j) * gx + i] = 1;
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // chunks of 256 nodes (~0.4 ms of fits): Fig. 6c's 784 nodes on both cores, 0.5 ms less
  // with the workers awake and no slower after they slept (measured: a 200 ms pause first)
  parallel_chunks(gx * gy, 256, [&](int k0, int k1) {
    for (int k = k0; k < k1; ++k) {
      const int i = k % gx, j = k / gx;
      if (!near[k]) {
        grid->set(i, j, nan, Point2(nan, nan), nan);  // far from the mesh: never interpolated
        continue;
      }
      const Jet2 J = m->widening_fit(grid->node(i, j));
      grid->set(i, j, J.value, J.gradient, J.hessian(0, 1));
    }
  });
  // a point whose cell touches an unfitted node (beyond the mesh), or outside the grid's
  // rectangle, gets the fit itself
  auto jet = [grid, m](const Point2& q) {
    if (!grid->contains(q)) return m->widening_fit(q);
    const Jet2 j = grid->jet(q);
    return std::isfinite(j.value) ? j : m->widening_fit(q);
  };
  s.phi = [grid, m](const Point2& q) {  // the jet's value, without its derivatives
    const double v = grid->contains(q) ? grid->value(q) : std::nan("");
    return std::isfinite(v) ? v : m->widening_fit(q).value;
  };
  s.gradient = [jet](const Point2& q) { return jet(q).gradient; };
  s.jet = jet;
  s.description = "butterfly x" + std::to_string(levels) + ", mls";
  return s;
}

}  // namespace vaultgraph::geometry
