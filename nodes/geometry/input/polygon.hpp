// Plain polygon helpers used by point-set generation and validation: signed area (shoelace),
// point-in-polygon (crossing number), segment intersection, point-segment distance, and the
// convex hull as a CCW index cycle that keeps points lying on hull edges.
// Floating point only (no exact predicates): these never decide triangulation topology.
#pragma once

#include "geometry/core/types.hpp"

namespace vaultgraph::geometry {

/// Signed area of a polygon (shoelace), > 0 when counter-clockwise.
double signed_area(const std::vector<Point2>& polygon);

/// Crossing-number test; points exactly on the boundary may go either way.
bool point_in_polygon(const Point2& q, const std::vector<Point2>& polygon);

/// True when closed segments [a,b] and [c,d] share at least one point.
bool segments_intersect(const Point2& a, const Point2& b, const Point2& c, const Point2& d);

/// Euclidean distance from q to the closed segment [a, b].
double distance_to_segment(const Point2& q, const Point2& a, const Point2& b);

/// cross(b - a, c - a): > 0 when a, b, c turn left (counter-clockwise).
inline double cross(const Point2& a, const Point2& b, const Point2& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

/// Points sorted by x, then y, then index (a total order, so the result does not depend on
/// the sort algorithm), with their coordinates for sequential access.
struct SortedPoints {
  std::vector<Point2> points;  ///< points[k] = p[index[k]]
  std::vector<int> index;
};
/// Sorts in parallel (oneTBB).
SortedPoints sort_lexicographically(const std::vector<Point2>& p);

/// Convex hull of `p` as a CCW cycle of indices into p, including points that lie on hull
/// edges (they are boundary vertices of any triangulation of p). Requires >= 3 non-collinear
/// points. Cost O(n log n) for the sort plus O(n) for the points on edges (each edge looks
/// only at the points whose x lies in its x-range).
std::vector<int> convex_hull_loop(const std::vector<Point2>& p);
/// The same from sort_lexicographically(p), already at hand.
std::vector<int> convex_hull_loop(const SortedPoints& sorted);

/// True when the polygon (CCW or CW) has no reflex corner; collinear corners allowed.
bool is_convex_polygon(const std::vector<Point2>& polygon);

}  // namespace vaultgraph::geometry
