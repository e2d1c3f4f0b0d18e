// Mesh envelopes against the parametric dome they are sampled from: the linear interpolation
// on the located triangle agrees with the spheres to the mesh's discretisation error (and the
// error falls by about 4 when the mesh is refined twice), outside the plan contains() is false.
#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>

#include "geometry/assessment/mesh_envelope.hpp"
#include "geometry/assessment/parametric_envelopes.hpp"
#include "geometry/io/mesh_read.hpp"

using namespace vaultgraph::geometry;

namespace {

/// OBJ text of the sphere z = sqrt(r^2 - rho^2) over the disk rho <= r: a centre vertex,
/// `rings` rings of `sectors` vertices, quads split into triangles (read back by our reader).
MeshData sphere_mesh(double r, int rings, int sectors) {
  std::ostringstream obj;
  obj.precision(17);
  obj << "v 0 0 " << r << "\n";
  for (int k = 1; k <= rings; ++k)
    for (int j = 0; j < sectors; ++j) {
      const double rho = r * k / rings, th = 2 * M_PI * j / sectors;
      obj << "v " << rho * std::cos(th) << " " << rho * std::sin(th) << " "
          << std::sqrt(std::max(0.0, r * r - rho * rho)) << "\n";
    }
  auto id = [&](int k, int j) { return k == 0 ? 1 : 2 + (k - 1) * sectors + (j % sectors); };
  for (int j = 0; j < sectors; ++j)
    obj << "f 1 " << id(1, j) << " " << id(1, j + 1) << "\n";
  for (int k = 1; k < rings; ++k)
    for (int j = 0; j < sectors; ++j)
      obj << "f " << id(k, j) << " " << id(k + 1, j) << " " << id(k + 1, j + 1) << " "
          << id(k, j + 1) << "\n";
  return read_mesh_text(obj.str(), ".obj", "sphere.obj");
}

/// The largest difference of the mesh envelope's bounds from the dome's at plan points
/// within rho_max.
double max_error(const Envelope& mesh, const Envelope& dome, double rho_max) {
  double err = 0;
  for (int i = 1; i <= 20; ++i)
    for (int j = 0; j < 37; ++j) {
      const double rho = rho_max * i / 20, th = 0.1 + 2 * M_PI * j / 37;
      const Point2 p(rho * std::cos(th), rho * std::sin(th));
      const EnvelopeBounds a = mesh.bounds(p, 1), b = dome.bounds(p, 1);
      err = std::max({err, std::abs(a.lo - b.lo), std::abs(a.hi - b.hi)});
    }
  return err;
}

}  // namespace

TEST_CASE("intrados and extrados meshes sampled from a dome agree with it", "[envelope]") {
  const double R = 5, t = 0.5;
  DomeParams p;
  p.radius = R, p.rise = R, p.thickness = t;
  const auto dome = make_dome_envelope(p);
  double previous = 0;
  for (int n : {12, 24}) {
    const auto mesh =
        make_mesh_envelope(sphere_mesh(R - t / 2, n, 4 * n), sphere_mesh(R + t / 2, n, 4 * n), 0.0);
    CHECK(mesh->kind() == "meshes");
    const double err = max_error(*mesh, *dome, 0.85 * (R - t / 2));
    INFO("rings " << n << ": max error " << err);
    CHECK(err < 8.0 / (n * n));                   // h^2 |z''| / 8, z'' growing towards the rim
    if (previous > 0) CHECK(err < previous / 3);  // second order in the mesh size
    previous = err;
    // The springing ring: only the extrados is above the plan point, lo is the springing.
    const EnvelopeBounds ring = mesh->bounds(Point2(0, R), 1.0);
    CHECK(ring.lo == 0.0);
    CHECK(ring.hi > 0.5);  // the chord below the extrados' vertical tangent at the rim
    CHECK(ring.hi < dome->bounds(Point2(0, R), 1.0).hi);
    CHECK(mesh->contains(Point2(0, R)));
    CHECK_FALSE(mesh->contains(Point2(0, 1.01 * (R + t / 2))));
    CHECK_FALSE(mesh->contains(Point2(40, 0)));
    CHECK(mesh->bounds(Point2(40, 0), 1.0).hi == 0.0);
    // s scales the thickness about the mean of the two surfaces.
    const Point2 q(1.2, -0.7);
    const EnvelopeBounds b1 = mesh->bounds(q, 1), b2 = mesh->bounds(q, 2);
    CHECK((b2.hi - b2.lo) == Approx(2 * (b1.hi - b1.lo)));
    CHECK((b2.hi + b2.lo) == Approx(b1.hi + b1.lo));
    CHECK(b1.dhi_ds == Approx((b1.hi - b1.lo) / 2));
    // The self-weight of the column equals the normal thickness times the area factor.
    CHECK(mesh->weight_per_plan_area(q, 1, 20) == Approx(20 * (b1.hi - b1.lo)));
    CHECK(mesh->thickness(q) == Approx(t).epsilon(0.02));
    const Point2 g = mesh->middle_gradient(q), gd = dome->middle_gradient(q);
    CHECK((g - gd).norm() < 0.05);
    // The outline is the intrados' boundary polygon, counter-clockwise.
    const auto loops = mesh->springing_outline(100.0);
    REQUIRE(loops.size() == 1);
    CHECK(loops[0].size() == static_cast<size_t>(4 * n));
    CHECK((loops[0][1] - loops[0][0]).x() * (loops[0][2] - loops[0][1]).y() -
              (loops[0][1] - loops[0][0]).y() * (loops[0][2] - loops[0][1]).x() >
          0);
    for (const Point2& v : loops[0])
      CHECK(v.norm() == Approx(R - t / 2));
  }
}

TEST_CASE("a middle-surface mesh and a thickness give the dome's spheres", "[envelope]") {
  const double R = 5, t = 0.5;
  DomeParams p;
  p.radius = R, p.rise = R, p.thickness = t;
  const auto dome = make_dome_envelope(p);
  const auto mesh = make_middle_mesh_envelope(sphere_mesh(R, 32, 128), t, std::nan(""));
  CHECK(mesh->springing_height() == Approx(0).margin(1e-12));
  // Away from the rim the vertical half extent (t/2) sqrt(1 + |grad|^2) matches the spheres
  // to O(t^2 / R) plus the discretisation error.
  CHECK(max_error(*mesh, *dome, 0.7 * R) < 0.02);
  CHECK(mesh->thickness(Point2(1, 1)) == t);
  CHECK_FALSE(mesh->contains(Point2(R + 0.01, 0)));
  CHECK_THROWS_WITH(make_middle_mesh_envelope(sphere_mesh(R, 4, 8), 0, 0),
                    Catch::Matchers::Contains("thickness must be a positive"));
}
