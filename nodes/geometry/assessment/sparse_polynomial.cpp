// Sparse polynomials of degree <= 3 with univariate terms: value, gradient, Hessian
// (sparse_polynomial.hpp).
#include "geometry/assessment/sparse_polynomial.hpp"

#include <algorithm>

namespace vaultgraph::geometry {

namespace {
double factor(const double* x, int v) {
  return v < 0 ? 1.0 : x[v];
}
constexpr std::array<std::array<int, 3>, 3> kPairs{{{0, 1, 2}, {0, 2, 1}, {1, 2, 0}}};
}  // namespace

double SparsePolynomial::value(const double* x, const UnivariateValues& u) const {
  double sum = 0;
  for (const Monomial& m : monomials)
    sum += m.c * factor(x, m.v[0]) * factor(x, m.v[1]) * factor(x, m.v[2]);
  for (const UnivariateTerm& t : univariate)
    sum += t.sign * u[t.function][0];
  return sum;
}

void SparsePolynomial::add_gradient(const double* x, const UnivariateValues& u, double scale,
                                    double* g) const {
  for (const Monomial& m : monomials) {
    const double f0 = factor(x, m.v[0]), f1 = factor(x, m.v[1]), f2 = factor(x, m.v[2]);
    if (m.v[0] >= 0) g[m.v[0]] += scale * m.c * f1 * f2;
    if (m.v[1] >= 0) g[m.v[1]] += scale * m.c * f0 * f2;
    if (m.v[2] >= 0) g[m.v[2]] += scale * m.c * f0 * f1;
  }
  for (const UnivariateTerm& t : univariate)
    g[t.variable] += scale * t.sign * u[t.function][1];
}

std::vector<std::array<int, 2>> SparsePolynomial::hessian_pairs() const {
  std::vector<std::array<int, 2>> pairs;
  pairs.reserve(3 * monomials.size() + univariate.size());
  for (const Monomial& m : monomials)
    for (const auto& [k, l, other] : kPairs) {
      (void)other;
      if (m.v[k] < 0 || m.v[l] < 0)
        pairs.push_back({-1, -1});
      else
        pairs.push_back({std::max(m.v[k], m.v[l]), std::min(m.v[k], m.v[l])});
    }
  for (const UnivariateTerm& t : univariate)
    pairs.push_back({t.variable, t.variable});
  return pairs;
}

void SparsePolynomial::add_hessian(const double* x, const UnivariateValues& u, double scale,
                                   const int* slots, double* H) const {
  for (const Monomial& m : monomials) {
    for (const auto& [k, l, other] : kPairs) {
      const int slot = *slots++;
      if (slot < 0) continue;
      // d2 (x_a x_b) / dx_a dx_b = 1 off the diagonal; on it both ordered pairs count: 2
      const double multiplicity = m.v[k] == m.v[l] ? 2.0 : 1.0;
      H[slot] += scale * multiplicity * m.c * factor(x, m.v[other]);
    }
  }
  for (const UnivariateTerm& t : univariate) {
    const int slot = *slots++;
    if (slot >= 0) H[slot] += scale * t.sign * u[t.function][2];
  }
}

std::vector<int> SparsePolynomial::variables() const {
  std::vector<int> vars;
  for (const Monomial& m : monomials)
    for (int v : m.v)
      if (v >= 0) vars.push_back(v);
  for (const UnivariateTerm& t : univariate)
    vars.push_back(t.variable);
  std::sort(vars.begin(), vars.end());
  vars.erase(std::unique(vars.begin(), vars.end()), vars.end());
  return vars;
}

}  // namespace vaultgraph::geometry
