// The family-independent part of Envelope: the self-weight per unit plan area.
#include "geometry/assessment/envelope.hpp"

#include <cmath>

namespace vaultgraph::geometry {

// A shell of thickness t normal to its middle surface z_m weighs density * t per unit of its
// own area; one unit of plan area carries sqrt(1 + |grad z_m|^2) units of surface area (the
// area element of a graph surface), hence w = density * s * t * sqrt(1 + |grad z_m|^2)
// (docs/assessment.md, Eq. A5).
double Envelope::weight_per_plan_area(const Point2& p, double s, double density) const {
  const Point2 g = middle_gradient(p);
  return density * s * thickness(p) * std::sqrt(1.0 + g.squaredNorm());
}

}  // namespace vaultgraph::geometry
