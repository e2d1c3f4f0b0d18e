// The circular arch profile of the parametric envelopes and its thickness-scale derivatives.
#include "geometry/assessment/arch_profile.hpp"

#include <cmath>
#include <sstream>

namespace vaultgraph::geometry {

namespace {

void require_positive(double value, const char* what) {
  if (!(value > 0) || !std::isfinite(value)) {
    std::ostringstream m;
    m << "envelope: " << what << " must be a positive number, got " << value;
    throw GeometryError(m.str());
  }
}

/// One concentric arc of radius a(s) = rho + sign * s t / 2 (sign +1 extrados, -1 intrados):
/// z = z_c + sqrt(a^2 - d^2) (Eq. A2), dz/ds = a a' / sqrt(a^2 - d^2) with a' = sign t / 2
/// (Eq. A3), d2z/ds2 = -a'^2 d^2 / (a^2 - d^2)^(3/2) (Eq. A4). Below the springing (or where the
/// arc does not reach over d) the surface is the springing plane: z = z_s, derivatives 0.
void offset_arc(double rho, double sign, double t, double s, double d, double zc, double zs,
                double& z, double& dz, double& d2z) {
  const double a = rho + sign * s * t / 2, da = sign * t / 2;
  const double q = a * a - d * d;
  z = zs, dz = 0, d2z = 0;
  if (!(a > 0) || !(q > 0)) return;
  const double root = std::sqrt(q);
  if (zc + root <= zs) return;
  z = zc + root;
  dz = a * da / root;
  d2z = -da * da * d * d / (q * root);
}

}  // namespace

ArchProfile::ArchProfile(double rho, double centre_offset, double centre_height, double springing,
                         double thickness, double half_span)
    : rho_(rho),
      xc_(centre_offset),
      zc_(centre_height),
      zs_(springing),
      t_(thickness),
      half_span_(half_span) {
  require_positive(thickness, "thickness");
  if (!(thickness / 2 < rho)) {
    std::ostringstream m;
    m << "envelope: thickness " << thickness << " is not below twice the arc radius " << rho
      << " (the intrados would not exist)";
    throw GeometryError(m.str());
  }
}

ArchProfile ArchProfile::from_span_and_rise(double a, double f, double zs, double t) {
  require_positive(a, "half span");
  require_positive(f, "rise");
  if (f >= a) {  // semicircular (f = a) or pointed: centres on the springing line
    const double rho = (a * a + f * f) / (2 * a);
    return ArchProfile(rho, rho - a, zs, zs, t, a);
  }
  const double rho = (a * a + f * f) / (2 * f);  // segmental: one arc, centre below z_s
  return ArchProfile(rho, 0, zs + f - rho, zs, t, a);
}

ArchProfile ArchProfile::from_radius_and_rise(double radius, double f, double zs, double t) {
  require_positive(radius, "radius");
  require_positive(f, "rise");
  if (f > radius) {
    std::ostringstream m;
    m << "envelope: rise " << f << " exceeds the radius " << radius
      << " (a spherical cap is at most a hemisphere)";
    throw GeometryError(m.str());
  }
  return ArchProfile(radius, 0, zs + f - radius, zs, t, std::sqrt(f * (2 * radius - f)));
}

double ArchProfile::extrados_half_span(double s) const {
  const double a = rho_ + s * t_ / 2, h = zs_ - zc_;  // the extrados meets z_s at d^2 = a^2 - h^2
  return std::sqrt(std::max(0.0, a * a - h * h)) - xc_;
}

double ArchProfile::middle(double u) const {
  if (!on_middle(u)) return zs_;
  const double d = std::abs(u) + xc_;
  return std::max(zs_, zc_ + std::sqrt(std::max(0.0, rho_ * rho_ - d * d)));  // Eq. A1
}

double ArchProfile::slope(double u) const {
  if (!on_middle(u) || u == 0) return 0;
  const double d = std::abs(u) + xc_;
  const double dz_dd = -d / std::sqrt(rho_ * rho_ - d * d);
  return u > 0 ? dz_dd : -dz_dd;
}

EnvelopeBounds ArchProfile::bounds(double u, double s) const {
  const double d = std::abs(u) + xc_;
  EnvelopeBounds b;
  offset_arc(rho_, -1, t_, s, d, zc_, zs_, b.lo, b.dlo_ds, b.d2lo_ds2);
  offset_arc(rho_, +1, t_, s, d, zc_, zs_, b.hi, b.dhi_ds, b.d2hi_ds2);
  return b;
}

}  // namespace vaultgraph::geometry
