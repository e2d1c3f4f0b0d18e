// Mehrotra predictor-corrector interior-point method for QpSolver's QPs (see
// qp_interior_point.hpp).
//
// Newton step of the perturbed KKT conditions, per inequality row i with finite bounds
// (terms of an absent bound are dropped):
//   P dx + A^T dy          = -r_d,   r_d = P x + q + A^T y
//   A_i dx - dt_l          = -r_l,   r_l = A_i x - t_l - l_i
//   A_i dx + dt_u          = -r_u,   r_u = A_i x + t_u - u_i
//   z_l dt_l + t_l dz_l    = c_l,    c_l = sigma mu - t_l z_l (- dt_l^aff dz_l^aff)
//   z_u dt_u + t_u dz_u    = c_u
//   dy_i = dz_u - dz_l.
// Eliminating: dt_l = A_i dx + r_l, dz_l = (c_l - z_l dt_l) / t_l, dt_u = -r_u - A_i dx,
// dz_u = (c_u - z_u dt_u) / t_u, so dy_i = g_i + D_i A_i dx with
//   D_i = z_l / t_l + z_u / t_u,   g_i = (c_u + z_u r_u) / t_u - (c_l - z_l r_l) / t_l,
// and the reduced system of the header remains.
//
// Identifying the active set early (solve's identify_error): near the solution the iterates
// converge superlinearly, and per bound the Tapia indicators t^k / t^(k-1) and z^k / z^(k-1)
// tend to 0 and 1 on an active bound, to 1 and 0 on an inactive one (El-Bakry, Tapia & Zhang
// 1996, Sec. 5); the bound is guessed active when its multiplier's ratio is the larger one.
// Unlike the slack-versus-multiplier test of the final iterate, the ratios separate the rows
// before t and z do: on QPEdit's 758-vertex random edits the guess is exact 2-4 iterations
// before that test is, at errors of 1e-5 to 1e-8.
#include "geometry/optimization/qp_interior_point.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/core/types.hpp"

namespace vaultgraph::geometry {

using SpMat = Eigen::SparseMatrix<double>;
using Vec = Eigen::VectorXd;

struct InteriorPointQp::Impl {
  int n = 0, m = 0;
  SpMat P;
  // A and A^T row by row: the products in the iteration gather (one dot product per row)
  // where the column-major ones scatter (QPEdit at 758 vertices: ~0.05 ms less per iteration).
  // A^T row by row is A's own column-major storage, a copy.
  Eigen::SparseMatrix<double, Eigen::RowMajor> Ar, Atr;
  std::vector<bool> eq;
  std::shared_ptr<QpNormalMatrix> normal;
  // equalities: a_i a_i^T / delta in the normal matrix. Each Newton step then meets them up
  // to delta times its change of y_E; with 1e-9 (relative to P) the segment planes of a
  // 4,608-vertex QPEdit ended 1e-8 off, which moved *1 by up to 1e-6 when QPEdit re-imposed
  // them; 1e-12 meets them to round-off
  double delta = 1e-12;
  Vec eq_weight;             // 1 / delta on equality rows, 0 elsewhere
  std::vector<int> eq_rows;  // the equality rows, and A's block of them (and transposed)
  SpMat AE, AEt;

  // The reduced system of the header in normal form: with dy_E = (A_E dx - re) / delta,
  // (P + A_I^T D A_I + A_E^T A_E / delta) dx = rx + A_E^T re / delta. False on a non-positive
  // pivot.
  bool factorize(const Vec& D) { return normal->factorize(D + eq_weight, 1e-3 * delta); }

  // dx and (scattered into the rows of a size-m vector) dy_E for right-hand sides rx, re
  // (only the equality rows of re_rows are read: the others may hold infinite bounds)
  void solve(const Vec& rx, const Vec& re_rows, Vec& dx, Vec& dy_rows) const {
    const int mE = int(eq_rows.size());
    Vec re(mE);
    for (int k = 0; k < mE; ++k)
      re[k] = re_rows[eq_rows[k]];
    const double weight = 1 / delta;  // the equalities' row weight, as in the normal matrix
    dx = normal->solve(rx + AEt * (re * weight));
    const Vec dyE = (AE * dx - re) * weight;
    dy_rows = Vec::Zero(m);
    for (int k = 0; k < mE; ++k)
      dy_rows[eq_rows[k]] = dyE[k];
  }
};

InteriorPointQp::InteriorPointQp(const SpMat& P, const SpMat& A, const std::vector<bool>& equality,
                                 std::shared_ptr<QpNormalMatrix> normal)
    : impl_(std::make_unique<Impl>()) {
  Impl& I = *impl_;
  I.n = int(P.rows());
  I.m = int(A.rows());
  if (P.cols() != I.n || A.cols() != I.n || int(equality.size()) != I.m)
    throw GeometryError("InteriorPointQp: inconsistent sizes");
  I.P = P;
  I.Ar = A;
  I.Atr = A.transpose();
  I.eq = equality;
  I.normal = normal ? std::move(normal) : std::make_shared<QpNormalMatrix>(P, A);
  double scale = 1;
  for (int j = 0; j < I.n; ++j)
    scale = std::max(scale, std::abs(P.coeff(j, j)));
  I.delta = 1e-12 * scale;
  I.eq_weight = Vec::Zero(I.m);
  for (int i = 0; i < I.m; ++i)
    if (equality[i]) I.eq_weight[i] = 1 / I.delta, I.eq_rows.push_back(i);
  // A_E = (rows eq_rows of A): a selection matrix times A
  SpMat select(Eigen::Index(I.eq_rows.size()), I.m);
  for (std::size_t k = 0; k < I.eq_rows.size(); ++k)
    select.insert(Eigen::Index(k), I.eq_rows[k]) = 1.0;
  I.AE = select * A;
  I.AEt = I.AE.transpose();
}
InteriorPointQp::~InteriorPointQp() = default;

const std::vector<bool>& InteriorPointQp::equality() const {
  return impl_->eq;
}

InteriorPointResult InteriorPointQp::solve(
    const Vec& q, const Vec& l, const Vec& u, int max_iterations, double tolerance, double accept,
    double identify_error,
    const std::function<bool(const std::vector<signed char>&)>& on_identified) {
  const Impl& I = *impl_;
  Impl& W = *impl_;
  const int m = I.m;
  InteriorPointResult res;
  std::vector<char> has_l(m, 0), has_u(m, 0);
  int pairs = 0, pairs_u = 0;
  double bound_scale = 1;
  if (q.size() != I.n || l.size() != m || u.size() != m)
    throw GeometryError("InteriorPointQp::solve: sizes do not match the constructor's");
  for (int i = 0; i < m; ++i) {
    if (I.eq[i] != (l[i] == u[i]))
      throw GeometryError("InteriorPointQp::solve: row " + std::to_string(i) +
                          (I.eq[i] ? " was declared an equality but has l != u"
                                   : " has l == u but was not declared an equality"));
    if (I.eq[i]) {
      bound_scale = std::max(bound_scale, std::abs(l[i]));
      continue;
    }
    has_l[i] = std::isfinite(l[i]);
    has_u[i] = std::isfinite(u[i]);
    pairs += has_l[i] + has_u[i];
    pairs_u += has_u[i];
    if (has_l[i]) bound_scale = std::max(bound_scale, std::abs(l[i]));
    if (has_u[i]) bound_scale = std::max(bound_scale, std::abs(u[i]));
  }
  // start: minimize 1/2 x^T P x + q^T x + 1/2 sum_I (A_i x - c_i)^2, c_i a finite bound (the
  // midpoint of two), equalities held
  Vec D = Vec::Zero(m), c = Vec::Zero(m), x, y, dummy;
  for (int i = 0; i < m; ++i)
    if (has_l[i] || has_u[i]) {
      D[i] = 1;
      c[i] = has_l[i] && has_u[i] ? 0.5 * (l[i] + u[i]) : has_l[i] ? l[i] : u[i];
    }
  if (!W.factorize(D)) return res;
  I.solve(-q + I.Atr * c, l, x, y);
  Vec Ax = I.Ar * x;
  Vec tl = Vec::Zero(m), tu = Vec::Zero(m), zl = Vec::Zero(m), zu = Vec::Zero(m);
  // slacks shifted positive (Mehrotra 1992), multipliers at the dual residual's scale, then
  // balanced so that t z starts uniform-ish
  double tmin = std::numeric_limits<double>::infinity(), scale_d = 1e-8;
  for (int i = 0; i < m; ++i) {
    if (has_l[i]) tl[i] = Ax[i] - l[i], tmin = std::min(tmin, tl[i]);
    if (has_u[i]) tu[i] = u[i] - Ax[i], tmin = std::min(tmin, tu[i]);
  }
  scale_d = std::max({scale_d, q.lpNorm<Eigen::Infinity>(), (I.P * x).lpNorm<Eigen::Infinity>()});
  const double shift = std::max(0.0, -1.5 * tmin) + 1e-3 * bound_scale;
  double tz = 0, st = 0, sz = 0;
  for (int i = 0; i < m; ++i) {
    if (has_l[i]) tl[i] += shift, zl[i] = scale_d, tz += tl[i] * zl[i], st += tl[i], sz += zl[i];
    if (has_u[i]) tu[i] += shift, zu[i] = scale_d, tz += tu[i] * zu[i], st += tu[i], sz += zu[i];
  }
  if (pairs > 0) {
    const double dt = 0.5 * tz / sz, dz = 0.5 * tz / st;
    for (int i = 0; i < m; ++i) {
      if (has_l[i]) tl[i] += dt, zl[i] += dz;
      if (has_u[i]) tu[i] += dt, zu[i] += dz;
    }
  }
  // y: z_u - z_l on inequality rows, the equality multipliers (from the start solve) on E
  for (int i = 0; i < m; ++i)
    if (!I.eq[i]) y[i] = zu[i] - zl[i];

  Vec rl(m), ru(m), re(m), g(m), dx, dyE, dtl(m), dzl(m), Adx(m), rhs(I.n);
  Vec dtu = Vec::Zero(m), dzu = Vec::Zero(m);
  // without upper bounds (QPEdit's rows) their terms are skipped, not computed as zeros: the
  // values are the same (t = z = 0 on an absent bound), the row loops ~1/3 shorter
  const bool upper = pairs_u > 0;
  std::vector<char> eq(I.eq.begin(), I.eq.end());  // a byte per row for the row loops
  // 1 / t per bound, 0 where the bound is absent (then t = z = 0 and every term of that bound
  // vanishes: the loops below need no branches and one division per bound and iteration)
  Vec itl = Vec::Zero(m), itu = Vec::Zero(m), hl = Vec::Zero(m), hu = Vec::Zero(m);
  for (int i = 0; i < m; ++i) {
    hl[i] = has_l[i];
    hu[i] = has_u[i];
  }
  // the direction for complementarity right-hand sides cl, cu (D factorized; cl, cu are 0
  // on absent bounds)
  auto direction = [&](const Vec& rd, const Vec& cl, const Vec& cu) {
    for (int i = 0; i < m; ++i)
      g[i] = (upper ? (cu[i] + zu[i] * ru[i]) * itu[i] : 0.0) - (cl[i] - zl[i] * rl[i]) * itl[i];
    rhs.noalias() = -rd;
    rhs.noalias() -= I.Atr * g;
    I.solve(rhs, -re, dx, dyE);
    Adx.noalias() = I.Ar * dx;
    for (int i = 0; i < m; ++i) {
      dtl[i] = hl[i] * (Adx[i] + rl[i]);
      dzl[i] = (cl[i] - zl[i] * dtl[i]) * itl[i];
    }
    if (upper)
      for (int i = 0; i < m; ++i) {
        dtu[i] = hu[i] * (-ru[i] - Adx[i]);
        dzu[i] = (cu[i] - zu[i] * dtu[i]) * itu[i];
      }
  };
  // the largest step that keeps t, z >= 0 (not capped at 1: the step taken is
  // min(1, 0.995 max_step), so a full Newton step is possible)
  // Branch-free (the signs of dt, dz are data: branching on them mispredicted about every
  // other row, 40 % of the iteration's row work at 758 vertices): each bound's ratio -t / d is
  // +inf when d >= 0 (divided by -0: t > 0), NaN on an absent bound (t = d = 0), and the
  // comparison r < a drops NaNs; the minimum is exact, so the result does not depend on the
  // order (two chains, and the upper bounds' loop only when there are any).
  const auto ratio = [](double t, double d) { return -t / (d < 0 ? d : -0.0); };
  auto max_step = [&] {
    double a0 = std::numeric_limits<double>::infinity(), a1 = a0;
    for (int i = 0; i < m; ++i) {
      const double r0 = ratio(tl[i], dtl[i]), r1 = ratio(zl[i], dzl[i]);
      a0 = r0 < a0 ? r0 : a0;
      a1 = r1 < a1 ? r1 : a1;
    }
    if (pairs_u)
      for (int i = 0; i < m; ++i) {
        const double r0 = ratio(tu[i], dtu[i]), r1 = ratio(zu[i], dzu[i]);
        a0 = r0 < a0 ? r0 : a0;
        a1 = r1 < a1 ? r1 : a1;
      }
    return std::min(a0, a1);
  };
  Vec cl(m), cu(m);
  double best_err = std::numeric_limits<double>::infinity();
  int since_best = 0;
  Vec best_x = x, best_y = y, best_tl = tl, best_tu = tu, best_zl = zl, best_zu = zu;
  // the current iterate is the best one: the step below moves it into best_* (swapping the
  // storage) instead of copying it every iteration
  bool current_best = false;
  // identify_error > 0: the previous iterate's slacks and multipliers, and the Tapia guesses
  // of this iteration and the one before (-1 / +1 lower / upper bound active, 2 equality)
  Vec prev_tl, prev_tu, prev_zl, prev_zu;
  std::vector<signed char> guess, prev_guess;
  bool identified = false, offered = false;
  for (int it = 0;; ++it) {
    Ax = I.Ar * x;
    const Vec rd = I.P * x + q + I.Atr * y;
    double rp = 0, mu = 0;
    for (int i = 0; i < m; ++i) {
      rl[i] = has_l[i] ? Ax[i] - tl[i] - l[i] : 0.0;
      ru[i] = has_u[i] ? Ax[i] + tu[i] - u[i] : 0.0;
      re[i] = eq[i] ? Ax[i] - l[i] : 0.0;
      rp = std::max({rp, std::abs(rl[i]), std::abs(ru[i]), std::abs(re[i])});
      mu += tl[i] * zl[i] + tu[i] * zu[i];  // 0 on absent bounds
    }
    mu = pairs ? mu / pairs : 0.0;
    res.mu = mu;
    res.iterations = it;
    // scales of the data only: measured against |A x| or |A^T y| the residuals of an
    // infeasible problem would look small as its iterates diverge
    const double sd = 1 + q.lpNorm<Eigen::Infinity>();
    const double sp = bound_scale;
    // relative error of this iterate; near the end the reduced system's round-off (D ~ 1/t)
    // bounds the dual residual, so also stop when the error has not improved for 3 steps
    // complementarity row by row: of each bound's slack and multiplier, the smaller one,
    // relative to its scale (a mean like mu hides rows whose multiplier is ~1e-9: their
    // slack may still be ~1e-5, and x with it)
    const double ys = std::max(y.lpNorm<Eigen::Infinity>(), 1e-12 * sd);
    double comp = 0;
    for (int i = 0; i < m; ++i) {
      if (has_l[i]) comp = std::max(comp, std::min(tl[i] / sp, zl[i] / ys));
      if (has_u[i]) comp = std::max(comp, std::min(tu[i] / sp, zu[i] / ys));
    }
    const double err = std::max({rp / sp, rd.lpNorm<Eigen::Infinity>() / sd, comp});
    // broken down (std::max drops NaNs, so test the iterate itself): keep the best so far
    if (!std::isfinite(err) || !x.allFinite() || !y.allFinite()) break;
    if (err < best_err) {
      best_err = err;
      since_best = -1;
      current_best = true;
    }
    if (identify_error > 0) {
      if (it > 0) {
        const double ysi = std::max(y.lpNorm<Eigen::Infinity>(), 1e-300), zmin = 1e-7 * ysi;
        // active when the multiplier's ratio beats the slack's (and it carries force)
        // branch-free, as max_step (t, z of an absent bound are 0: never active)
        const auto tapia = [&](double t, double t0, double z, double z0) {
          return (z > zmin) & (z * t0 > t * z0);  // z / z0 > t / t0 (all positive)
        };
        guess.resize(m);
        for (int i = 0; i < m; ++i) {
          const int lo = tapia(tl[i], prev_tl[i], zl[i], prev_zl[i]);
          const int up = tapia(tu[i], prev_tu[i], zu[i], prev_zu[i]);
          guess[i] = static_cast<signed char>(eq[i] ? 2 : lo ? -1 : up);
        }
        if (err <= identify_error && guess == prev_guess && !offered) {
          offered = true;
          if (!on_identified || on_identified(guess)) {
            identified = true;
            res.error = err;
            break;
          }
        }
        prev_guess.swap(guess);
      }
      prev_tl = tl, prev_tu = tu, prev_zl = zl, prev_zu = zu;
    }
    if (err <= tolerance) break;
    // stalled: no new best for 3 iterations once close (early on the error need not fall
    // monotonically while the iterates centre)
    if (best_err < 1e-4) ++since_best;
    if (it >= max_iterations || since_best >= 3) break;
    for (int i = 0; i < m; ++i) {
      itl[i] = has_l[i] ? 1 / tl[i] : 0.0;
      itu[i] = upper && has_u[i] ? 1 / tu[i] : 0.0;
      D[i] = zl[i] * itl[i] + (upper ? zu[i] * itu[i] : 0.0);
    }
    if (!W.factorize(D)) break;
    // predictor (affine scaling, sigma = 0)
    cl = -tl.cwiseProduct(zl);  // 0 on absent bounds (t = z = 0 there)
    cu = -tu.cwiseProduct(zu);
    direction(rd, cl, cu);
    const double a_aff = std::min(1.0, max_step());
    double mu_aff = 0;
    for (int i = 0; i < m; ++i) {
      if (has_l[i]) mu_aff += (tl[i] + a_aff * dtl[i]) * (zl[i] + a_aff * dzl[i]);
      if (has_u[i]) mu_aff += (tu[i] + a_aff * dtu[i]) * (zu[i] + a_aff * dzu[i]);
    }
    mu_aff = pairs ? mu_aff / pairs : 0.0;
    const double sigma = mu > 0 ? std::pow(std::clamp(mu_aff / mu, 0.0, 1.0), 3) : 0.0;
    // corrector: centring plus Mehrotra's second-order term
    for (int i = 0; i < m; ++i) {
      cl[i] = has_l[i] ? sigma * mu - tl[i] * zl[i] - dtl[i] * dzl[i] : 0.0;
      cu[i] = has_u[i] ? sigma * mu - tu[i] * zu[i] - dtu[i] * dzu[i] : 0.0;
    }
    direction(rd, cl, cu);
    const double a = std::min(1.0, 0.995 * max_step());
    // v += a d, the old v kept as the best iterate when it is (the same sums either way)
    const auto step = [&](Vec& v, Vec& best, const Vec& d) {
      if (!current_best) {
        v += a * d;
        return;
      }
      v.swap(best);
      v = best + a * d;
    };
    step(x, best_x, dx);
    // (dt, dz are 0 on absent bounds and equality rows)
    step(tl, best_tl, dtl);
    step(zl, best_zl, dzl);
    if (upper) step(tu, best_tu, dtu), step(zu, best_zu, dzu);
    if (current_best) y.swap(best_y);
    const Vec& y_old = current_best ? best_y : y;
    for (int i = 0; i < m; ++i)
      y[i] = eq[i] ? y_old[i] + a * dyE[i] : zu[i] - zl[i];
    current_best = false;
  }
  if (identified) {
    res.status = QpStatus::solved;
    res.identified = true;
    res.x = x;
    res.y = y;
    res.active = std::move(guess);
    return res;
  }
  if (current_best) {  // the last iterate is the best one
    best_x.swap(x), best_y.swap(y), best_tl.swap(tl), best_zl.swap(zl);
    if (upper) best_tu.swap(tu), best_zu.swap(zu);
  }
  // the best iterate: solved when it met the tolerance, or came within `accept` of it (the
  // caller polishes the active set anyway)
  res.status = best_err <= accept ? QpStatus::solved : QpStatus::not_converged;
  res.error = best_err;
  res.x = best_x;
  res.y = best_y;
  // active: the bound's multiplier dominates its slack, each relative to its own scale
  // (multipliers to the largest one, slacks to the bounds), and is not negligible (a weakly
  // active row, t and z both ~0, carries no force: leaving it out keeps the active rows
  // independent, and the optimum is the same without it)
  const double ys = std::max(best_y.lpNorm<Eigen::Infinity>(), 1e-300);
  const double zmin = 1e-7 * ys;
  const auto dominates = [&](double z, double t) { return z / ys > t / bound_scale && z > zmin; };
  res.active.assign(m, 0);
  for (int i = 0; i < m; ++i)
    res.active[i] = I.eq[i]                                         ? 2
                    : has_l[i] && dominates(best_zl[i], best_tl[i]) ? -1
                    : has_u[i] && dominates(best_zu[i], best_tu[i]) ? 1
                                                                    : 0;
  return res;
}

}  // namespace vaultgraph::geometry
