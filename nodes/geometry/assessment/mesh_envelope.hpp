// Envelopes from meshes (docs/assessment.md, "From meshes"): an intrados and an extrados mesh,
// or a middle-surface mesh and a thickness, each a height field over the plan, interpolated
// linearly on the triangle that contains the plan point (PlanLocator).
#pragma once

#include <memory>

#include "geometry/assessment/envelope.hpp"
#include "geometry/io/mesh_read.hpp"

namespace vaultgraph::geometry {

/// Intrados and extrados meshes. With the thickness scale s both move about their mean:
/// lo = m - s (hi0 - lo0) / 2, hi = m + s (hi0 - lo0) / 2. Where only the extrados lies above p
/// (the springing ring) lo = z_s and hi = z_s + s (hi0 - z_s). The springing height is
/// `springing`, or the lowest extrados vertex when it is NaN. The springing outline is the
/// intrados' boundary. Throws GeometryError when a mesh is not a height field over the plan
/// (a triangle's plan centroid inside another triangle) or the intrados lies above the
/// extrados at a vertex of either mesh.
std::shared_ptr<const Envelope> make_mesh_envelope(const MeshData& intrados,
                                                   const MeshData& extrados, double springing);

/// A middle-surface mesh and a thickness t normal to it: lo, hi = z_m -+ s (t/2) sqrt(1 +
/// |grad z_m|^2) (the vertical extent of the normal thickness; lo is at least z_s). The
/// springing outline is the middle mesh's boundary.
std::shared_ptr<const Envelope> make_middle_mesh_envelope(const MeshData& middle, double thickness,
                                                          double springing);

}  // namespace vaultgraph::geometry
