// Power dual of a (locally) regular triangulation (paper Sec. 3.2, 3.4; docs/conventions.md):
// weighted circumcenters c_f per face, dual edges, power-cell polygons in ring order with
// signed areas, and the segment tuples (a_k, b_k, h_k) of unsupported boundary segments.
//
//  c_f: the point with equal power distance |c - p_i|^2 - w_i to the face's three vertices.
//  Cell of vertex i: the circumcenters of its faces in CCW ring order (never sorted by angle:
//  a power cell need not contain its site). On an unsupported boundary segment k the cell is
//  closed by the common dual vertex (a_k, b_k). Signed area by the shoelace formula.
//  Segment tuple (Sec. 3.4): the bisectors of all edges of segment k meet at c_k = (a_k, b_k)
//  and the lifted points Phi_i = (|p_i|^2 - w_i) / 2 of its vertices lie on the plane
//  z = a_k x + b_k y + h_k.
#pragma once

#include "geometry/core/types.hpp"
#include "geometry/triangulation/mesh_topology.hpp"
#include "geometry/triangulation/triangulation.hpp"

namespace vaultgraph::geometry {

/// One unsupported boundary segment (or a whole hole / outer loop with <= 1 supported vertex).
struct SegmentTuple {
  int loop = 0;                ///< index into Triangulation::loops
  std::vector<int> vertices;   ///< in loop order: supported end, unsupported..., supported end;
                               ///< for a closed segment (cyclic) every vertex of the loop once
  bool cyclic = false;         ///< the segment is the whole loop (<= 1 supported vertex)
  double a = 0, b = 0, h = 0;  ///< c_k = (a, b); plane offset h
  double residual = 0;         ///< max distance of c_k from the segment edges' bisector lines
};

struct PowerDualOptions {
  /// Throw when a segment's bisectors miss their common point c_k by more than this times
  /// the diameter of the point set (the cells would not close: no horizontal equilibrium).
  double segment_tolerance = 1e-8;
};

struct PowerDiagram {
  Triangulation triangulation;     ///< what the dual was computed from (shared copy)
  MeshTopology topology;           ///< connectivity of triangulation.faces
  FaceData<Point2> circumcenters;  ///< c_f per face
  /// dual_edges[e] = {dual point on the left of edge i->j, dual point on its right}
  /// (i < j). Interior edges: {c_left, c_right}. Boundary edges of a segment: the inner
  /// face's c_f and c_k. Other boundary edges (supported side): {c_f, c_f}, length 0.
  EdgeData<std::array<Point2, 2>> dual_edges;
  EdgeData<int> edge_segment;      ///< segment index for boundary edges of a segment, else -1
  VertexData<int> vertex_segment;  ///< segment of an unsupported boundary vertex, else -1
  /// Cell polygon of each vertex in ring order. Interior vertex: closed cell. Unsupported
  /// boundary vertex: ring circumcenters then c_k. Supported boundary vertex: its ring
  /// circumcenters only (an open cell closed by a chord; its area is reported but not used).
  /// Hidden vertex: empty.
  PackedLists<Point2> cells;
  VertexData<double> cell_areas;  ///< signed shoelace area A_i of cells[i]
  std::vector<SegmentTuple> segments;
};

/// Weighted circumcenter of (p0, w0), (p1, w1), (p2, w2). Throws GeometryError on a
/// degenerate (collinear) triangle.
Point2 weighted_circumcenter(const Point2& p0, double w0, const Point2& p1, double w1,
                             const Point2& p2, double w2);

/// Builds the power dual. Boundary conditions (Sec. 3.4, docs/conventions.md): an unsupported
/// convex boundary vertex (outside angle >= pi) throws GeometryError naming it; a segment whose
/// bisectors do not meet throws naming the vertex farthest off. Cost O(#F).
PowerDiagram power_dual(const Triangulation& t, const PowerDualOptions& options = {});
/// Same, moving t into the diagram (no copy of the triangulation).
PowerDiagram power_dual(Triangulation&& t, const PowerDualOptions& options = {});

}  // namespace vaultgraph::geometry
