// Exact geometric predicates (CGAL Epick: filtered, exact for double input), so that the flip
// algorithm's decisions never depend on round-off. Implemented in predicates.cpp, the only
// place besides cgal_triangulation.cpp that includes CGAL.
#pragma once

#include "geometry/core/types.hpp"

namespace vaultgraph::geometry {

/// +1 when a, b, c turn counter-clockwise, -1 clockwise, 0 collinear.
int orientation(const Point2& a, const Point2& b, const Point2& c);

/// For a CCW triangle (a, b, c): +1 when the weighted point (d, wd) is strictly inside the
/// power circle of (a, wa), (b, wb), (c, wc), i.e. the lifted point d~ lies below the plane
/// through a~, b~, c~ (Phi = (|p|^2 - w) / 2); 0 on it; -1 outside. An edge ab between
/// faces (a, b, c) and (b, a, d) is locally regular (*1_ab >= 0, Eq. 4) iff this is <= 0.
int power_side(const Point2& a, double wa, const Point2& b, double wb, const Point2& c, double wc,
               const Point2& d, double wd);

}  // namespace vaultgraph::geometry
