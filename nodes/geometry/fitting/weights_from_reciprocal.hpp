// Power weights from a reciprocal diagram (paper Sec. 3.4 first procedure, Prop. 1).
//
// Given the connectivity of a (regular) triangulation and target force densities r_e, the
// equations *1_e(w) = r_e (Eq. 5, affine in w) on the interior edges are redundant: the edge
// vectors of each closed dual cell sum to zero (closure condition), so two equations per
// interior vertex follow from the others. Procedure:
//   1. visit the interior vertices in index order; at each, tag two of its interior edges
//      that are not parallel and not tagged yet; tagged equations are removed;
//   2. emit *1_e(w) = r_e for every untagged interior edge:  N_e - N_b - 2 N_i rows.
// Shift invariance: one weight is fixed to 0; the remaining kernel (conjectured dimension 2:
// w -> w + 2a.p, a translation of the power diagram) is fixed by prescribing the position of
// one weighted circumcenter (2 rows, affine in the face's weights). The stacked system is
// solved by sparse QR (least squares, so an inconsistent r is fitted, not rejected).
// The report gives the numerical rank and kernel dimension of the reduced
// (N_e - N_b - 2N_i) x (N_v - 1) system from a dense SVD (up to svd_max_unknowns).
#pragma once

#include <optional>

#include "geometry/triangulation/mesh_topology.hpp"
#include "geometry/triangulation/triangulation.hpp"

namespace vaultgraph::geometry {

struct ReciprocalOptions {
  int fixed_vertex = -1;  ///< weight fixed to 0; -1: the first vertex in a face
  int fixed_face = -1;    ///< face whose weighted circumcenter is prescribed; -1: face 0
  std::optional<Point2> circumcenter;  ///< its position; default: its w = 0 circumcenter
  int svd_max_unknowns = 2500;         ///< skip the SVD above this (rank = -1)
  double rank_tolerance = 1e-9;        ///< singular values <= tol * sigma_max count as zero
};

struct ReciprocalResult {
  VertexData<double> weights;  ///< hidden (isolated) vertices: placed above the lifted surface
  int interior_edges = 0, interior_vertices = 0, boundary_vertices = 0;
  int equations = 0;  ///< selected edge equations N_e - N_b - 2 N_i (if tagging succeeded)
  int unknowns = 0;   ///< N_v - 1
  int untagged_vertices =
      0;          ///< interior vertices where two non-parallel untagged edges were missing
  int rank = -1;  ///< numerical rank of the reduced system (SVD), -1 if skipped
  int kernel_dimension = -1;
  double smallest_nonzero_singular_value = 0;
  double residual_max = 0;  ///< max_e |*1_e(w) - r_e| over ALL interior edges
};

/// `r` per edge of build_topology(t.points.size(), t.faces) (ThrustNetwork / ForceDensities
/// order). Throws GeometryError on a size mismatch, non-finite r (names the edge), or no
/// interior edge.
ReciprocalResult weights_from_reciprocal(const Triangulation& t, const EdgeData<double>& r,
                                         const ReciprocalOptions& options = {});

}  // namespace vaultgraph::geometry
