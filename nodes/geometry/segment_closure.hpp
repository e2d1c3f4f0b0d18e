// Closing the power cells of unsupported boundary segments (paper Sec. 3.4).
//
// The cells of the vertices on one unsupported segment k share a dual vertex c_k = (a_k, b_k)
// exactly when their lifted points Phi_i = (|p_i|^2 - w_i) / 2 lie on one plane
// z = a_k x + b_k y + h_k. Weights from an expression rarely satisfy this; this step fits the
// plane to the segment's lifted points by least squares and moves the segment's weights onto
// it (w_i = |p_i|^2 - 2 (a x_i + b y_i + h)), changing as little as a plane fit allows.
#pragma once

#include <vector>

#include "geometry/point_set.hpp"

namespace vaultgraph::geometry {

/// The unsupported segments of a point set: for each loop, every maximal run of unsupported
/// vertices together with the supported vertex at each end (in loop order); a loop with at
/// most one supported vertex is one segment of all its vertices.
std::vector<std::vector<int>> unsupported_segments(const PointSet& ps);

/// Weights with every unsupported segment's lifted points on their least-squares plane.
/// Two segments that share a supported end vertex both move it; the later one wins (the
/// shared h_k of DESIGN.md §7 is then only approximate). Throws GeometryError naming the
/// segment when its points are collinear (no plane is determined).
VertexData<double> close_segment_weights(const PointSet& ps, VertexData<double> w);

}  // namespace vaultgraph::geometry
