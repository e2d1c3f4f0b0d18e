// Sparse polynomials of degree <= 3 in the variables of an NLP, plus terms that are a given
// function of one variable (the envelope's bounds lo_i(s), hi_i(s) in the thickness scale s).
// Every function of the thrust-in-envelope problem (docs/assessment.md, Eqs. T1-T4) is of this
// form: equilibrium sum_j r_ij(p) (z_i - z_j) - s f_i is bilinear, the joint constraint is
// cubic, the objectives are linear or quadratic. Value, gradient and Hessian follow exactly
// from the monomials, so the NLP's first and second derivatives are exact by construction:
//
//   m = c x_a x_b x_d          dm/dx_k = c * (product of the other factors), summed over the
//                              positions holding k;  d2m/dx_k dx_l likewise over ordered pairs
//                              of distinct positions (x_a^2 gives 2c on the diagonal).
#pragma once

#include <array>
#include <vector>

namespace vaultgraph::geometry {

/// c * x[v[0]] * x[v[1]] * x[v[2]]; unused positions are -1 (a constant has all three -1).
struct Monomial {
  double c = 0;
  std::array<int, 3> v{-1, -1, -1};
};

/// sign * u_k(x[variable]) for a univariate function u_k given by the caller (value and
/// first and second derivatives), e.g. the intrados height lo_i(s) of vertex i.
struct UnivariateTerm {
  double sign = 1;
  int function = 0;  ///< k, index into the caller's functions
  int variable = 0;
};

/// Value and derivatives of the univariate functions at the current point, filled by the
/// caller for every k: u[k] = {u, u', u''}.
using UnivariateValues = std::vector<std::array<double, 3>>;

struct SparsePolynomial {
  std::vector<Monomial> monomials;
  std::vector<UnivariateTerm> univariate;

  void add(double c, int a = -1, int b = -1, int d = -1) {
    if (c != 0) monomials.push_back({c, {a, b, d}});
  }
  double value(const double* x, const UnivariateValues& u) const;
  /// g[k] += scale * d/dx_k
  void add_gradient(const double* x, const UnivariateValues& u, double scale, double* g) const;
  /// The Hessian's possible non-zeros (k, l), k >= l, one per monomial position pair
  /// (0,1), (0,2), (1,2) and one per univariate term, in that order; {-1, -1} where a pair
  /// is unused. The caller maps them to slots of its sparse Hessian once.
  std::vector<std::array<int, 2>> hessian_pairs() const;
  /// H[slots[k]] += scale * (the k-th pair's second derivative), slots as hessian_pairs()
  /// (-1: skip).
  void add_hessian(const double* x, const UnivariateValues& u, double scale, const int* slots,
                   double* H) const;
  /// The variables it depends on, sorted, unique.
  std::vector<int> variables() const;
};

}  // namespace vaultgraph::geometry
