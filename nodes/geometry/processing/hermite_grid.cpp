// Bicubic Hermite interpolation on a regular grid (see hermite_grid.hpp).
#include "geometry/processing/hermite_grid.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/core/types.hpp"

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

// The cell of grid coordinate g along an axis of n nodes, clamped in double (no int
// conversion of a huge or NaN coordinate).
static int cell_of(double g, int n) {
  return g >= 0 ? (g < n - 2 ? int(g) : n - 2) : 0;
}

// The tensor product, u first. For corner row b of cell (i, j) and a u-basis u (values
// u[0], u[1] at corners 0, 1; slopes u[2], u[3]), the coefficients of v's value basis
// (A[b]) and of v's slope basis (B[b]):
//   A[b] = sum_a f u[a] + s f_x u[a + 2],   B[b] = sum_a s f_y u[a] + s^2 f_xy u[a + 2].
// Then a derivative of order (o_u, o_v) is sum_b A[b] v[b] + B[b] v[b + 2] with the u-basis
// of order o_u and the v-basis v of order o_v. For `orders` u-bases at once (the corners
// read once): u[o], A[o], B[o].
inline void HermiteGrid::in_u(int i, int j, int orders, const double* const* u,
                              double (*__restrict A)[2], double (*__restrict B)[2]) const {
  const double s = spacing_;
  for (int b = 0; b < 2; ++b) {
    const Node& n0 = nodes_[std::size_t(j + b) * nx_ + i];
    const Node& n1 = nodes_[std::size_t(j + b) * nx_ + i + 1];
    for (int o = 0; o < orders; ++o) {
      const double* w = u[o];
      A[o][b] = n0.f * w[0] + s * n0.fx * w[2] + n1.f * w[1] + s * n1.fx * w[3];
      B[o][b] = s * (n0.fy * w[0] + s * n0.fxy * w[2] + n1.fy * w[1] + s * n1.fxy * w[3]);
    }
  }
}

static double in_v(const double A[2], const double B[2], const double* v) {
  return A[0] * v[0] + B[0] * v[2] + A[1] * v[1] + B[1] * v[3];
}

double HermiteGrid::value(const Point2& q) const {
  // jet()'s value by the same operations (the same bits), without the derivatives
  const double gx = (q.x() - origin_.x()) / spacing_, gy = (q.y() - origin_.y()) / spacing_;
  const int i = cell_of(gx, nx_), j = cell_of(gy, ny_);
  const Basis U(gx - i), V(gy - j);
  const double* u[1] = {U.b};
  double A[1][2], B[1][2];
  in_u(i, j, 1, u, A, B);
  return in_v(A[0], B[0], V.b);
}

Jet2 HermiteGrid::jet(const Point2& q) const {
  const double gx = (q.x() - origin_.x()) / spacing_, gy = (q.y() - origin_.y()) / spacing_;
  const int i = cell_of(gx, nx_), j = cell_of(gy, ny_);
  const Basis U(gx - i), V(gy - j);
  const double* u[3] = {U.b, U.d, U.dd};  // u-derivatives of order 0, 1, 2
  double A[3][2], B[3][2];
  in_u(i, j, 3, u, A, B);
  const double s = spacing_;
  Jet2 r;
  r.value = in_v(A[0], B[0], V.b);
  r.gradient = Point2(in_v(A[1], B[1], V.b), in_v(A[0], B[0], V.d)) / s;
  const double fuv = in_v(A[1], B[1], V.d);
  r.hessian << in_v(A[2], B[2], V.b), fuv, fuv, in_v(A[0], B[0], V.dd);
  r.hessian /= s * s;
  return r;
}

}  // namespace vaultgraph::geometry
