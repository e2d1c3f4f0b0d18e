// best_fit / feasible in the reduced space of the weights: the height solve (R1), the merit
// and its adjoint gradient (R2)-(R4), and the primal-dual barrier Newton method on them
// (reduced_best_fit.hpp).
#include "geometry/assessment/reduced_best_fit.hpp"

#include <Eigen/LU>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>

#include "geometry/equilibrium/height_solve.hpp"

namespace vaultgraph::geometry {

using SpMat = Eigen::SparseMatrix<double>;
using Triplets = std::vector<Eigen::Triplet<double>>;

bool reduced_best_fit_applies(const ThrustProblem& P, const ThrustInEnvelopeOptions& o) {
  const bool objective =
      o.objective == AssessmentObjective::best_fit || o.objective == AssessmentObjective::feasible;
  return objective && o.supports != SupportModel::joint && P.nlp.x_lo[P.s()] == P.nlp.x_hi[P.s()];
}

struct ReducedBestFit::Impl {
  const ThrustProblem& P;
  std::vector<int> wvar;          ///< free weights (vertex index)
  std::vector<int> hvar;          ///< free heights (vertex index): free vertices and free supports
  std::vector<int> svar;          ///< free support heights (vertex index), a subset of hvar
  std::vector<int> pos_h, pos_f;  ///< vertex -> index in hvar / free_vertices, -1 if none
  std::vector<double> lo, hi;     ///< (T3) per hvar
  Eigen::VectorXd nu_up, nu_lo;   ///< (R3) multipliers per hvar
  double rho = 0;
  SpMat Aw;  ///< rows x #wvar: dr/dw of the free weights
  HeightSolver solver;
  VertexData<bool> fixed;

  // the point
  std::vector<double> x;
  Eigen::VectorXd r_rows, slack;  ///< r per star row, r - eps
  EdgeData<double> r_edges;
  VertexData<double> z, lam;  ///< heights, adjoint (0 off the free vertices)
  Eigen::VectorXd g_h;        ///< dPhi/dz (objective + AL) per hvar
  Eigen::VectorXd h_h;        ///< d2Phi/dz2 per hvar

  static VertexData<bool> fixed_of(const ThrustProblem& P) {
    VertexData<bool> f(P.n, true);
    for (int i : P.free_vertices)
      f[i] = false;
    return f;
  }

  explicit Impl(const ThrustProblem& problem)
      : P(problem), solver(problem.topology, fixed_of(problem)), fixed(fixed_of(problem)) {
    const PolynomialNlp& nlp = P.nlp;
    pos_h.assign(P.n, -1);
    pos_f.assign(P.n, -1);
    for (std::size_t k = 0; k < P.free_vertices.size(); ++k)
      pos_f[P.free_vertices[k]] = static_cast<int>(k);
    for (int v = 0; v < P.n; ++v) {
      if (nlp.x_lo[P.w(v)] != nlp.x_hi[P.w(v)]) wvar.push_back(v);
      if (P.free_height[v]) {
        pos_h[v] = static_cast<int>(hvar.size());
        hvar.push_back(v);
        lo.push_back(nlp.x_lo[P.z(v)]);
        hi.push_back(nlp.x_hi[P.z(v)]);
        if (pos_f[v] < 0) svar.push_back(v);
      }
    }
    nu_up = nu_lo = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(hvar.size()));
    Triplets sel;
    for (std::size_t k = 0; k < wvar.size(); ++k)
      sel.emplace_back(wvar[k], static_cast<int>(k), 1.0);
    SpMat S(P.n, static_cast<Eigen::Index>(wvar.size()));
    S.setFromTriplets(sel.begin(), sel.end());
    Aw = P.star.A * S;
    x = nlp.x0;
  }

  int num_u() const { return static_cast<int>(wvar.size() + svar.size()); }

  /// u0 moved into the interior of (T2) when some r_e(w0) <= eps: r is affine in w, so the
  /// segment from w0 to the weights of *0 (r = c0: the affine function through the three
  /// fixed weights, which changes no r) is mapped to the segment of the r; the point 90 % of
  /// the way to where it enters the interior. u0 unchanged when it is inside, or when c0 is
  /// not inside either (the caller then reports an infeasible start).
  Eigen::VectorXd interior_start(const Eigen::VectorXd& u0) const {
    Eigen::VectorXd w = Eigen::Map<const Eigen::VectorXd>(x.data(), P.n);
    for (std::size_t k = 0; k < wvar.size(); ++k)
      w[P.w(wvar[k])] = u0[static_cast<Eigen::Index>(k)];
    const Eigen::VectorXd s0 = (P.star.A * w + P.star.c0).array() - P.eps;
    const Eigen::VectorXd sd = P.star.c0.array() - P.eps;
    if (s0.minCoeff() > 0 || !(sd.minCoeff() > 0)) return u0;
    // the affine function a.p + b through the fixed weights (one face's three)
    std::vector<int> fixed_w;
    for (int v = 0; v < P.n; ++v)
      if (P.nlp.x_lo[P.w(v)] == P.nlp.x_hi[P.w(v)] && !P.topology.isolated[v]) fixed_w.push_back(v);
    if (fixed_w.size() < 3) return u0;
    Eigen::Matrix3d M;
    Eigen::Vector3d b;
    for (int k = 0; k < 3; ++k) {
      const Point2& q = P.positions[fixed_w[static_cast<std::size_t>(k)]];
      M.row(k) << q.x(), q.y(), 1.0;
      b[k] = x[P.w(fixed_w[static_cast<std::size_t>(k)])];
    }
    const Eigen::Vector3d abc = M.fullPivLu().solve(b);
    // s(theta) = theta s0 + (1 - theta) sd > 0 for theta < theta_max
    double theta_max = 1;
    for (Eigen::Index e = 0; e < s0.size(); ++e)
      if (s0[e] <= 0) theta_max = std::min(theta_max, sd[e] / (sd[e] - s0[e]));
    const double theta = 0.9 * theta_max;
    Eigen::VectorXd u = u0;
    for (std::size_t k = 0; k < wvar.size(); ++k) {
      const Point2& q = P.positions[wvar[k]];
      const double wd = abc[0] * q.x() + abc[1] * q.y() + abc[2];
      u[static_cast<Eigen::Index>(k)] = theta * u0[static_cast<Eigen::Index>(k)] + (1 - theta) * wd;
    }
    return u;
  }

  bool evaluate(const Eigen::VectorXd& u) {
    for (std::size_t k = 0; k < wvar.size(); ++k)
      x[P.w(wvar[k])] = u[static_cast<Eigen::Index>(k)];
    for (std::size_t k = 0; k < svar.size(); ++k)
      x[P.z(svar[k])] = u[static_cast<Eigen::Index>(wvar.size() + k)];
    r_rows = P.star.A * Eigen::Map<const Eigen::VectorXd>(x.data(), P.n) + P.star.c0;
    slack = r_rows.array() - P.eps;
    if (!(slack.minCoeff() > 0)) return false;
    r_edges.assign(P.topology.num_edges(), 0.0);
    for (std::size_t row = 0; row < P.star.edges.size(); ++row)
      r_edges[P.star.edges[row]] = r_rows[static_cast<Eigen::Index>(row)];
    VertexData<double> z_fixed(P.n, 0.0), loads(P.n, 0.0);
    for (int v = 0; v < P.n; ++v)
      if (fixed[v]) z_fixed[v] = x[P.z(v)];
    for (int i : P.free_vertices)
      loads[i] = P.unit_loads[i];  // s = 1
    try {
      solver.factorize(r_edges);
      z = solver.solve(loads, z_fixed);  // (R1)
    } catch (const GeometryError&) {
      return false;
    }
    for (int i : P.free_vertices)
      x[P.z(i)] = z[i];
    const Eigen::Index m = static_cast<Eigen::Index>(hvar.size());
    g_h.resize(m);
    h_h.resize(m);
    for (Eigen::Index k = 0; k < m; ++k) {
      const int v = hvar[static_cast<std::size_t>(k)];
      const double up = std::max(0.0, nu_up[k] + rho * (z[v] - hi[k]));
      const double down = std::max(0.0, nu_lo[k] + rho * (lo[k] - z[v]));
      g_h[k] = 2 * (z[v] - P.target[v]) + up - down;
      h_h[k] = 2 + (up > 0 ? rho : 0) + (down > 0 ? rho : 0);
    }
    // adjoint (R4): L_FF lam = -g_F
    VertexData<double> rhs(P.n, 0.0);
    for (int i : P.free_vertices)
      rhs[i] = -g_h[pos_h[i]];
    lam = solver.solve(rhs, VertexData<double>(P.n, 0.0));
    return true;
  }

  double objective() const {
    double f = 0;
    for (int v : hvar)
      f += (z[v] - P.target[v]) * (z[v] - P.target[v]);
    return f;
  }

  double merit(double mu) const {
    double al = 0;
    for (std::size_t k = 0; k < hvar.size(); ++k) {
      const Eigen::Index q = static_cast<Eigen::Index>(k);
      const double up = std::max(0.0, nu_up[q] + rho * (z[hvar[k]] - hi[k]));
      const double down = std::max(0.0, nu_lo[q] + rho * (lo[k] - z[hvar[k]]));
      al += (up * up - nu_up[q] * nu_up[q] + down * down - nu_lo[q] * nu_lo[q]) / (2 * rho);
    }
    return objective() + al - mu * slack.array().log().sum();
  }

  /// per star row: (z_i - z_j)(lam_i - lam_j), the adjoint part of the factor of A_e,: in (R4)
  Eigen::VectorXd row_factors() const {
    Eigen::VectorXd c(slack.size());
    for (std::size_t row = 0; row < P.star.edges.size(); ++row) {
      const auto [i, j] = P.topology.edges[P.star.edges[row]];
      const Eigen::Index q = static_cast<Eigen::Index>(row);
      c[q] = (z[i] - z[j]) * (lam[i] - lam[j]);
    }
    return c;
  }

  /// the dual infeasibility with multipliers y of (T2): J_w^T lam - A_w^T y, and for the
  /// support heights g_s - sum_j r_sj lam_j (R4 with mu / slack replaced by y)
  Eigen::VectorXd lagrangian_gradient(const Eigen::VectorXd& y) const {
    Eigen::VectorXd c = row_factors() - y;
    Eigen::VectorXd g(num_u());
    g.head(static_cast<Eigen::Index>(wvar.size())) = Aw.transpose() * c;
    for (std::size_t k = 0; k < svar.size(); ++k) {
      const int s = svar[k];
      double v = g_h[pos_h[s]];
      for (std::size_t a = 0; a < P.topology.vertex_edges[s].size(); ++a)
        v -= r_edges[P.topology.vertex_edges[s][a]] * lam[P.topology.vertex_neighbors[s][a]];
      g[static_cast<Eigen::Index>(wvar.size() + k)] = v;
    }
    return g;
  }

  Eigen::VectorXd merit_gradient(double mu) const {
    return lagrangian_gradient(mu * slack.cwiseInverse());
  }

  double bound_violation() const {
    double worst = 0;
    for (std::size_t k = 0; k < hvar.size(); ++k)
      worst = std::max({worst, z[hvar[k]] - hi[k], lo[k] - z[hvar[k]]});
    return worst;
  }
};

ReducedBestFit::ReducedBestFit(const ThrustProblem& problem)
    : impl_(std::make_unique<Impl>(problem)) {
  impl_->rho = 1.0;
}
ReducedBestFit::~ReducedBestFit() = default;
ReducedBestFit::ReducedBestFit(ReducedBestFit&&) noexcept = default;
int ReducedBestFit::num_independent() const {
  return impl_->num_u();
}
Eigen::VectorXd ReducedBestFit::independent_of(const std::vector<double>& x) const {
  Eigen::VectorXd u(impl_->num_u());
  const std::size_t nw = impl_->wvar.size();
  for (std::size_t k = 0; k < nw; ++k)
    u[static_cast<Eigen::Index>(k)] = x[impl_->P.w(impl_->wvar[k])];
  for (std::size_t k = 0; k < impl_->svar.size(); ++k)
    u[static_cast<Eigen::Index>(nw + k)] = x[impl_->P.z(impl_->svar[k])];
  return u;
}
bool ReducedBestFit::evaluate(const Eigen::VectorXd& u) {
  return impl_->evaluate(u);
}
double ReducedBestFit::objective() const {
  return impl_->objective();
}
double ReducedBestFit::merit(double mu) const {
  return impl_->merit(mu);
}
Eigen::VectorXd ReducedBestFit::merit_gradient(double mu) const {
  return impl_->merit_gradient(mu);
}
void ReducedBestFit::set_bound_multipliers(const Eigen::VectorXd& upper,
                                           const Eigen::VectorXd& lower) {
  impl_->nu_up = upper;
  impl_->nu_lo = lower;
}
double ReducedBestFit::bound_violation() const {
  return impl_->bound_violation();
}
std::vector<double> ReducedBestFit::point() const {
  return impl_->x;
}

namespace {

/// The Newton step of the barrier problem at the evaluated point: the lifted KKT system of
/// (dw, dz, lam+) with dz eliminated, for (T2) multipliers y (D = y / slack).
class NewtonSystem {
 public:
  NewtonSystem(ReducedBestFit::Impl& p, bool exact) : p_(p), exact_(exact) {}

  /// Assembles and factorizes with inertia correction; false when no shift gives the
  /// inertia (#w positive, #F negative).
  bool factorize(const Eigen::VectorXd& y) {
    const ThrustProblem& P = p_.P;
    const Eigen::Index nw = static_cast<Eigen::Index>(p_.wvar.size());
    const Eigen::Index nh = static_cast<Eigen::Index>(p_.hvar.size());
    const Eigen::Index nf = static_cast<Eigen::Index>(P.free_vertices.size());
    const Eigen::Index rows = p_.slack.size();
    // E_z (F x rows): z_i - z_j; E_lam (h x rows): lam_k - lam_j; J_z (F x h): the Laplacian
    Triplets ez, el, jz;
    for (Eigen::Index row = 0; row < rows; ++row) {
      const auto [i, j] = P.topology.edges[P.star.edges[static_cast<std::size_t>(row)]];
      const double r = p_.r_rows[row];
      for (const auto& [a, b] : {std::pair{i, j}, std::pair{j, i}}) {
        if (p_.pos_f[a] >= 0) {
          ez.emplace_back(p_.pos_f[a], row, p_.z[a] - p_.z[b]);
          jz.emplace_back(p_.pos_f[a], p_.pos_h[a], r);
          if (p_.pos_h[b] >= 0) jz.emplace_back(p_.pos_f[a], p_.pos_h[b], -r);
        }
        if (p_.pos_h[a] >= 0) el.emplace_back(p_.pos_h[a], row, p_.lam[a] - p_.lam[b]);
      }
    }
    SpMat Ez(nf, rows), El(nh, rows), Jz(nf, nh);
    Ez.setFromTriplets(ez.begin(), ez.end());
    El.setFromTriplets(el.begin(), el.end());
    Jz.setFromTriplets(jz.begin(), jz.end());
    const Eigen::VectorXd D = y.cwiseQuotient(p_.slack);
    const SpMat Jw = Ez * p_.Aw;
    const SpMat DA = D.asDiagonal() * p_.Aw;
    SpMat K11 = SpMat(p_.Aw.transpose()) * DA;
    SpMat K21 = Jw;
    hinv_ = p_.h_h.cwiseInverse();
    SpMat JzH = Jz * hinv_.asDiagonal();
    SpMat K22 = -(JzH * SpMat(Jz.transpose()));
    if (exact_) {
      Hzw_ = El * p_.Aw;
      const SpMat HinvHzw = hinv_.asDiagonal() * Hzw_;
      K11 -= SpMat(Hzw_.transpose()) * HinvHzw;
      K21 -= Jz * HinvHzw;
    }
    Jz_ = Jz;
    // the support heights of u are part of z: eliminated with it, the step's dz gives them
    const Eigen::Index n = nw + nf;
    double shift = 0;
    for (int attempt = 0; attempt < 25; ++attempt) {
      Triplets k;
      k.reserve(static_cast<std::size_t>(K11.nonZeros() + 2 * K21.nonZeros() + K22.nonZeros() + n));
      for (int c = 0; c < K11.outerSize(); ++c)
        for (SpMat::InnerIterator it(K11, c); it; ++it)
          if (it.row() >= it.col()) k.emplace_back(it.row(), it.col(), it.value());
      for (int c = 0; c < K21.outerSize(); ++c)
        for (SpMat::InnerIterator it(K21, c); it; ++it)
          k.emplace_back(nw + it.row(), it.col(), it.value());
      for (int c = 0; c < K22.outerSize(); ++c)
        for (SpMat::InnerIterator it(K22, c); it; ++it)
          if (it.row() >= it.col()) k.emplace_back(nw + it.row(), nw + it.col(), it.value());
      for (Eigen::Index i = 0; i < nw; ++i)
        k.emplace_back(i, i, shift + 1e-12);
      SpMat K(n, n);
      K.setFromTriplets(k.begin(), k.end());
      if (!analyzed_) {
        ldlt_.analyzePattern(K);
        analyzed_ = true;
        nnz_ = K.nonZeros();
      } else if (K.nonZeros() != nnz_) {
        ldlt_.analyzePattern(K);
        nnz_ = K.nonZeros();
      }
      ldlt_.factorize(K);
      ++factorizations_;
      if (ldlt_.info() == Eigen::Success) {
        const Eigen::VectorXd d = ldlt_.vectorD();
        const Eigen::Index negative = (d.array() < 0).count();
        if (negative == nf && (d.array() != 0).all() && d.allFinite()) {
          if (shift > 0) last_shift_ = shift;
          return true;
        }
      }
      if (!exact_ && attempt > 0) return false;
      // Ipopt's inertia correction (delta_w: first 1e-4 or a third of the last, then x 8),
      // here on w only, whose block K11 carries the indefinite cross terms
      shift = shift == 0 ? (last_shift_ > 0 ? std::max(1e-20, last_shift_ / 3) : 1e-4) : 8 * shift;
    }
    return false;
  }

  /// The step (du for u = (w, z_S)) and the w part of the new multipliers' right-hand side.
  Eigen::VectorXd step(double mu, Eigen::VectorXd* dw_out) const {
    const ThrustProblem& P = p_.P;
    const Eigen::Index nw = static_cast<Eigen::Index>(p_.wvar.size());
    const Eigen::Index nf = static_cast<Eigen::Index>(P.free_vertices.size());
    Eigen::VectorXd rhs(nw + nf);
    const Eigen::VectorXd mu_s = mu * p_.slack.cwiseInverse();
    const Eigen::VectorXd hg = hinv_.cwiseProduct(p_.g_h);
    rhs.head(nw) = p_.Aw.transpose() * mu_s;
    if (exact_) rhs.head(nw) += Hzw_.transpose() * hg;
    rhs.tail(nf) = Jz_ * hg;
    const Eigen::VectorXd sol = ldlt_.solve(rhs);
    const Eigen::VectorXd dw = sol.head(nw), lam_new = sol.tail(nf);
    // dz = -H^-1 (g + H_zw dw + J_z^T lam+)
    Eigen::VectorXd t = p_.g_h + SpMat(Jz_.transpose()) * lam_new;
    if (exact_) t += Hzw_ * dw;
    const Eigen::VectorXd dz = -hinv_.cwiseProduct(t);
    Eigen::VectorXd du(p_.num_u());
    du.head(nw) = dw;
    for (std::size_t k = 0; k < p_.svar.size(); ++k)
      du[nw + static_cast<Eigen::Index>(k)] = dz[p_.pos_h[p_.svar[k]]];
    if (dw_out) *dw_out = dw;
    return du;
  }

  int factorizations() const { return factorizations_; }
  void set_exact(bool exact) { exact_ = exact; }

 private:
  ReducedBestFit::Impl& p_;
  bool exact_;
  Eigen::SimplicialLDLT<SpMat, Eigen::Lower, Eigen::AMDOrdering<int>> ldlt_;
  bool analyzed_ = false;
  Eigen::Index nnz_ = 0;
  SpMat Hzw_, Jz_;
  Eigen::VectorXd hinv_;
  double last_shift_ = 0;
  int factorizations_ = 0;
};

/// Largest alpha in (0, 1] with v + alpha dv >= (1 - tau) v (fraction to the boundary).
double fraction_to_boundary(const Eigen::VectorXd& v, const Eigen::VectorXd& dv, double tau) {
  double alpha = 1;
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (dv[i] < 0) alpha = std::min(alpha, -tau * v[i] / dv[i]);
  return alpha;
}

}  // namespace

NlpSolution solve_reduced_best_fit(const ThrustProblem& P) {
  return solve_reduced_best_fit(P, ReducedBestFitSettings{});
}

NlpSolution solve_reduced_best_fit(const ThrustProblem& P, const ReducedBestFitSettings& st) {
  ReducedBestFit fit(P);
  ReducedBestFit::Impl& p = *fit.impl_;
  // (R3)'s rho: from a mild penalty (a start far outside the envelope would otherwise be
  // dominated by it), times 10 whenever an update of nu did not cut the violation by 4
  p.rho = 2 * st.initial_penalty;
  double last_violation = INFINITY;
  NlpSolution out;
  Eigen::VectorXd u = p.interior_start(fit.independent_of(P.nlp.x0));
  if (!p.evaluate(u)) {
    out.status = "infeasible_start";
    out.x = P.nlp.x0;
    return out;
  }
  // Ipopt's defaults: mu_init 0.1, kappa_eps 10, kappa_mu 0.2, theta_mu 1.5, tau_min 0.99
  double mu = 0.1;
  const double kappa_eps = 10, kappa_mu = 0.2, theta_mu = 1.5, tau_min = 0.99;
  const double mu_min = st.tolerance / 11;
  Eigen::VectorXd y = mu * p.slack.cwiseInverse();
  NewtonSystem newton(p, st.exact_hessian);
  double dual = 0, complementarity = 0;
  // Ipopt's optimality error E_mu, the dual part relative to the size of its terms (the
  // multipliers of the active (T2) rows are large and their sum cancels to round-off)
  const auto error = [&](double m) {
    const double sd =
        std::max(100.0, y.lpNorm<1>() / static_cast<double>(std::max<Eigen::Index>(1, y.size()))) /
        100;
    dual = p.lagrangian_gradient(y).lpNorm<Eigen::Infinity>();
    const double size = std::max(1.0, (p.Aw.transpose() * y).lpNorm<Eigen::Infinity>());
    complementarity = (p.slack.cwiseProduct(y).array() - m).abs().maxCoeff();
    return std::max(dual / size, complementarity / sd);
  };
  const auto update_bound_multipliers = [&] {
    for (std::size_t k = 0; k < p.hvar.size(); ++k) {
      const Eigen::Index q = static_cast<Eigen::Index>(k);
      const double zk = p.z[p.hvar[k]];
      p.nu_up[q] = std::max(0.0, p.nu_up[q] + p.rho * (zk - p.hi[k]));
      p.nu_lo[q] = std::max(0.0, p.nu_lo[q] + p.rho * (p.lo[k] - zk));
    }
    const double violation = p.bound_violation();
    if (violation > 0.5 * last_violation) p.rho = std::min(2 * st.max_penalty, 10 * p.rho);
    last_violation = violation;
    p.evaluate(u);
  };
  out.status = "max_iterations";
  int it = 0, acceptable_run = 0;
  for (;; ++it) {
    const double e0 = error(0);
    const bool within = p.bound_violation() <= st.constraint_tolerance;
    if (e0 <= st.tolerance && within) {
      out.status = "solved";
      break;
    }
    // Ipopt's acceptable point: acceptable_tol held for acceptable_iter iterations
    acceptable_run = e0 <= st.acceptable_tolerance && within ? acceptable_run + 1 : 0;
    if (acceptable_run >= st.acceptable_iterations) {
      out.status = "solved_to_acceptable_level";
      break;
    }
    newton.set_exact(st.exact_hessian && mu <= st.exact_below_mu);
    // the barrier problem of mu solved: the (T3) multipliers, and the next mu
    for (int stage = 0; stage < 20 && error(mu) <= kappa_eps * mu; ++stage) {
      update_bound_multipliers();
      if (mu > mu_min) mu = std::max(mu_min, std::min(kappa_mu * mu, std::pow(mu, theta_mu)));
    }
    if (it >= st.max_iterations) break;
    if (!newton.factorize(y)) {
      out.status = "inertia";
      break;
    }
    Eigen::VectorXd dw;
    const Eigen::VectorXd du = newton.step(mu, &dw);
    const Eigen::VectorXd ds = p.Aw * dw;
    const double tau = std::max(tau_min, 1 - mu);
    double alpha = fraction_to_boundary(p.slack, ds, tau);
    // y+ = mu / s - D ds (the linearized complementarity)
    const Eigen::VectorXd dy =
        (mu - y.cwiseProduct(ds).array()).matrix().cwiseQuotient(p.slack) - y;
    const double alpha_y = fraction_to_boundary(y, dy, tau);
    const double phi0 = p.merit(mu);
    const double slope = p.merit_gradient(mu).dot(du);
    const Eigen::VectorXd u0 = u;
    bool accepted = false;
    for (int backtrack = 0; backtrack < 40 && !accepted; ++backtrack, alpha *= 0.5) {
      const Eigen::VectorXd trial = u0 + alpha * du;
      if (!p.evaluate(trial)) continue;
      // Armijo, relaxed by the merit's round-off (Ipopt: 10 eps |phi|)
      if (p.merit(mu) <= phi0 + 1e-4 * alpha * std::min(0.0, slope) + 1e-14 * std::abs(phi0)) {
        u = trial;
        accepted = true;
      }
    }
    if (!accepted) {
      p.evaluate(u0);
      out.status = "line_search_failed";
      break;
    }
    y += alpha_y * dy;
    for (Eigen::Index e = 0; e < y.size(); ++e)  // Ipopt's kappa_Sigma safeguard
      y[e] = std::clamp(y[e], mu / (1e10 * p.slack[e]), 1e10 * mu / p.slack[e]);
  }
  error(0);
  out.x = p.x;
  out.objective = p.objective();
  out.iterations = it;
  out.constraint_violation = std::max(0.0, p.bound_violation());
  out.dual_infeasibility = dual;
  out.complementarity = complementarity;
  return out;
}

}  // namespace vaultgraph::geometry
