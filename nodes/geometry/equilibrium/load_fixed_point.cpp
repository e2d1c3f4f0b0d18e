// Height-dependent loads and target heights (see load_fixed_point.hpp).
#include "geometry/equilibrium/load_fixed_point.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <tuple>
#include <utility>
#include <vector>

#include "geometry/core/number_text.hpp"
#include "geometry/equilibrium/gmres.hpp"
#include "geometry/equilibrium/unreachable_target.hpp"

namespace vaultgraph::geometry {

namespace {

using Vec = VertexData<double>;

std::string text(double x) {
  std::ostringstream s;
  s << Shortest{x};
  return s.str();
}

bool counted(const HeightTarget& t, std::size_t i) {
  return t.hidden.empty() || !t.hidden[i];
}

/// mu = 1/lambda for the target, from z = z_h + mu u (header). For a rise T with c = T +
/// lowest support: max_i (z_h,i + mu u_i) = c holds at mu = min over u_i > 0 of
/// (c - z_h,i) / u_i (g(mu) = max_i (...) is continuous and increasing, and g(mu) >= c exactly
/// when some term reaches c), provided c > max_i z_h,i.
/// `active`: the vertex a whose height sets mu (mu = (c - z_h,a) / u_a; Newton's dmu).
/// z_h, the target and the fixed vertices do not change during a fixed point, so c and the
/// numerators c - z_h,i are computed at the first call (NaN where i is no candidate: hidden or
/// fixed, so its quotient never compares below mu); each call is one pass of divisions.
class TargetMu {
 public:
  TargetMu(const Vec& zh, const VertexData<bool>& fixed, const HeightTarget& t)
      : zh_(zh), fixed_(fixed), t_(t) {}
  double operator()(const Vec& u, int& active) {
    const std::size_t n = zh_.size();
    if (t_.kind == HeightTarget::Kind::vertex_height) {
      const int v = t_.vertex;
      if (v < 0 || std::size_t(v) >= n)
        throw UnreachableTarget("target vertex " + std::to_string(v) + " is not a vertex (0.." +
                                std::to_string(n - 1) + ")");
      if (fixed_[v])
        throw UnreachableTarget("target vertex " + std::to_string(v) +
                                " is a support (or hidden): its height is fixed, no scale of the "
                                "force densities moves it");
      if (!(u[v] > 0))
        throw UnreachableTarget(
            "target vertex " + std::to_string(v) +
            " carries no load: its height does not depend on the force densities");
      const double mu = (t_.value - zh_[v]) / u[v];
      active = v;
      if (!(mu > 0))
        throw UnreachableTarget("target_z " + text(t_.value) + " at vertex " + std::to_string(v) +
                                " is unreachable: any compression-only scale keeps it above " +
                                text(zh_[v]) + " (its height without load)");
      return mu;
    }
    if (numerators_.empty()) prepareRise();
    double mu = std::numeric_limits<double>::infinity();
    const double* num = numerators_.data();
    for (std::size_t i = 0; i < n; ++i)
      if (u[i] > 0 && num[i] / u[i] < mu) mu = num[i] / u[i], active = int(i);
    if (!std::isfinite(mu))
      throw UnreachableTarget("target_rise " + text(t_.value) +
                              " is unreachable: no free vertex carries load, so no scale of the "
                              "force densities lifts the vault");
    return mu;
  }

 private:
  void prepareRise() {
    const std::size_t n = zh_.size();
    double lowest = std::numeric_limits<double>::infinity(), highest = -lowest;
    for (std::size_t i = 0; i < n; ++i)
      if (counted(t_, i)) {
        if (fixed_[i]) lowest = std::min(lowest, zh_[i]);
        highest = std::max(highest, zh_[i]);
      }
    if (!std::isfinite(lowest)) throw UnreachableTarget("target_rise needs a support");
    const double c = t_.value + lowest;
    if (!(c > highest))
      throw UnreachableTarget("target_rise " + text(t_.value) +
                              " is unreachable: the supports alone span a rise of " +
                              text(highest - lowest) + " (the target must be larger)");
    numerators_.assign(n, std::numeric_limits<double>::quiet_NaN());
    for (std::size_t i = 0; i < n; ++i)
      if (counted(t_, i) && !fixed_[i]) numerators_[i] = c - zh_[i];
  }
  const Vec& zh_;
  const VertexData<bool>& fixed_;
  const HeightTarget& t_;
  Vec numerators_;  ///< c - z_h,i on the candidates, NaN elsewhere (rise only)
};

/// max_i |v_i| (NaNs ignored, as std::max(m, NaN) = m). Four running maxima, so the passes
/// are not one chain of dependent maxsd (max is exact: any grouping gives the same value).
double max_abs(const double* v, std::size_t n) {
  double m[4] = {0, 0, 0, 0};
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4)
    for (int k = 0; k < 4; ++k)
      m[k] = std::max(m[k], std::fabs(v[i + k]));
  for (; i < n; ++i)
    m[0] = std::max(m[0], std::fabs(v[i]));
  return std::max(std::max(m[0], m[1]), std::max(m[2], m[3]));
}
double max_abs(const Vec& v) {
  return max_abs(v.data(), v.size());
}

/// max_i |a_i - b_i| and max_i |a_i| in one pass (the load change of a step and its scale).
std::pair<double, double> change_and_scale(const Vec& a, const Vec& b) {
  double c[4] = {0, 0, 0, 0}, s[4] = {0, 0, 0, 0};
  const std::size_t n = a.size();
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4)
    for (int k = 0; k < 4; ++k) {
      c[k] = std::max(c[k], std::fabs(a[i + k] - b[i + k]));
      s[k] = std::max(s[k], std::fabs(a[i + k]));
    }
  for (; i < n; ++i) {
    c[0] = std::max(c[0], std::fabs(a[i] - b[i]));
    s[0] = std::max(s[0], std::fabs(a[i]));
  }
  return {std::max(std::max(c[0], c[1]), std::max(c[2], c[3])),
          std::max(std::max(s[0], s[1]), std::max(s[2], s[3]))};
}

/// Anderson mixing (type II) over the last `depth` steps. The differences are kept in two
/// n x depth matrices used as rings (the newest column overwrites the oldest), and the least
/// squares min |f - dF gamma| is one column-pivoting QR into storage kept between steps, so a
/// step allocates only its result.
class Anderson {
 public:
  explicit Anderson(int depth) : depth_(depth) {}
  /// Next iterate from x_k and g_k = G(x_k).
  Vec next(const Vec& x, const Vec& g) {
    if (depth_ <= 0) return g;
    const Eigen::Index n = Eigen::Index(x.size());
    const Eigen::Map<const Eigen::VectorXd> xv(x.data(), n), gv(g.data(), n);
    if (count_ < 0) {
      dF_.resize(n, depth_), dG_.resize(n, depth_);
      f_ = gv - xv, g_ = gv;
      count_ = 0;
      return g;
    }
    // column `slot` <- the newest differences (f - f_prev, g - g_prev); f_, g_ <- f, g
    const Eigen::Index slot = next_;
    next_ = (next_ + 1) % depth_;
    count_ = std::min<Eigen::Index>(count_ + 1, depth_);
    for (Eigen::Index i = 0; i < n; ++i) {
      const double f = gv[i] - xv[i];
      dF_(i, slot) = f - f_[i], dG_(i, slot) = gv[i] - g_[i];
      f_[i] = f, g_[i] = gv[i];
    }
    qr_.compute(dF_.leftCols(count_));
    const Eigen::VectorXd gamma = qr_.solve(f_);
    if (!gamma.allFinite()) return g;
    Vec y(g);
    Eigen::Map<Eigen::VectorXd>(y.data(), n).noalias() -= dG_.leftCols(count_) * gamma;
    return y;
  }

 private:
  int depth_;
  Eigen::Index count_ = -1, next_ = 0;  // count_ < 0: no step yet
  Eigen::VectorXd f_, g_;
  Eigen::MatrixXd dF_, dG_;
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr_;
};

}  // namespace

LoadFixedPointResult solve_load_fixed_point(
    const std::function<Vec(const Vec&, const Vec&, double)>& solve,
    const std::function<Vec(const Vec&)>& loads, const Vec& z_fixed, const VertexData<bool>& fixed,
    bool constant_loads, const HeightTarget& target, const LoadFixedPointOptions& o) {
  const std::size_t n = z_fixed.size();
  Vec zfix(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    if (fixed[i]) zfix[i] = z_fixed[i];
  const bool targeted = target.kind != HeightTarget::Kind::none;
  const Vec zero(n, 0.0);
  int solves = 0;
  const auto counted_solve = [&](const Vec& F, const Vec& zf, double accuracy) {
    ++solves;
    return solve(F, zf, accuracy);
  };
  // z_h: the heights the supports alone give (0 without a solve when they are all at 0)
  const bool flat = max_abs(zfix) == 0;
  const Vec zh = !targeted ? Vec{} : flat ? zero : counted_solve(zero, zfix, 0.0);
  // G(z) for loads F: the heights, with mu chosen for the target (accuracy: see solve); u and
  // the active vertex are kept for Newton's G'
  double mu = 1;
  Vec u;
  int active = -1;
  TargetMu target_mu(zh, fixed, target);
  auto heights = [&](const Vec& F, double accuracy) {
    if (!targeted) return counted_solve(F, zfix, accuracy);
    u = counted_solve(F, zero, accuracy);
    mu = target_mu(u, active);
    Vec z(n);
    for (std::size_t i = 0; i < n; ++i)
      z[i] = zh[i] + mu * u[i];
    return z;
  };
  LoadFixedPointResult out;
  Vec x = zfix, F = loads(x);
  if (constant_loads) {
    out.z = heights(F, 0.0);
    out.F = std::move(F);
    out.lambda = 1 / mu;
    out.solves = solves;
    return out;
  }
  // Newton's step from x, with g = G(x) the last heights (header):
  // (I - G'(x)) dx = g - x on the free vertices, G'(x) v = mu w + dmu u, w = L^-1 J v
  const auto newton_step = [&](const Vec& xk, const Vec& g, double forcing) {
    const Vec ux = u;
    const double mux = mu;
    const int a = active;
    Eigen::VectorXd r(n);
    for (std::size_t i = 0; i < n; ++i)
      r[Eigen::Index(i)] = fixed[i] ? 0.0 : g[i] - xk[i];
    const auto J = o.loads_jacobian(xk);
    const auto apply = [&](const Eigen::VectorXd& v) {
      const Vec w = counted_solve(J(Vec(v.data(), v.data() + n)), zero, 0.0);
      const double dmu = targeted ? -mux * w[a] / ux[a] : 0.0;
      Eigen::VectorXd Av(n);
      for (std::size_t i = 0; i < n; ++i) {
        const double dG = targeted ? mux * w[i] + dmu * ux[i] : w[i];
        Av[Eigen::Index(i)] = fixed[i] ? 0.0 : v[Eigen::Index(i)] - dG;
      }
      return Av;
    };
    const GmresResult dx = gmres(apply, r, forcing, o.newton_gmres_max);
    Vec next = xk;
    for (std::size_t i = 0; i < n; ++i)
      if (!fixed[i]) next[i] += dx.x[Eigen::Index(i)];
    return next;
  };
  Anderson mixer(o.anderson_depth);
  const double bound = 1e6 * std::max(o.span, 1.0) + 1e6 * max_abs(zfix);
  bool diverged = false, newton = false, newton_started = false;
  int newton_steps = 0, newton_growth = 0;
  double previous_change = 0;
  std::vector<double> changes;            // max |dF| of every step
  double forcing = o.newton_forcing_max;  // GMRES's relative tolerance of the Newton step
  // relative height accuracy of this step's solve: forcing x the last relative load change;
  // below 1e-9 (the height solver's own default) the solve is simply exact; Newton's exact
  double last_change = 0.1;
  const auto accuracy = [&] {
    const double a = o.forcing * last_change;
    return a > 1e-9 && !newton ? a : 0.0;
  };
  for (int it = 1; it <= o.max_iterations; ++it) {
    const double step_accuracy = accuracy();
    Vec g = heights(F, step_accuracy);
    if (const double size = max_abs(g); !std::isfinite(size) || size > bound) {
      diverged = true;
      break;
    }
    Vec Fg = loads(g);
    auto [change, scale] = change_and_scale(Fg, F);  // max |F(g) - F|, max |F(g)|
    if (change <= o.tolerance * scale && step_accuracy > 0) {
      // converged on an inexact solve: the answer is the exact one, checked again
      g = heights(F, 0.0);
      Fg = loads(g);
      std::tie(change, scale) = change_and_scale(Fg, F);
    }
    last_change = change / std::max(scale, std::numeric_limits<double>::min());
    if (change <= o.tolerance * scale) {
      // g is in exact equilibrium with F, which is F(g) to the tolerance: no further solve
      out.z = g;
      out.F = std::move(F);
      out.lambda = 1 / mu;
      out.iterations = it;
      out.newton_steps = newton_steps;
      out.solves = solves;
      return out;
    }
    // Newton where Anderson contracts slowly; a Newton iteration whose load change grows
    // twice in a row has no fixed point near (the too-weak diagnosis below)
    if (newton) newton_growth = change > previous_change ? newton_growth + 1 : 0;
    if (newton_growth >= 2) break;
    // the switch looks at Anderson's contraction over its last three steps (one step
    // oscillates: 0.05-0.55 on graphs/dome.json), from step 5 on (the step from 1 to 2 is a
    // plain one): change_k > ratio^3 change_k-3
    changes.push_back(change);
    const std::size_t k = changes.size();
    if (!newton && o.loads_jacobian && k >= 5 &&
        change > std::pow(o.newton_switch_ratio, 3) * changes[k - 4])
      newton = true;
    if (newton) {
      // Eisenstat & Walker's forcing (choice 2): eta = 0.9 (|dF_k| / |dF_k-1|)^2, kept from
      // falling faster than 0.9 eta_k-1^2 where that is above 0.1, at most newton_forcing_max;
      // no tighter than newton_gmres_tolerance, nor than what the stop needs (0.5 tol / change)
      double eta = 0.9 * (change / previous_change) * (change / previous_change);
      if (0.9 * forcing * forcing > 0.1) eta = std::max(eta, 0.9 * forcing * forcing);
      eta = std::min(o.newton_forcing_max, eta);
      eta = std::max({eta, o.newton_gmres_tolerance, 0.5 * o.tolerance / last_change});
      forcing = eta;
    }
    previous_change = change;
    if (newton && !newton_started) {
      // Anderson mixed loads; Newton's step needs heights x whose loads are F: x = g, with
      // its loads Fg at hand (a plain step, then Newton from the next iteration on)
      newton_started = true;
      x = std::move(g);
      F = std::move(Fg);
      continue;
    }
    if (newton) {
      x = newton_step(x, g, forcing), ++newton_steps;
      const double size = max_abs(x);
      if (!std::isfinite(size) || size > bound) {
        diverged = true;
        break;
      }
      for (std::size_t i = 0; i < n; ++i)
        if (fixed[i]) x[i] = zfix[i];
      F = loads(x);
    } else {
      // Anderson on the loads: F_k+1 mixes the last loads F(g_j) (header)
      F = mixer.next(F, Fg);
      if (!std::isfinite(max_abs(F))) {
        diverged = true;
        break;
      }
    }
  }
  if (!targeted && o.span > 0) {
    // no fixed point at lambda = 1? The factor each rise needs, over rises span/8 .. 8 span
    double least = std::numeric_limits<double>::infinity(), quarter = 0;
    for (double ratio : {0.125, 0.25, 0.5, 1.0, 2.0, 4.0, 8.0}) {
      HeightTarget t = target;
      t.kind = HeightTarget::Kind::rise;
      t.value = ratio * o.span;
      LoadFixedPointOptions q = o;
      q.span = 0;
      try {
        const double lambda =
            solve_load_fixed_point(solve, loads, z_fixed, fixed, false, t, q).lambda;
        least = std::min(least, lambda);
        if (ratio == 0.25) quarter = lambda;
      } catch (const GeometryError&) {
      }
    }
    if (least > 1 && std::isfinite(least))
      throw GeometryError(
          "the force diagram is too weak for this self-weight: no heights carry it (they grow "
          "without bound). Scale the force densities (the force diagram, or Phi) by more than " +
          text(least) + (quarter > 0 ? " (a rise of span/4 needs " + text(quarter) + ")" : "") +
          ", or prescribe the rise with target_rise");
  }
  throw GeometryError(
      diverged ? "self-weight iteration diverged (heights beyond " + text(bound) + ")"
      : newton_growth >= 2
          ? "self-weight iteration did not converge: Newton's steps moved away from a fixed "
            "point (the load change grew twice in a row after " +
                std::to_string(newton_steps) + " Newton steps)"
          : "self-weight iteration did not converge in " + std::to_string(o.max_iterations) +
                " iterations");
}

}  // namespace vaultgraph::geometry
