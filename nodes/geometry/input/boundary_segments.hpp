// Unsupported boundary segments (paper Sec. 3.4, Fig. 4; docs/conventions.md). Unsupported boundary
// vertices form segments between supported ones; each segment k includes its two supported
// end vertices, and all its cells share one dual vertex c_k = (a_k, b_k): the weighted
// bisectors of all its edges meet there, i.e. the lifted points Phi_i = (|p_i|^2 - w_i)/2 lie
// on the plane z = a_k x + b_k y + h_k. A loop with <= 1 supported vertex is one cyclic
// segment.
#pragma once

#include "geometry/input/point_set.hpp"

namespace vaultgraph::geometry {

struct BoundarySegment {
  int loop = 0;               ///< index into the loops
  std::vector<int> vertices;  ///< supported end, unsupported..., supported end (in loop
                              ///< order); cyclic: the whole loop, from its supported vertex
  bool cyclic = false;
  /// The segment's edges (vertices[k], vertices[k+1]), plus the closing edge when cyclic.
  std::vector<std::array<int, 2>> edges() const;
};

/// Segments of one loop / of all loops (loops: vertex cycles, domain on the left).
std::vector<BoundarySegment> loop_segments(int loop, const std::vector<int>& cycle,
                                           const VertexData<bool>& supported);
std::vector<BoundarySegment> boundary_segments(const std::vector<std::vector<int>>& loops,
                                               const VertexData<bool>& supported);

/// The segment's common dual vertex c_k for weights w: least squares over the bisector
/// equations 2 c.(p_v - p_u) = |p_v|^2 - w_v - |p_u|^2 + w_u of its edges. With
/// `keep_ends` the equation between the two supported ends holds exactly (their weights
/// stay as they are). Returns (a, b); residual = max distance of c from a bisector line.
Point2 segment_dual_vertex(const VertexData<Point2>& p, const VertexData<double>& w,
                           const BoundarySegment& s, bool keep_ends, double* residual = nullptr);

/// Weight edit: for every unsupported segment of ps, fit c_k to the current weights (ends
/// kept) and move the weights of its unsupported vertices onto the plane through the lifted
/// supported ends: w_i = |p_i|^2 - 2 (a x_i + b y_i + h). Afterwards every segment closes.
VertexData<double> close_segments(const PointSet& ps, VertexData<double> w);

}  // namespace vaultgraph::geometry
