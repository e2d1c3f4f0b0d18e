// The masonry envelope of a vault: its intrados (lower) and extrados (upper) surfaces over the
// plan, as heights z(x, y) (z up, m), with a thickness scale s about the middle surface for the
// assessment (docs/assessment.md). Families: parametric (dome, barrel, cross / pavilion vault)
// and meshes; this header is the interface the thrust-within-envelope solver uses.
#pragma once

#include <string>
#include <vector>

#include "geometry/core/types.hpp"

namespace vaultgraph::geometry {

/// Heights (m) of the intrados (lo) and extrados (hi) at one plan point for a thickness scale
/// s (s = 1: the nominal envelope; s scales the thickness about the middle surface), with
/// their first and second derivatives in s (for Ipopt's exact derivatives).
struct EnvelopeBounds {
  double lo = 0, hi = 0;
  double dlo_ds = 0, dhi_ds = 0;
  double d2lo_ds2 = 0, d2hi_ds2 = 0;
};

/// Intrados and extrados of a vault over its plan (z up, SI units: m).
class Envelope {
 public:
  virtual ~Envelope() = default;
  virtual std::string kind() const = 0;                       ///< "dome", "barrel", ..., "meshes"
  virtual double middle(const Point2& p) const = 0;           ///< middle-surface height z_m(p)
  virtual Point2 middle_gradient(const Point2& p) const = 0;  ///< (dz_m/dx, dz_m/dy)
  virtual double thickness(
      const Point2& p) const = 0;  ///< nominal thickness, normal to the middle surface
  /// Where the intrados does not exist above p (near the springing of a dome, between the
  /// intrados' and the extrados' plan outlines) lo is the springing height.
  virtual EnvelopeBounds bounds(const Point2& p, double s) const = 0;
  virtual bool contains(const Point2& p) const = 0;  ///< p inside the plan (extrados outline)
  virtual double springing_height() const = 0;       ///< z of the springing plane
  /// The plan outline of the middle surface at the springing (the supports' line), as CCW
  /// loops of points, for PointSet's domain.
  virtual std::vector<std::vector<Point2>> springing_outline(double spacing) const = 0;
  /// Self-weight per unit PLAN area at scale s: density * s * thickness(p) * sqrt(1 + |grad z_m|^2)
  /// (linear in s; kN/m^2 for a density in kN/m^3).
  double weight_per_plan_area(const Point2& p, double s, double density) const;
};

}  // namespace vaultgraph::geometry
