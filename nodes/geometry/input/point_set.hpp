// Point sets: the 2D sites p_i of the primal diagram (paper Sec. 3.4, "Computing the 3D
// mesh", input 1), their boundary loops as vertex index cycles, and the support conditions
// (docs/conventions.md): supported flag and support height per point.
#pragma once

#include <cstdint>

#include "geometry/core/types.hpp"

namespace vaultgraph::geometry {

/// A polygonal domain: outer loop and hole loops, each a list of corners (any orientation;
/// normalised to outer CCW, holes CW, so the domain is always to the left of a loop edge).
struct Domain {
  std::vector<Point2> outer;
  std::vector<std::vector<Point2>> holes;

  static Domain rectangle(double xmin, double ymin, double xmax, double ymax);
};

struct PointSet {
  VertexData<Point2> points;
  /// loops[0] = outer boundary (CCW), loops[1..] = holes (CW); vertex index cycles, no repeat
  /// of the first index at the end. Every loop edge (loop[k], loop[k+1]) is a constraint edge.
  std::vector<std::vector<int>> loops;
  VertexData<bool> supported;    ///< default: true exactly on boundary vertices
  VertexData<double> support_z;  ///< height of a supported vertex (ignored when free); default 0
  /// True when there are no holes and the outer loop has no reflex corner: then the regular
  /// triangulation of the points is CGAL's Regular_triangulation_2 (paper Sec. 3.2).
  bool convex = true;

  int size() const { return static_cast<int>(points.size()); }
  /// Vertices on any loop, as a per-vertex flag.
  VertexData<bool> boundary_flags() const;
};

enum class Layout { grid, jittered_grid, random };

struct LayoutParams {
  Layout layout = Layout::grid;
  int nx = 11, ny = 11;    ///< grid / jittered_grid: lattice size over the domain's bounding box
  int n = 100;             ///< random: number of interior points
  std::uint64_t seed = 1;  ///< jittered_grid / random
  double jitter = 0.3;     ///< jittered_grid: max displacement, in lattice spacings (< 0.5)
  /// Spacing of the points placed along every domain edge (each edge is split into
  /// ceil(length / spacing) equal parts). <= 0: the lattice spacing min(hx, hy) for grids,
  /// sqrt(area / n) for random.
  double boundary_spacing = 0.0;
};

/// The most points make_point_set makes (boundary points plus nx x ny or n): 30 million, above
/// the largest lattice the PointSet node allows (5000 x 5000) and any size the solvers handle.
inline constexpr int kMaxPoints = 30000000;

/// Points inside `domain`: boundary points along every loop edge, plus the layout's points
/// strictly inside the domain and at least boundary_spacing / 2 from its boundary.
/// On a rectangle with nx x ny grid and the default spacing this is exactly the lattice.
/// Throws GeometryError on a degenerate domain or a hole crossing the outer loop / another
/// hole (naming loop and corner indices), and when the points would be more than kMaxPoints
/// (e.g. a tiny boundary_spacing).
PointSet make_point_set(const Domain& domain, const LayoutParams& params);

/// Explicit points; the boundary loop is their convex hull (points on hull edges included),
/// supported. Throws GeometryError on < 3 points, NaN/inf, duplicates or all collinear.
PointSet make_point_set(std::vector<Point2> points);

/// Explicit points with explicit loops (outer first): e.g. the boundary of a given mesh.
/// Loops are re-oriented (outer CCW, holes CW); supported = boundary vertices.
PointSet make_point_set(const std::vector<Point2>& points, std::vector<std::vector<int>> loops);

/// Checks coordinates (finite), count (>= 3), duplicates, collinearity, loop indices and the
/// sizes of supported / support_z. Throws GeometryError naming the first offending index.
/// `check_duplicates = false` skips the O(n log n) duplicate search, for callers that detect
/// duplicates otherwise (the CGAL path of regular_triangulation: among its hidden points).
void validate_point_set(const PointSet& ps, bool check_duplicates = true);
/// The point checks alone (finite, >= 3, no duplicates, not all collinear).
void validate_points(const std::vector<Point2>& points, bool check_duplicates = true);
/// Throws the duplicate-points error of validate_points if some point of `candidates` has
/// the position of another point (O(n log |candidates|); nothing to do when empty).
void check_duplicates_among(const std::vector<Point2>& points, const std::vector<int>& candidates);

}  // namespace vaultgraph::geometry
