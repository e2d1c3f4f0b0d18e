// The Hodge star as an affine function of the weights for fixed connectivity (paper Eq. 5):
//
//   *1_ij(w) = c0_ij + sum_v a_ij,v w_v,   c0_ij = 1/2 (cot a_k + cot a_l) = (*0)_ij
//   a_ij,i = (cot a_j^(k) + cot a_j^(l)) / (2|e|^2),  a_ij,j = (cot a_i^(k) + cot a_i^(l)) /
//   (2|e|^2) a_ij,k = -(cot a_i^(k) + cot a_j^(k)) / (2|e|^2), a_ij,l = -(cot a_i^(l) + cot
//   a_j^(l)) / (2|e|^2)
//
// (a_v^(f) = angle at v in face f). One row per *interior* edge (two faces). Used by QPEdit
// (Eq. 15), FitWeights and WeightsFromReciprocal (Sec. 3.4), which keep the connectivity.
// Also the weighted circumcenter as an affine function of the face's three weights.
#pragma once

#include <Eigen/Sparse>

#include "geometry/core/types.hpp"
#include "geometry/triangulation/mesh_topology.hpp"
#include "geometry/triangulation/triangulation.hpp"

namespace vaultgraph::geometry {

struct HodgeStarLinear {
  std::vector<int> edges;         ///< row r -> edge index in the topology (interior only)
  Eigen::SparseMatrix<double> A;  ///< #rows x #V, row r = d *1_e / dw
  Eigen::VectorXd c0;             ///< #rows, (*0)_e = *1_e at w = 0
  /// *1 of every row for weights w (#V): A w + c0.
  Eigen::VectorXd evaluate(const VertexData<double>& w) const;
};

/// Rows of Eq. 5 on every interior edge of `topo` over positions p. Throws GeometryError
/// naming the face when a face is degenerate (zero area). Cost O(#E).
HodgeStarLinear hodge_star_linear(const VertexData<Point2>& p, const MeshTopology& topo);

/// Weighted circumcenter of face f as c = C w_f + c0 where w_f = (w_0, w_1, w_2) of the face:
/// 2 (p_1 - p_0) . c = |p_1|^2 - |p_0|^2 - (w_1 - w_0), same for p_2 (Sec. 3.2).
struct CircumcenterLinear {
  Eigen::Matrix<double, 2, 3> C;
  Eigen::Vector2d c0;
};
CircumcenterLinear circumcenter_linear(const Point2& p0, const Point2& p1, const Point2& p2);

/// A PointSet with the triangulation's points, loops, supports (the input of
/// regular_triangulation again); `convex` recomputed from the loops.
PointSet point_set_of(const Triangulation& t);

}  // namespace vaultgraph::geometry
