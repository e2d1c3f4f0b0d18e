// Exact predicates through CGAL's Epick kernel (see predicates.hpp), with a floating-point
// filter in front of the power test: Epick has a static filter for orientation but evaluates
// the power test in interval arithmetic (a rounding-mode switch per call), which dominated the
// flip algorithm's time. The filter is Shewchuk's incircle bound ("Adaptive Precision
// Floating-Point Arithmetic", 1997, iccerrboundA = (10 + 96 eps) eps) with the lifted term
// |d|^2 + |w_a - w_d| in place of |d|^2 and a factor 4 of slack; when it cannot decide, CGAL does.
#include "geometry/triangulation/predicates.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cmath>
#include <limits>

namespace vaultgraph::geometry {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

int orientation(const Point2& a, const Point2& b, const Point2& c) {
  return static_cast<int>(CGAL::orientation(K::Point_2(a.x(), a.y()), K::Point_2(b.x(), b.y()),
                                            K::Point_2(c.x(), c.y())));
}

namespace {

int exact_power_side(const Point2& a, double wa, const Point2& b, double wb, const Point2& c,
                     double wc, const Point2& d, double wd) {
  static const K kernel;
  const auto pred = kernel.power_side_of_oriented_power_circle_2_object();
  const K::Weighted_point_2 A(K::Point_2(a.x(), a.y()), wa), B(K::Point_2(b.x(), b.y()), wb),
      C(K::Point_2(c.x(), c.y()), wc), D(K::Point_2(d.x(), d.y()), wd);
  // CGAL: ON_POSITIVE_SIDE = inside the (oriented CCW) power circle
  return static_cast<int>(pred(A, B, C, D));
}

}  // namespace

int power_side(const Point2& a, double wa, const Point2& b, double wb, const Point2& c, double wc,
               const Point2& d, double wd) {
  // relative to d: the lifted heights |q - d|^2 - (w_q - w_d); d is inside the power circle of
  // the CCW triangle iff det [x y lift] over a, b, c is > 0
  const double adx = a.x() - d.x(), ady = a.y() - d.y(), bdx = b.x() - d.x(), bdy = b.y() - d.y(),
               cdx = c.x() - d.x(), cdy = c.y() - d.y();
  const double aw = wa - wd, bw = wb - wd, cw = wc - wd;
  const double alift = adx * adx + ady * ady - aw, blift = bdx * bdx + bdy * bdy - bw,
               clift = cdx * cdx + cdy * cdy - cw;
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy, cdxady = cdx * ady, adxcdy = adx * cdy,
               adxbdy = adx * bdy, bdxady = bdx * ady;
  const double det =
      alift * (bdxcdy - cdxbdy) + blift * (cdxady - adxcdy) + clift * (adxbdy - bdxady);
  const double permanent =
      (std::abs(bdxcdy) + std::abs(cdxbdy)) * (adx * adx + ady * ady + std::abs(aw)) +
      (std::abs(cdxady) + std::abs(adxcdy)) * (bdx * bdx + bdy * bdy + std::abs(bw)) +
      (std::abs(adxbdy) + std::abs(bdxady)) * (cdx * cdx + cdy * cdy + std::abs(cw));
  constexpr double eps = std::numeric_limits<double>::epsilon() / 2;
  constexpr double bound = 4 * (10 + 96 * eps) * eps;
  // (permanent not tiny: the relative bound ignores underflow; not finite: let CGAL decide)
  if (permanent > 1e-280 && permanent < 1e280) {
    const double err = bound * permanent;
    if (det > err) return 1;
    if (-det > err) return -1;
  }
  return exact_power_side(a, wa, b, wb, c, wc, d, wd);
}

}  // namespace vaultgraph::geometry
