// The error of a target rise / target height that no scale of the force densities reaches
// (load_fixed_point.cpp): its own type so that a host can locate it at the target it was given.
#pragma once

#include "geometry/core/types.hpp"

namespace vaultgraph::geometry {

/// No compression-only factor lambda on all force densities meets the target (below the
/// supports' own rise or height, at a support, or no loaded free vertex).
class UnreachableTarget : public GeometryError {
 public:
  using GeometryError::GeometryError;
};

}  // namespace vaultgraph::geometry
