// Regular triangulation of weighted points (paper Sec. 3.2) and its construction for the
// three kinds of domain of Sec. 3.4 "Computing the 3D mesh":
//  - convex domain without holes: CGAL Regular_triangulation_2 (exact predicates, Epick);
//  - concave or holed domain: constrained Delaunay triangulation (CGAL) of points and loops,
//    then the augmented edge-flip algorithm to a locally regular triangulation;
//  - a given initial mesh (may overlap itself in xy, Fig. 9): the augmented flip algorithm.
// Augmented flip algorithm (Sec. 3.2):
//   Step 1. Flip every non-regular edge whose quadrilateral is strictly convex, until none.
//   Step 2. If a non-regular edge remains whose quadrilateral is concave, the vertex at the
//           concave corner is hidden: remove it and its faces, re-triangulate the hole (ear
//           clipping), go to Step 1.
//   Step 3. Stop.
// Boundary and constraint (loop) edges are never flipped; boundary vertices are never hidden.
#pragma once

#include "geometry/core/types.hpp"
#include "geometry/input/point_set.hpp"

namespace vaultgraph::geometry {

enum class TriangulationMethod { cgal_regular, constrained_delaunay_flips, given_mesh_flips };

struct Triangulation {
  VertexData<Point2> points;            ///< all sites, hidden ones included (indices are stable)
  VertexData<double> weights;           ///< w_i, power distance |x - p_i|^2 - w_i
  std::vector<Face> faces;              ///< CCW; each rotated to start at its smallest index;
                                        ///< sorted: the output is canonical and deterministic
  std::vector<int> hidden;              ///< sorted indices of vertices in no face
  std::vector<std::vector<int>> loops;  ///< boundary loops (outer CCW, holes CW), hidden
                                        ///< vertices dropped
  VertexData<bool> supported;
  VertexData<double> support_z;
  int flips = 0;  ///< edge flips performed (0 for the CGAL path; the Lawson flips when
                  ///< regular_triangulation_update started from the previous connectivity)
  /// Edges still not locally regular at the end (their concave corner is a boundary vertex
  /// that may not be hidden); empty for a regular triangulation.
  std::vector<Edge> nonregular;
  TriangulationMethod method = TriangulationMethod::cgal_regular;
};

/// Dispatch: the CGAL path for ps.convex, else constrained Delaunay + flips. Validates points
/// and weights (GeometryError naming the index). Throws GeometryError("every interior vertex
/// is hidden ...") when the point set has interior vertices and all of them are hidden.
Triangulation regular_triangulation(const PointSet& ps, const VertexData<double>& w);

/// Flip algorithm from a given mesh (faces CCW in xy over ps.points; ps.loops its boundary).
Triangulation regular_triangulation(const PointSet& ps, const VertexData<double>& w,
                                    const std::vector<Face>& initial_faces);

/// regular_triangulation(ps, w), warm-started from `previous`: the output of
/// regular_triangulation (or of this function) for the same boundary (ps.loops, and the
/// positions and weights of loop vertices, unchanged) before a change of interior weights or
/// positions. Lawson flips (Sec. 3.2 Step 1) from the previous connectivity, O(#F + flips)
/// instead of a rebuild. The result is exactly regular_triangulation(ps, w): it is returned
/// only when it is strictly regular at every interior edge with no vertex hidden (then it is
/// the unique regular triangulation of the points, which CGAL computes); otherwise (previous
/// has hidden vertices, a face turned clockwise, a flip would need a hidden vertex, or some
/// edge is degenerate, i.e. several regular triangulations exist) this calls
/// regular_triangulation(ps, w). `flips` counts the Lawson flips (0 after a rebuild on the
/// CGAL path). On a concave or holed domain the flips from constrained Delaunay may hide a
/// vertex that a locally regular triangulation keeps (Lawson flips can get stuck); then the
/// two differ and this function's result is the locally regular one.
Triangulation regular_triangulation_update(const Triangulation& previous, const PointSet& ps,
                                           const VertexData<double>& w);

/// Bare CGAL Regular_triangulation_2 of the weighted points (the convex-hull domain):
/// canonical faces and the hidden vertices. Used by the dispatch and as the test oracle.
struct RegularFaces {
  std::vector<Face> faces;
  std::vector<int> hidden;
  std::vector<int> hull;  ///< boundary loop of `faces` (convex hull, CCW, from its smallest index)
};
RegularFaces cgal_regular_faces(const VertexData<Point2>& p, const VertexData<double>& w);

/// Constrained Delaunay triangulation of the points with every loop edge as a constraint;
/// only faces inside the domain (odd nesting depth). Canonical faces. Throws GeometryError
/// when constraints cross, or when a point lies outside the domain or on a loop edge.
std::vector<Face> constrained_delaunay_faces(const PointSet& ps);

/// The augmented flip algorithm alone. `fixed_edges`: edges never flipped (constraints).
struct FlipResult {
  std::vector<Face> faces;  ///< canonical
  std::vector<int> hidden;
  int flips = 0;
  std::vector<Edge> nonregular;
};
FlipResult regular_flips(const VertexData<Point2>& p, const VertexData<double>& w,
                         const std::vector<Face>& faces, const std::vector<Edge>& fixed_edges);

/// Faces rotated to start at their smallest index, then sorted.
std::vector<Face> canonical_faces(std::vector<Face> faces);

}  // namespace vaultgraph::geometry
