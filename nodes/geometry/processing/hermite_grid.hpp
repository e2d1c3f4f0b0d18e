// A C1 function on a rectangle from samples on a regular grid: bicubic Hermite patches
// (Ferguson / Coons). Each node stores f, f_x, f_y and f_xy; on the cell [x_i, x_i+1] x
// [y_j, y_j+1] with local coordinates u, v in [0, 1] (spacing s),
//
//   f(u, v) = sum_{a, b in {0, 1}} [ f_ab H0_a(u) H0_b(v) + s f_x,ab H1_a(u) H0_b(v)
//                                   + s f_y,ab H0_a(u) H1_b(v) + s^2 f_xy,ab H1_a(u) H1_b(v) ]
//
// with the cubic Hermite basis H0_0 = 2t^3 - 3t^2 + 1, H0_1 = -2t^3 + 3t^2, H1_0 = t^3 - 2t^2
// + t, H1_1 = t^3 - t^2. Values and first derivatives are continuous across cells (C1), a
// bicubic polynomial is reproduced exactly, and an evaluation costs a few dozen flops (no
// search: the cell follows from the coordinates). Points outside the grid use the nearest
// boundary cell's polynomial (extrapolation).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "geometry/core/types.hpp"

namespace vaultgraph::geometry {

/// Value, gradient and Hessian of a function at one point.
struct Jet2 {
  double value = 0;
  Point2 gradient = Point2::Zero();
  Eigen::Matrix2d hessian = Eigen::Matrix2d::Zero();
};

class HermiteGrid {
 public:
  /// nx x ny nodes (each >= 2) at origin + (i, j) spacing.
  HermiteGrid(Point2 origin, double spacing, int nx, int ny);

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  Point2 node(int i, int j) const { return origin_ + spacing_ * Point2(i, j); }
  /// Sets node (i, j)'s data: f, grad f and the mixed derivative f_xy.
  void set(int i, int j, double f, const Point2& grad, double fxy);

  /// q within the nodes' rectangle (outside it, jet() extrapolates the nearest cell).
  bool contains(const Point2& q) const;
  /// The interpolant's value, gradient and Hessian at q (Hessian: piecewise, not continuous).
  /// A NaN in any of the cell's corner data makes the result NaN.
  Jet2 jet(const Point2& q) const;
  /// jet(q).value alone (the same bits, a third of the work).
  double value(const Point2& q) const;
  double operator()(const Point2& q) const { return value(q); }

 private:
  struct Node {
    double f, fx, fy, fxy;
  };
  // cell (i, j)'s corner rows combined with the u-basis u (see hermite_grid.cpp)
  void in_u(int i, int j, int orders, const double* const* u, double (*A)[2], double (*B)[2]) const;
  Point2 origin_;
  double spacing_;
  int nx_, ny_;
  std::vector<Node> nodes_;  // row-major: j * nx + i
};

}  // namespace vaultgraph::geometry
