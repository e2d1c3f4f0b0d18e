// Power weights that reproduce a given self-supporting mesh (paper Sec. 3.4, second
// procedure, "Computing power weights from a self-supporting mesh"):
//
//   min_w  sum_{free i} ( sum_{j~i} *1_ij(w) (z_i - z_j) - F_i )^2      s.t. *1_ij(w) >= eps
//
// with *1 affine in w for the mesh's connectivity (Eq. 5). The objective is invariant under
// w -> w + 2a.p + k (invariant 4 of docs/conventions.md), so three weights at non-collinear
// supported vertices are fixed to 0 (the paper fixes one; the other two directions are its kernel
// of dimension 2) and a tiny Tikhonov term mu |x - x_prev|^2 (mu = 1e-12 x the mean diagonal) keeps
// the QP strictly convex; it is iterated (proximal point, x_prev the previous solution) while that
// lowers the residual, so its O(mu) bias vanishes. Unsupported boundary segments (Sec. 3.4,
// "Boundary conditions") add their tuple (a_k, b_k, h_k) as variables with the plane constraints
// (|p_v|^2 - w_v)/2 = a_k x_v + b_k y_v + h_k on every vertex of the segment (so its cells
// close at (a_k, b_k)), and their edges' *1 (one face's half of Eq. 5 plus the distance of
// (a_k, b_k) from the edge, affine in (w, a_k, b_k)) enter the residual and the constraints;
// the sum runs over all unsupported vertices, boundary ones included, as in the paper.
// Supported boundary edges carry no force. Convex boundary vertices must be supported.
#pragma once

#include "geometry/optimization/qp_solver.hpp"
#include "geometry/triangulation/triangulation.hpp"

namespace vaultgraph::geometry {

struct FitMesh {
  VertexData<Point3> vertices;  ///< x, y, z (z up)
  std::vector<Face> faces;      ///< CCW in xy
  VertexData<bool> supported;
  VertexData<double> loads;  ///< F_i >= 0 downward (free vertices)
};

struct FitWeightsOptions {
  double epsilon = 0;
  double regularization = 1e-12;  ///< mu relative to the mean diagonal of G^T G
  /// proximal-point passes at most (mu |x - previous x|^2): until the residual is 1e-12 of
  /// the one at w = 0 or falls less than 2x
  int proximal_iterations = 10;
  QpOptions qp;
};

struct FitWeightsResult {
  Triangulation triangulation;  ///< the mesh's faces in xy, the fitted weights, supports at z
  double residual_before_max = 0, residual_before_rms = 0;  ///< at w = 0
  double residual_after_max = 0, residual_after_rms = 0;
  double min_star = 0;          ///< min *1 over interior edges after the fit
  int active_edges = 0;         ///< edges at *1 = eps
  std::array<int, 3> fixed{};   ///< vertices whose weight was fixed to 0
  int segments = 0;             ///< unsupported boundary segments (tuples fitted)
  int proximal_iterations = 0;  ///< QP solves (warm-started after the first)
  QpSolution qp;
};

/// Throws GeometryError (naming the offending index) on mismatched sizes, a non-manifold
/// mesh, no supported vertex, an unsupported convex boundary vertex, or an infeasible QP.
FitWeightsResult fit_weights(const FitMesh& mesh, const FitWeightsOptions& options = {});

/// max / rms over free vertices of sum_j r_ij (z_i - z_j) - F_i for *1(w) of the mesh (a
/// segment's point (a_k, b_k): the least-squares meeting point of its bisectors for w).
std::pair<double, double> vertical_residual(const FitMesh& mesh, const VertexData<double>& w);

}  // namespace vaultgraph::geometry
