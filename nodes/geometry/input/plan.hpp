// A vault's plan as a designer draws it (issue 13 §4): boundary loops whose corners are joined
// by straight edges or circular arcs (the primitives polygon, circle and arc), each loop with
// its own boundary point spacing and support, and columns (supported sites at given points).
// make_point_set(Plan, ...) puts the boundary points on the arcs themselves, so the shape of a
// free edge is the designer's (its sag a fraction of its chord) and not the lattice's: a valid
// design stays valid at every refinement (paper Sec. 3.4: unsupported vertices concave).
#pragma once

#include <limits>
#include <string>

#include "geometry/input/point_set.hpp"

namespace vaultgraph::geometry {

/// Sag of an unsupported loop's straight edges when none is given: a tenth of the chord,
/// reduced at an unsupported corner so that it stays concave (see PlanLoop::sag).
inline constexpr double kDefaultFreeSag = 0.1;

/// One boundary loop: corners, and per edge i (corner i to corner i+1, cyclic) a circular arc
/// of sag bulge[i] x chord, signed: > 0 bulges to the left of the edge as written, < 0 to the
/// right, 0 straight. A sag s is the arc's half-angle theta = 2 atan(2 s) (sag = c tan(theta/2)
/// / 2 for chord c); |s| = 1/2 is a half circle, larger is more.
struct PlanLoop {
  std::vector<Point2> corners;
  std::vector<double> bulge;  ///< one per edge, or empty (all straight)
  double spacing = 0.0;       ///< boundary point spacing (m); <= 0: the layout's
  bool supported = true;      ///< false: every point of the loop is unsupported (a free edge)
  /// An unsupported loop's straight edges become arcs bulging into the domain with this sag
  /// (arc height / chord). NaN: kDefaultFreeSag, reduced so that the arcs' half-angles at an
  /// unsupported corner take at most 0.8 of its turn (it stays concave).
  double sag = std::numeric_limits<double>::quiet_NaN();
};

/// A plan: loops[0] the outer boundary, loops[1..] holes (any orientation; normalised to outer
/// CCW, holes CW), columns (supported sites at given points strictly inside) and support
/// lines (segments inside whose sites, at the boundary spacing, ends included, are supported).
struct Plan {
  std::vector<PlanLoop> loops;
  std::vector<Point2> columns;
  std::vector<std::pair<Point2, Point2>> support_lines;
  /// wall segments on the boundary: the straight loop edges lying on one (both corners within
  /// 1e-9 of it) stay straight and their points, corners included, are supported, also on an
  /// unsupported loop (a barrel vault's walls between free arched ends)
  std::vector<std::pair<Point2, Point2>> walls;
};

/// A polygon's corners, straight edges.
PlanLoop polygon_loop(std::vector<Point2> corners);
/// A circle: four corners (at 0, 90, 180, 270 degrees, CCW), four quarter arcs.
PlanLoop circle_loop(const Point2& centre, double radius);
/// A circular segment: the arc from angle from_deg to to_deg (CCW, degrees, 0 < span < 360)
/// closed by its chord.
PlanLoop arc_loop(const Point2& centre, double radius, double from_deg, double to_deg);
/// A circular segment: the arc from a through b to c, closed by the chord c-a.
PlanLoop arc_loop(const Point2& a, const Point2& b, const Point2& c);

/// The points of edge (a, b) with sag `bulge` (left of a->b when > 0), from a (included) to b
/// (excluded), equally spaced in arc length: ceil(length / spacing) parts, at least 1.
std::vector<Point2> sample_edge(const Point2& a, const Point2& b, double bulge, double spacing);

/// The plan of a polygonal Domain (straight edges, all supported).
Plan plan_from_domain(const Domain& domain);

/// Where make_point_set(Plan) put what the user wrote: corner_position[k][i] = the position in
/// ps.loops[k] of the plan's corner i of loop k (as written), column_vertex[i] = the vertex of
/// column i.
struct PlanPlacement {
  std::vector<std::vector<int>> corner_position;
  std::vector<int> column_vertex;
  std::vector<std::vector<int>> support_line_vertices;  ///< per line, from its first end
  std::vector<int> wall_vertices;                       ///< the points on walls
  std::vector<std::vector<Point2>> corners;             ///< the plan's corners as written, per loop
};

/// Points in the plan: the boundary points on every loop (arcs sampled at the loop's spacing),
/// the columns and support line sites, and the layout's points strictly inside, at least half
/// a spacing from the boundary and from every column. Supported: the points of supported
/// loops, the columns and the support lines. Throws GeometryError on a degenerate loop,
/// crossing loops, a hole outside, a column (or line site) outside the plan, in a hole, within
/// half a loop's spacing of it or within half the spacing of another column (naming the loop,
/// corner, column or line as written), a wall on no loop edge, and past kMaxPoints.
PointSet make_point_set(const Plan& plan, const LayoutParams& params,
                        PlanPlacement* placement = nullptr);

/// "outer loop" for k = 0, "hole k-1" otherwise: a plan loop as the user wrote it.
std::string plan_loop_name(int k);

}  // namespace vaultgraph::geometry
