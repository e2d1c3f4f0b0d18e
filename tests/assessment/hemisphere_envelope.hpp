// Test fixture: the Envelope node's own dome family as a hemisphere of radius 1 (rise 1,
// springing z = 0) and normal thickness t, for the minimum-thickness tests.
#pragma once

#include <memory>

#include "geometry/assessment/parametric_envelopes.hpp"

namespace fixtures {

inline std::shared_ptr<const vaultgraph::geometry::Envelope> unit_hemisphere(double t) {
  vaultgraph::geometry::DomeParams d;
  d.radius = 1;
  d.rise = 1;
  d.thickness = t;
  return vaultgraph::geometry::make_dome_envelope(d);
}

}  // namespace fixtures
