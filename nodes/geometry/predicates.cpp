// Exact predicates through CGAL's Epick kernel (see predicates.hpp).
#include "geometry/predicates.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace vaultgraph::geometry {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

int orientation(const Point2& a, const Point2& b, const Point2& c) {
  return static_cast<int>(CGAL::orientation(K::Point_2(a.x(), a.y()), K::Point_2(b.x(), b.y()),
                                            K::Point_2(c.x(), c.y())));
}

int power_side(const Point2& a, double wa, const Point2& b, double wb, const Point2& c, double wc,
               const Point2& d, double wd) {
  static const K kernel;
  const auto pred = kernel.power_side_of_oriented_power_circle_2_object();
  const K::Weighted_point_2 A(K::Point_2(a.x(), a.y()), wa), B(K::Point_2(b.x(), b.y()), wb),
      C(K::Point_2(c.x(), c.y()), wc), D(K::Point_2(d.x(), d.y()), wd);
  // CGAL: ON_POSITIVE_SIDE = inside the (oriented CCW) power circle
  return static_cast<int>(pred(A, B, C, D));
}

}  // namespace vaultgraph::geometry
