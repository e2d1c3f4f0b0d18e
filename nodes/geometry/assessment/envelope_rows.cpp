// The NLP pieces both thrust-in-envelope formulations share (envelope_rows.hpp).
#include "geometry/assessment/envelope_rows.hpp"

#include <algorithm>
#include <cmath>

namespace vaultgraph::geometry {

void add_envelope_rows(PolynomialNlp& nlp, const Envelope& envelope,
                       const VertexData<Point2>& positions, const VertexData<bool>& free_height,
                       int z_first, int s_var) {
  std::vector<int> bounded;
  std::vector<Point2> at;
  for (std::size_t i = 0; i < free_height.size(); ++i) {
    if (!free_height[i]) continue;
    const int u = 2 * static_cast<int>(bounded.size()), z = z_first + static_cast<int>(i);
    bounded.push_back(static_cast<int>(i));
    at.push_back(positions[i]);
    SparsePolynomial lo, hi;  // z - lo(s) >= 0,  hi(s) - z >= 0
    lo.add(1.0, z);
    lo.univariate.push_back({-1.0, u, s_var});
    hi.add(-1.0, z);
    hi.univariate.push_back({1.0, u + 1, s_var});
    for (SparsePolynomial* g : {&lo, &hi}) {
      nlp.constraints.push_back(std::move(*g));
      nlp.g_lo.push_back(0.0);
      nlp.g_hi.push_back(PolynomialNlp::infinity);
    }
  }
  nlp.num_univariate = 2 * static_cast<int>(bounded.size());
  if (bounded.empty()) return;
  const Envelope* env = &envelope;
  nlp.univariate = [env, at, s_var](const double* x, UnivariateValues& u) {
    for (std::size_t k = 0; k < at.size(); ++k) {
      const EnvelopeBounds b = env->bounds(at[k], x[s_var]);
      u[2 * k] = {b.lo, b.dlo_ds, b.d2lo_ds2};
      u[2 * k + 1] = {b.hi, b.dhi_ds, b.d2hi_ds2};
    }
  };
}

bool support_on_springing(const Envelope& envelope, const Point2& p, const Point2& outward,
                          double nearest) {
  const EnvelopeBounds b = envelope.bounds(p - 1e-6 * nearest * outward, 1.0);
  return b.lo - envelope.springing_height() <= 0.5 * (b.hi - b.lo);
}

double half_joint_width(const Envelope& envelope, const Point2& p, const Point2& outward,
                        double nearest) {
  const Point2 inside = p - 1e-6 * nearest * outward;
  const double slope = envelope.middle_gradient(inside).norm();
  const double horizontal = std::isfinite(slope) ? slope / std::sqrt(1 + slope * slope) : 1.0;
  return 0.5 * envelope.thickness(inside) * horizontal;
}

void warm_start(PolynomialNlp& nlp, const std::vector<double>& x, int s_var, double s) {
  for (int v = 0; v < nlp.num_variables; ++v)
    if (nlp.x_lo[v] < nlp.x_hi[v]) nlp.x0[v] = std::clamp(x[v], nlp.x_lo[v], nlp.x_hi[v]);
  nlp.x0[s_var] = std::clamp(s, nlp.x_lo[s_var], nlp.x_hi[s_var]);
}

void add_best_fit_objective(SparsePolynomial& f, const VertexData<bool>& free_height,
                            const VertexData<double>& target, int z_first) {
  for (std::size_t i = 0; i < free_height.size(); ++i)
    if (free_height[i]) {
      const int z = z_first + static_cast<int>(i);
      f.add(1.0, z, z);
      f.add(-2.0 * target[i], z);
      f.add(target[i] * target[i]);
    }
}

void find_hinges(const Envelope& envelope, const VertexData<Point2>& positions,
                 const VertexData<bool>& free_height, const double* x, int z_first, double s,
                 std::vector<int>& intrados, std::vector<int>& extrados) {
  for (std::size_t i = 0; i < free_height.size(); ++i) {
    if (!free_height[i]) continue;
    const EnvelopeBounds b = envelope.bounds(positions[i], s);
    const double tol = 1e-4 * std::max(b.hi - b.lo, 1e-12);
    const double z = x[z_first + static_cast<int>(i)];
    if (z - b.lo <= tol) intrados.push_back(static_cast<int>(i));
    if (b.hi - z <= tol) extrados.push_back(static_cast<int>(i));
  }
}

}  // namespace vaultgraph::geometry
