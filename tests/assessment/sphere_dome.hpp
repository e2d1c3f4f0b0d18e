// Test fixtures for the thrust-in-envelope tests: a spherical dome envelope written here from
// its definition (independent of the Envelope node's own families), and the hexagonal ring
// triangulations of the dome's plan used by the prototype (1 + 3 k (k + 1) vertices:
// 61, 127, 331 for k = 4, 6, 10), supported on the outer ring r = R.
#pragma once

#include <cmath>

#include "geometry/assessment/envelope.hpp"
#include "geometry/input/point_set.hpp"
#include "geometry/triangulation/triangulation.hpp"

namespace fixtures {
using namespace vaultgraph::geometry;

/// Hemispherical (or, with a springing below the centre, shallow) dome: middle surface the
/// sphere of radius R centred at (0, 0, c), intrados and extrados the spheres R -+ s t / 2;
/// the springing plane z = 0 (c = 0: hemisphere). Plan: the disc r <= R + t/2 cut at z = 0.
class SphereDome : public Envelope {
 public:
  SphereDome(double radius, double thickness, double centre_z = 0)
      : R_(radius), t_(thickness), c_(centre_z) {}
  std::string kind() const override { return "dome"; }
  double middle(const Point2& p) const override { return cap(R_, p.squaredNorm()); }
  Point2 middle_gradient(const Point2& p) const override {
    const double h = std::sqrt(std::max(0.0, R_ * R_ - p.squaredNorm()));
    if (h == 0) return Point2(INFINITY, INFINITY);
    return -p / h;
  }
  double thickness(const Point2&) const override { return t_; }
  EnvelopeBounds bounds(const Point2& p, double s) const override {
    EnvelopeBounds b;
    sphere(R_ - 0.5 * s * t_, -0.5 * t_, p.squaredNorm(), b.lo, b.dlo_ds, b.d2lo_ds2);
    sphere(R_ + 0.5 * s * t_, 0.5 * t_, p.squaredNorm(), b.hi, b.dhi_ds, b.d2hi_ds2);
    return b;
  }
  bool contains(const Point2& p) const override {
    return p.squaredNorm() <= (R_ + t_ / 2) * (R_ + t_ / 2) - c_ * c_;
  }
  double springing_height() const override { return 0; }
  std::vector<std::vector<Point2>> springing_outline(double) const override { return {}; }

 private:
  // z = c + sqrt(a^2 - r^2) clamped at the springing 0; a = R + k s: derivatives in s
  // dz/ds = a k / h, d2z/ds2 = k^2 / h - a^2 k^2 / h^3 = -k^2 r^2 / h^3
  void sphere(double a, double k, double r2, double& z, double& dz, double& d2z) const {
    const double h2 = a * a - r2;
    const double h = h2 > 0 ? std::sqrt(h2) : 0;
    z = c_ + h;
    if (z <= 0) {  // below the springing, or the sphere does not reach above p
      z = 0;
      dz = d2z = 0;
      return;
    }
    dz = a * k / h;
    d2z = -k * k * r2 / (h * h * h);
  }
  double cap(double a, double r2) const {
    return std::max(0.0, c_ + std::sqrt(std::max(0.0, a * a - r2)));
  }
  double R_, t_, c_;
};

/// The last `count` points of ps as its outer loop, supported at z = 0; triangulated (regular,
/// weights 0 = Delaunay).
inline Triangulation supported_on_outer_ring(PointSet& ps, int count) {
  const int n = static_cast<int>(ps.points.size());
  std::vector<int> outer;
  for (int i = n - count; i < n; ++i)
    outer.push_back(i);
  ps.loops = {outer};
  ps.supported.assign(n, false);
  for (int i : outer)
    ps.supported[i] = true;
  ps.support_z.assign(n, 0.0);
  ps.convex = true;
  return regular_triangulation(ps, VertexData<double>(n, 0.0));
}

/// Centre + rings of 6k points at radii R k / rings (k = 1..rings); the outer ring supported
/// at z = 0. Triangulated (regular, weights 0 = Delaunay).
inline Triangulation ring_dome_triangulation(double R, int rings, double twist = 0.0) {
  PointSet ps;
  ps.points.push_back(Point2::Zero());
  for (int k = 1; k <= rings; ++k)
    for (int a = 0; a < 6 * k; ++a) {
      const double phi = 2 * M_PI * (a + (k % 2) * twist) / (6 * k);
      ps.points.push_back(R * k / rings * Point2(std::cos(phi), std::sin(phi)));
    }
  return supported_on_outer_ring(ps, 6 * rings);
}

/// Centre + rings of `meridians` points each at radii R k / rings, all on the same meridians
/// (compas_tno's radial diagram, triangulated): straight radial edges, so lunes — meridians
/// with no hoop force — exist in the network; the outer ring supported at z = 0. graded: the
/// rings equally spaced in colatitude on the hemisphere (r_k = R sin(pi k / (2 rings))), dense
/// where the weight per plan area is (the rim), instead of equally spaced in plan.
inline Triangulation radial_dome_triangulation(double R, int rings, int meridians,
                                               bool graded = false) {
  PointSet ps;
  ps.points.push_back(Point2::Zero());
  for (int k = 1; k <= rings; ++k)
    for (int a = 0; a < meridians; ++a) {
      const double phi = 2 * M_PI * a / meridians;
      const double radius = graded ? R * std::sin(M_PI / 2 * k / rings) : R * k / rings;
      ps.points.push_back(radius * Point2(std::cos(phi), std::sin(phi)));
    }
  return supported_on_outer_ring(ps, meridians);
}

}  // namespace fixtures

namespace fixtures {

/// Constant bounds lo <= z <= hi (scaled about their middle by s), middle (lo + hi) / 2:
/// an envelope that never binds, for tests of the equilibrium part alone.
class BandEnvelope : public Envelope {
 public:
  BandEnvelope(double lo, double hi) : lo_(lo), hi_(hi) {}
  std::string kind() const override { return "band"; }
  double middle(const Point2&) const override { return 0.5 * (lo_ + hi_); }
  Point2 middle_gradient(const Point2&) const override { return Point2::Zero(); }
  double thickness(const Point2&) const override { return hi_ - lo_; }
  EnvelopeBounds bounds(const Point2& p, double s) const override {
    EnvelopeBounds b;
    b.lo = middle(p) - 0.5 * s * (hi_ - lo_);
    b.hi = middle(p) + 0.5 * s * (hi_ - lo_);
    b.dlo_ds = -0.5 * (hi_ - lo_);
    b.dhi_ds = 0.5 * (hi_ - lo_);
    return b;
  }
  bool contains(const Point2&) const override { return true; }
  double springing_height() const override { return 0; }
  std::vector<std::vector<Point2>> springing_outline(double) const override { return {}; }

 private:
  double lo_, hi_;
};

}  // namespace fixtures
