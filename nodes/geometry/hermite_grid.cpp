// Bicubic Hermite interpolation on a regular grid (see hermite_grid.hpp).
#include "geometry/hermite_grid.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/types.hpp"

namespace vaultgraph::geometry {

HermiteGrid::HermiteGrid(Point2 origin, double spacing, int nx, int ny)
    : origin_(origin), spacing_(spacing), nx_(nx), ny_(ny) {
  if (nx < 2 || ny < 2 || !(spacing > 0))
    throw GeometryError("HermiteGrid: needs at least 2 x 2 nodes and a positive spacing");
  nodes_.assign(std::size_t(nx) * ny, Node{0, 0, 0, 0});
}

void HermiteGrid::set(int i, int j, double f, const Point2& grad, double fxy) {
  nodes_[std::size_t(j) * nx_ + i] = {f, grad.x(), grad.y(), fxy};
}

namespace {

// The four cubic Hermite basis functions at t and their first and second derivatives:
// b[k] = {H0_0, H0_1, H1_0, H1_1}[k] (H0: value at 0 / 1, H1: slope at 0 / 1).
struct Basis {
  double b[4], d[4], dd[4];
  explicit Basis(double t) {
    const double t2 = t * t, t3 = t2 * t;
    b[0] = 2 * t3 - 3 * t2 + 1;
    b[1] = -2 * t3 + 3 * t2;
    b[2] = t3 - 2 * t2 + t;
    b[3] = t3 - t2;
    d[0] = 6 * t2 - 6 * t;
    d[1] = -6 * t2 + 6 * t;
    d[2] = 3 * t2 - 4 * t + 1;
    d[3] = 3 * t2 - 2 * t;
    dd[0] = 12 * t - 6;
    dd[1] = -12 * t + 6;
    dd[2] = 6 * t - 4;
    dd[3] = 6 * t - 2;
  }
};

}  // namespace

bool HermiteGrid::contains(const Point2& q) const {
  const Point2 d = (q - origin_) / spacing_;
  return d.x() >= 0 && d.y() >= 0 && d.x() <= nx_ - 1 && d.y() <= ny_ - 1;
}

Jet2 HermiteGrid::jet(const Point2& q) const {
  const double gx = (q.x() - origin_.x()) / spacing_, gy = (q.y() - origin_.y()) / spacing_;
  // the cell, clamped in double (no int conversion of a huge or NaN coordinate)
  const auto cell = [](double g, int n) { return g >= 0 ? (g < n - 2 ? int(g) : n - 2) : 0; };
  const int i = cell(gx, nx_), j = cell(gy, ny_);
  const Basis U(gx - i), V(gy - j);
  const double s = spacing_;
  // sum over the cell's corners (a, b): the value, u- and v-derivative coefficients
  double f = 0, fu = 0, fv = 0, fuu = 0, fuv = 0, fvv = 0;
  for (int b = 0; b < 2; ++b)
    for (int a = 0; a < 2; ++a) {
      const Node& n = nodes_[std::size_t(j + b) * nx_ + (i + a)];
      const double c[4] = {n.f, s * n.fx, s * n.fy, s * s * n.fxy};
      // basis index: value a, slope a + 2 in u; value b, slope b + 2 in v
      const int ua = a, us = a + 2, va = b, vs = b + 2;
      const auto term = [&](const double* bu, const double* bv) {
        return c[0] * bu[ua] * bv[va] + c[1] * bu[us] * bv[va] + c[2] * bu[ua] * bv[vs] +
               c[3] * bu[us] * bv[vs];
      };
      f += term(U.b, V.b);
      fu += term(U.d, V.b);
      fv += term(U.b, V.d);
      fuu += term(U.dd, V.b);
      fuv += term(U.d, V.d);
      fvv += term(U.b, V.dd);
    }
  Jet2 r;
  r.value = f;
  r.gradient = Point2(fu, fv) / s;
  r.hessian << fuu, fuv, fuv, fvv;
  r.hessian /= s * s;
  return r;
}

}  // namespace vaultgraph::geometry
