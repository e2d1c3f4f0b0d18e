// The cross-section every parametric envelope is made of: a circular arc of the middle surface
// (semicircular, pointed or segmental), with the intrados and extrados concentric arcs of radius
// rho -+ s t / 2 (docs/assessment.md, Eqs. A1-A4). A dome is this profile turned about a
// vertical axis, a barrel this profile swept along a horizontal one.
#pragma once

#include "geometry/assessment/envelope.hpp"

namespace vaultgraph::geometry {

/// z(u) = z_c + sqrt(rho^2 - (|u| + x_c)^2) for the signed horizontal distance u from the crown
/// line (or the dome's axis). x_c > 0 shifts each half's centre past the crown (pointed arch);
/// z_c < springing lowers the centre (segmental arch, shallow cap).
class ArchProfile {
 public:
  /// An arch of half-span a > 0 and rise f > 0 springing at z_s, thickness t (normal to the
  /// middle arc): f = a semicircular, f > a pointed (two arcs of radius (a^2 + f^2) / (2a)
  /// centred on the springing line), f < a segmental (one arc of radius (a^2 + f^2) / (2f)).
  static ArchProfile from_span_and_rise(double half_span, double rise, double springing,
                                        double thickness);
  /// A spherical cap (or circular segment) of radius R and rise f <= R: half-span
  /// sqrt(f (2R - f)), centre at z_s + f - R.
  static ArchProfile from_radius_and_rise(double radius, double rise, double springing,
                                          double thickness);

  double radius() const { return rho_; }
  double half_span() const { return half_span_; }  ///< |u| where the middle meets z_s
  double extrados_half_span(double s) const;       ///< |u| where the extrados meets z_s
  bool on_middle(double u) const { return u > -half_span_ && u < half_span_; }
  double middle(double u) const;  ///< z_m(u), z_s outside the half-span
  double slope(double u) const;   ///< dz_m/du, 0 outside the half-span and at a pointed crown
  EnvelopeBounds bounds(double u, double s) const;

 private:
  ArchProfile(double rho, double centre_offset, double centre_height, double springing,
              double thickness, double half_span);
  double rho_, xc_, zc_, zs_, t_, half_span_;
};

}  // namespace vaultgraph::geometry
