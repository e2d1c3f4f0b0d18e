// Power weights w_i per point (paper Sec. 3.2) and the paper's weight edits (Sec. 5).
// Lifted height / stress potential (Eq. 9): Phi_i = (|p_i|^2 - w_i) / 2, so a stress
// potential Phi(x, y) gives w = x^2 + y^2 - 2 Phi (Eq. 10). Adding a constant to every weight
// changes nothing downstream.
#pragma once

#include <cstdint>

#include "geometry/core/types.hpp"
#include "geometry/input/expression.hpp"

namespace vaultgraph::geometry {

/// Checks #w == n and every w_i finite; throws GeometryError naming the first bad index.
void validate_weights(const VertexData<double>& w, std::size_t n);

VertexData<double> constant_weights(std::size_t n, double value);
/// Uniform in [lo, hi), deterministic for a seed on every platform (see Uniform01).
VertexData<double> random_weights(std::size_t n, double lo, double hi, std::uint64_t seed);
/// w_i = w(p_i).
VertexData<double> expression_weights(const VertexData<Point2>& p, const Expression& w);
/// Eq. 10: w_i = x_i^2 + y_i^2 - 2 Phi(p_i).
VertexData<double> stress_potential_weights(const VertexData<Point2>& p, const Expression& phi);
/// Eq. 9: Phi_i = (|p_i|^2 - w_i) / 2, the lifted height of site i.
VertexData<double> lifted_heights(const VertexData<Point2>& p, const VertexData<double>& w);

/// Sec. 5 edit: w_i + dw * exp(-|p_i - center|^2 / sigma), sigma > 0 (units of length^2).
VertexData<double> gaussian_bump(const VertexData<Point2>& p, VertexData<double> w,
                                 const Point2& center, double dw, double sigma);

/// Sec. 5 edit (sharp features, Fig. 11): w_i + offset for every point within `distance` of
/// any of the polylines (each an open chain of >= 2 points).
VertexData<double> feature_offset(const VertexData<Point2>& p, VertexData<double> w,
                                  const std::vector<std::vector<Point2>>& polylines,
                                  double distance, double offset);

/// Sec. 3.4 segment tuple: set the weights of `vertices` so that their lifted points lie on
/// the plane z = a x + b y + h:  w_i = |p_i|^2 - 2 (a x_i + b y_i + h). The power cells of
/// the segment then close at the common dual vertex (a, b).
VertexData<double> segment_weights(const VertexData<Point2>& p, VertexData<double> w,
                                   const std::vector<int>& vertices, double a, double b, double h);

}  // namespace vaultgraph::geometry
