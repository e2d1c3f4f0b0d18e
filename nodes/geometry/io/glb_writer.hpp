// A thrust network (or any triangle mesh with edges) as binary glTF 2.0 (.glb): one node
// whose mesh has a triangle primitive (the surface) and a line primitive (the edges) over
// one float32 POSITION accessor. Positions are stored relative to the centre of the bounding
// box, which is written in double as the mesh node's translation (and in its extras as
// "vaultgraph_offset"): a vault of span s placed 1e4 m from the origin keeps float32's
// relative precision of its span (s * 6e-8), not of 1e4 m (6e-4 m). Every float is checked
// against its double; the largest error is returned and written as
// "vaultgraph_max_position_error". glTF is y-up: a parent node carries the z-up -> y-up
// rotation, so viewers show the vault upright; node 1's values stay (x, y, z) as computed.
#pragma once

#include <ostream>

#include "geometry/core/types.hpp"

namespace vaultgraph::geometry {

/// Writes the .glb; returns the largest |float32 + offset - double| over all coordinates.
double write_glb(std::ostream& os, const VertexData<Point3>& vertices,
                 const std::vector<Face>& faces, const EdgeData<Edge>& edges);

}  // namespace vaultgraph::geometry
