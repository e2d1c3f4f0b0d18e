// Target stress potentials Phi_0(x, y) for remeshing (paper Sec. 4.3, step 1):
//  - analytic: an expression Phi_0(x, y), gradient by central differences;
//  - estimated: the discrete potential Phi_i = (|p_i|^2 - w_i)/2 of a triangulation (Eq. 9),
//    lifted to 3D points (x_i, y_i, Phi_i), subdivided `levels` times by modified butterfly
//    subdivision (Zorin et al. 1996; OpenMesh's ModifiedButterflyT; 4-point rule on the
//    boundary), and evaluated anywhere by a moving-least-squares fit, tabulated on a grid
//    (default) or fitted at every point, or by point location in the subdivided mesh's xy
//    projection with linear interpolation (ButterflyEvaluation).
// Weights follow from Eq. 10: w_0(x, y) = x^2 + y^2 - 2 Phi_0(x, y).
#pragma once

#include <functional>
#include <memory>

#include "geometry/input/expression.hpp"
#include "geometry/processing/hermite_grid.hpp"
#include "geometry/triangulation/triangulation.hpp"

namespace vaultgraph::geometry {

struct StressPotential {
  std::function<double(const Point2&)> phi;
  /// grad Phi_0; when empty, central differences with step `fd_step`.
  std::function<Point2(const Point2&)> gradient;
  double fd_step = 1e-6;
  /// Value, gradient and Hessian in one evaluation, for potentials that have them at no
  /// extra cost (the tabulated estimate); empty otherwise.
  std::function<Jet2(const Point2&)> jet;
  std::string description;

  double operator()(const Point2& q) const { return phi(q); }
  Point2 grad(const Point2& q) const;
  /// Eq. 10.
  double weight(const Point2& q) const { return q.squaredNorm() - 2 * phi(q); }
};

/// Phi_0 from an expression in x, y (copied; evaluation is not thread-safe).
StressPotential analytic_stress_potential(const Expression& phi, double fd_step = 1e-6);

/// How the subdivided potential is evaluated between its vertices.
enum class ButterflyEvaluation {
  /// point location + linear interpolation in the subdivided mesh (the reading).
  /// Phi_0 then has kinks at the input's vertices, which stall a line search on E when the
  /// mesh is already nearly optimal (any move raises Phi_0(p_i) to first order); and since
  /// butterfly moves new vertices in xy too, the subdivided projection can fold slightly on
  /// irregular meshes, where point location may pick an overlapping face (~1e-3 errors)
  linear,
  /// moving least squares: a quadratic fitted, with Gaussian weights exp(-4 d^2 / r^2) cut
  /// off at d = r, r = 1.25 median input edges, to the subdivided vertices near the point,
  /// tabulated (value, gradient, mixed derivative of the fit) on a grid of spacing r / 2 over
  /// the bounding box and interpolated by bicubic Hermite patches (HermiteGrid). C1 (no
  /// kinks), and an evaluation is a few dozen flops instead of a fit; gradient and Hessian
  /// come with the value (StressPotential::jet). Only nodes within two cells of a vertex are
  /// fitted (the cost follows the mesh, not its bounding box); a point whose cell has an
  /// unfitted corner, or outside the grid, gets the fit itself. Where fewer than 6 vertices
  /// are near a node (holes) its fit widens the radius 2x, 4x, ... A grid beyond 2e7 nodes (a
  /// tiny mesh in a huge bounding box) is not built: then every point gets the fit (no jet).
  mls,
  /// the same moving-least-squares quadratic fitted anew at every query point (a 6 x 6 solve
  /// over ~40 weighted sites per evaluation): the reference the tabulation approximates.
  mls_direct,
};

/// Phi_0 estimated from t's weights by `levels` modified-butterfly subdivisions (paper: 2).
/// fd_step = half the mean xy edge length of the subdivided mesh. The tabulated evaluation
/// fills its grid in parallel (deterministic: every node is independent).
StressPotential butterfly_stress_potential(const Triangulation& t, int levels = 2,
                                           ButterflyEvaluation eval = ButterflyEvaluation::mls);

}  // namespace vaultgraph::geometry
