// The starting point of the thrust-in-envelope NLP: the thinnest envelope containing a
// stretched height solve (thrust_start.hpp).
#include "geometry/assessment/thrust_start.hpp"

#include <algorithm>
#include <cmath>

namespace vaultgraph::geometry {

namespace {
bool contains_all(const Envelope& envelope, const VertexData<Point2>& p,
                  const VertexData<double>& z, const std::vector<int>& vertices, double s) {
  for (int i : vertices) {
    const EnvelopeBounds b = envelope.bounds(p[i], s);
    if (z[i] < b.lo || z[i] > b.hi) return false;
  }
  return true;
}
}  // namespace

double containing_scale(const Envelope& envelope, const VertexData<Point2>& p,
                        const VertexData<double>& z, const std::vector<int>& vertices, double s_lo,
                        double s_hi) {
  if (!contains_all(envelope, p, z, vertices, s_hi)) return s_hi;
  if (contains_all(envelope, p, z, vertices, s_lo)) return s_lo;
  double lo = s_lo, hi = s_hi;  // invariant: not contained at lo, contained at hi
  while (hi - lo > 1e-9 * hi) {
    const double mid = 0.5 * (lo + hi);
    (contains_all(envelope, p, z, vertices, mid) ? hi : lo) = mid;
  }
  return hi;
}

StartScale thinnest_containing_stretch(const Envelope& envelope, const VertexData<Point2>& p,
                                       const VertexData<double>& dz, double z0,
                                       const std::vector<int>& vertices, double k_guess,
                                       double s_lo, double s_hi) {
  VertexData<double> z(dz.size(), z0);
  const auto scale_for = [&](double log_k) {
    const double k = std::exp(log_k);
    for (int i : vertices)
      z[i] = z0 + k * dz[i];
    return containing_scale(envelope, p, z, vertices, s_lo, s_hi);
  };
  // scan log k in [log k_guess - 2 ln 10, log k_guess + 2 ln 10]
  const int samples = 41;
  const double span = 2 * std::log(10.0), centre = std::log(k_guess);
  const double step = 2 * span / (samples - 1);
  double best_log_k = centre, best_s = scale_for(centre);
  for (int k = 0; k < samples; ++k) {
    const double log_k = centre - span + k * step;
    const double s = scale_for(log_k);
    if (s < best_s) best_s = s, best_log_k = log_k;
  }
  // golden section on [best - step, best + step]
  const double phi = 0.5 * (std::sqrt(5.0) - 1);
  double a = best_log_k - step, b = best_log_k + step;
  double c = b - phi * (b - a), d = a + phi * (b - a);
  double sc = scale_for(c), sd = scale_for(d);
  for (int it = 0; it < 30; ++it) {
    if (sc < sd) {
      b = d, d = c, sd = sc;
      c = b - phi * (b - a), sc = scale_for(c);
    } else {
      a = c, c = d, sc = sd;
      d = a + phi * (b - a), sd = scale_for(d);
    }
  }
  for (const auto& [log_k, s] : {std::pair{c, sc}, std::pair{d, sd}})
    if (s < best_s) best_s = s, best_log_k = log_k;
  return {std::exp(best_log_k), best_s};
}

StartScale feasible_thickness_start(const Envelope& envelope, const VertexData<Point2>& p,
                                    const VertexData<bool>& free_height,
                                    const VertexData<bool>& supported,
                                    const VertexData<double>& z_start, double z0, double k_guess,
                                    double s_lo, double s_hi) {
  VertexData<double> dz(p.size(), 0.0);
  std::vector<int> height_vertices;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (free_height[i]) {
      height_vertices.push_back(static_cast<int>(i));
      dz[i] = supported[i] ? 0.0 : z_start[i] - z0;
    }
  const StartScale fit =
      thinnest_containing_stretch(envelope, p, dz, z0, height_vertices, k_guess, s_lo, s_hi);
  return {fit.k, std::min(s_hi, 1.05 * fit.s)};
}

}  // namespace vaultgraph::geometry
