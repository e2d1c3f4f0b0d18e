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
  // tensor product, u first: per corner row b and u-derivative order o (basis Uo), the
  // coefficients of v's value basis (A) and of v's slope basis (B),
  //   A[o][b] = sum_a f Uo[a] + s f_x Uo[a + 2],  B[o][b] = sum_a s f_y Uo[a] + s^2 f_xy Uo[a + 2]
  // (Uo[a]: value at corner a, Uo[a + 2]: slope at corner a); then each derivative is a sum
  // over b with v's basis of the wanted order
  const double* Uo[3] = {U.b, U.d, U.dd};
  double A[3][2], B[3][2];
  for (int b = 0; b < 2; ++b) {
    const Node& n0 = nodes_[std::size_t(j + b) * nx_ + i];
    const Node& n1 = nodes_[std::size_t(j + b) * nx_ + i + 1];
    for (int o = 0; o < 3; ++o) {
      const double* u = Uo[o];
      A[o][b] = n0.f * u[0] + s * n0.fx * u[2] + n1.f * u[1] + s * n1.fx * u[3];
      B[o][b] = s * (n0.fy * u[0] + s * n0.fxy * u[2] + n1.fy * u[1] + s * n1.fxy * u[3]);
    }
  }
  const auto in_v = [&](int o, const double* v) {
    return A[o][0] * v[0] + B[o][0] * v[2] + A[o][1] * v[1] + B[o][1] * v[3];
  };
  const double f = in_v(0, V.b), fu = in_v(1, V.b), fuu = in_v(2, V.b);
  const double fv = in_v(0, V.d), fuv = in_v(1, V.d), fvv = in_v(0, V.dd);
  Jet2 r;
  r.value = f;
  r.gradient = Point2(fu, fv) / s;
  r.hessian << fuu, fuv, fuv, fvv;
  r.hessian /= s * s;
  return r;
}

}  // namespace vaultgraph::geometry
