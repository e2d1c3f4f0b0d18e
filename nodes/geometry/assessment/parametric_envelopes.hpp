// The parametric envelope families (docs/assessment.md, "Families"): a spherical dome, a barrel
// vault along an axis, and the two vaults made of two barrels crossing at right angles over a
// rectangle: the cross (groin) vault and the pavilion (cloister) vault.
#pragma once

#include <memory>

#include "geometry/assessment/envelope.hpp"

namespace vaultgraph::geometry {

/// A spherical dome: middle sphere of radius R centred above `centre`, rise f (f = R:
/// hemisphere; f < R: shallow cap, opening angle acos(1 - f / R)), springing at z_s.
struct DomeParams {
  Point2 centre = Point2::Zero();
  double radius = 5, rise = 5, springing = 0, thickness = 0.5;
};

/// A barrel vault: an arch of span 2a and rise f (f = a semicircular, f > a pointed, f < a
/// segmental) swept along the plan direction at `axis_angle` (radians from +x) over `length`,
/// centred at `centre`.
struct BarrelParams {
  Point2 centre = Point2::Zero();
  double span = 10, rise = 5, length = 10, axis_angle = 0, springing = 0, thickness = 0.5;
};

/// Two barrels over the rectangle span_x by span_y centred at `centre` (rotated by `angle`):
/// one spans x (its axis along y), the other spans y; both have rise f.
struct CrossingParams {
  Point2 centre = Point2::Zero();
  double span_x = 10, span_y = 10, rise = 5, angle = 0, springing = 0, thickness = 0.5;
};

std::shared_ptr<const Envelope> make_dome_envelope(const DomeParams& params);
std::shared_ptr<const Envelope> make_barrel_envelope(const BarrelParams& params);
/// Cross (groin) vault: the HIGHER of the two barrels (the union of the two tunnels' spaces),
/// open arches on all four sides, the load carried to the corners along the groins.
std::shared_ptr<const Envelope> make_cross_vault_envelope(const CrossingParams& params);
/// Pavilion (cloister) vault: the LOWER of the two barrels, springing from all four sides.
std::shared_ptr<const Envelope> make_pavilion_vault_envelope(const CrossingParams& params);

/// The CCW boundary of the rectangle centre + x e1 + y e2, |x| <= hx, |y| <= hy, with points at
/// most `spacing` apart (corners included).
std::vector<Point2> rectangle_loop(const Point2& centre, const Point2& e1, const Point2& e2,
                                   double hx, double hy, double spacing);

}  // namespace vaultgraph::geometry
