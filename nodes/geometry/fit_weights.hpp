// Power weights that reproduce a given self-supporting mesh (paper Sec. 3.4, second
// procedure, "Computing power weights from a self-supporting mesh"):
//
//   min_w  sum_{free i} ( sum_{j~i} *1_ij(w) (z_i - z_j) - F_i )^2      s.t. *1_ij(w) >= eps
//
// with *1 affine in w for the mesh's connectivity (Eq. 5). The objective is invariant under
// w -> w + 2a.p + k (DESIGN.md invariant 4), so three weights at non-collinear supported
// vertices are fixed to 0 (the paper fixes one; the other two directions are its kernel of
// dimension 2) and a tiny Tikhonov term mu |w|^2 (mu = 1e-12 x the mean diagonal) keeps the
// QP strictly convex. Boundary edges carry no force: every boundary vertex must be supported
// (unsupported segments are not handled here: GeometryError).
#pragma once

#include "geometry/qp_solver.hpp"
#include "geometry/triangulation.hpp"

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
  QpOptions qp;
};

struct FitWeightsResult {
  Triangulation triangulation;  ///< the mesh's faces in xy, the fitted weights, supports at z
  double residual_before_max = 0, residual_before_rms = 0;  ///< at w = 0
  double residual_after_max = 0, residual_after_rms = 0;
  double min_star = 0;         ///< min *1 over interior edges after the fit
  int active_edges = 0;        ///< edges at *1 = eps
  std::array<int, 3> fixed{};  ///< vertices whose weight was fixed to 0
  QpSolution qp;
};

/// Throws GeometryError (naming the offending index) on mismatched sizes, a non-manifold
/// mesh, no supported vertex, an unsupported boundary vertex, or an infeasible QP.
FitWeightsResult fit_weights(const FitMesh& mesh, const FitWeightsOptions& options = {});

/// max / rms over free vertices of sum_j r_ij (z_i - z_j) - F_i for *1(w) of the mesh.
std::pair<double, double> vertical_residual(const FitMesh& mesh, const VertexData<double>& w);

}  // namespace vaultgraph::geometry
