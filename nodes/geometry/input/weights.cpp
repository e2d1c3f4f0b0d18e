// Power weights and weight edits (see weights.hpp).
#include "geometry/input/weights.hpp"

#include <cmath>

#include "geometry/input/polygon.hpp"

namespace vaultgraph::geometry {

void validate_weights(const VertexData<double>& w, std::size_t n) {
  if (w.size() != n)
    throw GeometryError(std::to_string(w.size()) + " weights given for " + std::to_string(n) +
                        " points");
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(w[i]))
      throw GeometryError("weight of point " + std::to_string(i) + " is not finite (" +
                          std::to_string(w[i]) + ")");
}

VertexData<double> constant_weights(std::size_t n, double value) {
  return VertexData<double>(n, value);
}

VertexData<double> random_weights(std::size_t n, double lo, double hi, std::uint64_t seed) {
  Uniform01 rng(seed);
  VertexData<double> w(n);
  for (auto& x : w)
    x = rng(lo, hi);
  return w;
}

VertexData<double> expression_weights(const VertexData<Point2>& p, const Expression& f) {
  return evaluate(f, p);
}

VertexData<double> stress_potential_weights(const VertexData<Point2>& p, const Expression& phi) {
  VertexData<double> w = evaluate(phi, p);
  for (std::size_t i = 0; i < p.size(); ++i)
    w[i] = p[i].squaredNorm() - 2.0 * w[i];  // Eq. 10
  return w;
}

VertexData<double> lifted_heights(const VertexData<Point2>& p, const VertexData<double>& w) {
  VertexData<double> phi(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    phi[i] = 0.5 * (p[i].squaredNorm() - w[i]);  // Eq. 9
  return phi;
}

VertexData<double> gaussian_bump(const VertexData<Point2>& p, VertexData<double> w, const Point2& c,
                                 double dw, double sigma) {
  if (!(sigma > 0)) throw GeometryError("gaussian bump: sigma must be > 0");
  for (std::size_t i = 0; i < p.size(); ++i)
    w[i] += dw * std::exp(-(p[i] - c).squaredNorm() / sigma);
  return w;
}

VertexData<double> feature_offset(const VertexData<Point2>& p, VertexData<double> w,
                                  const std::vector<std::vector<Point2>>& polylines,
                                  double distance, double offset) {
  for (std::size_t k = 0; k < polylines.size(); ++k)
    if (polylines[k].size() < 2)
      throw GeometryError("feature polyline " + std::to_string(k) + " has fewer than 2 points");
  for (std::size_t i = 0; i < p.size(); ++i) {
    bool near = false;
    for (const auto& L : polylines)
      for (std::size_t s = 0; s + 1 < L.size() && !near; ++s)
        near = distance_to_segment(p[i], L[s], L[s + 1]) <= distance;
    if (near) w[i] += offset;
  }
  return w;
}

VertexData<double> segment_weights(const VertexData<Point2>& p, VertexData<double> w,
                                   const std::vector<int>& vertices, double a, double b, double h) {
  for (int v : vertices) {
    if (v < 0 || v >= static_cast<int>(p.size()))
      throw GeometryError("segment vertex " + std::to_string(v) + " out of range");
    w[v] = p[v].squaredNorm() - 2.0 * (a * p[v].x() + b * p[v].y() + h);
  }
  return w;
}

}  // namespace vaultgraph::geometry
