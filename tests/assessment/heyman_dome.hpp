// An independent truth for the thrust-in-envelope tests: Heyman's hemispherical dome, computed
// here by a method of its own (no NLP, no network). The dome is axisymmetric; a thrust surface
// z(r) carries, per radian of the meridians, the horizontal thrust H(r) and the vertical force
// V(r) = W(r) / (2 pi), W(r) the weight inside radius r. Vertical equilibrium of the cap
// inside r:  V(r) = -H(r) z'(r). Radial equilibrium of a ring element: dH/dr = N_theta, the
// hoop force (compression >= 0, Heyman's condition: the hoops may crack, the dome then acts
// as lunes with H constant, but carry no tension). With u = 1/H and tau(r) = int_0^r V:
//
//   dz/dtau = z'(r) / V(r) = -u(r),  u > 0 non-increasing  <=>  z is convex and decreasing
//                                                              as a function of tau
//
// So a thrust surface between intrados lo and extrados hi exists iff the greatest convex
// minorant of hi(tau) (its lower convex hull) stays above lo(tau). The base joint: the surface
// reaches z = 0 anywhere within the shell at the springing, R - t/2 <= r <= R + t/2 (the
// intrados is 0 there; the extrados meets 0 at R + t/2, where the hull ends). Weight: the
// shell's, along the middle sphere, W(r) = 2 pi gamma t R (R - sqrt(R^2 - r^2)) for r <= R,
// constant beyond (the weight model of Eq. A5; the column between the spheres is the
// alternative). t_min by bisection on t (feasibility is monotone in t: the band only widens).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace fixtures {

enum class DomeWeight { middle_surface, column };

/// The samples of the hemisphere of radius R and thickness t over 0 <= r <= R + t/2, and the
/// greatest convex minorant of the extrados in tau (the highest admissible thrust surface).
struct HeymanDomeSection {
  std::vector<double> r, tau, lo, hi, thrust;
};
inline HeymanDomeSection heyman_dome_section(double R, double t,
                                             DomeWeight weight = DomeWeight::middle_surface,
                                             int samples = 20000) {
  const double Re = R + t / 2, Ri = R - t / 2;
  const auto cap = [](double a, double r) { return std::sqrt(std::max(0.0, a * a - r * r)); };
  // V(r) per unit gamma (its scale does not matter: convexity in tau is scale-free)
  const auto vertical = [&](double r) {
    if (weight == DomeWeight::middle_surface) return t * R * (R - cap(R, std::min(r, R)));
    // column between the spheres: int_0^r (hi - lo) rho drho
    const double ri = std::min(r, Ri);
    return (std::pow(Re, 3) - std::pow(cap(Re, r), 3) - std::pow(Ri, 3) +
            std::pow(cap(Ri, ri), 3)) /
           3;
  };
  HeymanDomeSection d;
  d.r.resize(samples);
  d.tau.resize(samples);
  d.hi.resize(samples);
  d.lo.resize(samples);
  d.thrust.resize(samples);
  for (int k = 0; k < samples; ++k) {
    d.r[k] = Re * k / (samples - 1);
    d.hi[k] = cap(Re, d.r[k]);
    d.lo[k] = cap(Ri, d.r[k]);
    d.tau[k] = k == 0 ? 0
                      : d.tau[k - 1] +
                            0.5 * (vertical(d.r[k]) + vertical(d.r[k - 1])) * (d.r[k] - d.r[k - 1]);
  }
  // lower convex hull of (tau, hi) (monotone chain; tau is non-decreasing)
  std::vector<int> hull;
  for (int k = 0; k < samples; ++k) {
    while (hull.size() >= 2) {
      const int a = hull[hull.size() - 2], b = hull.back();
      const double turn =
          (d.tau[b] - d.tau[a]) * (d.hi[k] - d.hi[a]) - (d.hi[b] - d.hi[a]) * (d.tau[k] - d.tau[a]);
      if (turn > 0) break;
      hull.pop_back();
    }
    hull.push_back(k);
  }
  for (std::size_t h = 0; h + 1 < hull.size(); ++h) {
    const int a = hull[h], b = hull[h + 1];
    for (int k = a; k <= b; ++k) {
      const double f = d.tau[b] > d.tau[a] ? (d.tau[k] - d.tau[a]) / (d.tau[b] - d.tau[a]) : 0.0;
      d.thrust[k] = d.hi[a] + f * (d.hi[b] - d.hi[a]);
    }
  }
  return d;
}

/// Is there a compression-hoop thrust surface within the hemisphere of radius R (middle
/// surface) and thickness t? samples: plan samples over 0 <= r <= R + t/2.
inline bool heyman_dome_feasible(double R, double t, DomeWeight weight = DomeWeight::middle_surface,
                                 int samples = 20000) {
  const HeymanDomeSection d = heyman_dome_section(R, t, weight, samples);
  for (int k = 0; k < samples; ++k)
    if (d.thrust[k] < d.lo[k] - 1e-12 * R) return false;
  return true;
}

/// The highest thrust surface's height at radius r (linear between samples).
inline double heyman_thrust_height(const HeymanDomeSection& d, double r) {
  if (r >= d.r.back()) return 0;
  const double step = d.r[1] - d.r[0];
  const int k = static_cast<int>(r / step);
  const double f = r / step - k;
  return (1 - f) * d.thrust[k] + f * d.thrust[k + 1];
}

/// t_min / R of the hemisphere by bisection on heyman_dome_feasible.
inline double heyman_dome_min_thickness(DomeWeight weight = DomeWeight::middle_surface,
                                        int samples = 20000) {
  double lo = 1e-3, hi = 0.3;  // infeasible, feasible
  while (hi - lo > 1e-6) {
    const double mid = 0.5 * (lo + hi);
    (heyman_dome_feasible(1.0, mid, weight, samples) ? hi : lo) = mid;
  }
  return hi;
}

/// The membrane solution's hoop force sign: on the middle sphere itself (the thrust surface of
/// the membrane theory), u(r) = -z'(r) / V(r); the hoops are in compression (u decreasing)
/// above the colatitude where u turns, cos phi = (sqrt 5 - 1) / 2 (51.8 degrees). Returns the
/// first r / R (sampled) where u increases.
inline double membrane_hoop_tension_onset(int samples = 200000) {
  double previous = INFINITY;
  for (int k = 1; k < samples; ++k) {
    const double r = static_cast<double>(k) / samples, h = std::sqrt(1 - r * r);
    const double u = (r / h) / (1 - h);  // -z' = r / h, V = 1 - h (R = t = 1)
    if (u > previous) return r;
    previous = u;
  }
  return 1;
}

}  // namespace fixtures
