// The envelope's self-weight distributed to the vertices of a plan triangulation by exact
// tributary integration (docs/assessment.md, Eq. A7), instead of lumping the weight per plan
// area at the vertex (Eq. A5 times a third of the one-ring area), which under-counts it
// where the middle surface steepens (a hemisphere's rim: sqrt(1 + |grad z_m|^2) -> infinity).
#pragma once

#include <vector>

#include "geometry/assessment/envelope.hpp"

namespace vaultgraph::geometry {

/// (A7) f_i = density * sum over the faces around i of the integral over the face of
/// t(p) dS(p) phi_i(p), phi_i the linear hat function of vertex i and dS the area element of
/// the middle surface. Each face is cut into subdivisions^2 similar triangles; each one's
/// middle-surface area is that of the flat triangle through its three corners lifted onto
/// z_m (exact in the limit, finite where |grad z_m| is not: a vertical tangent at the rim),
/// times t and phi_i at its centroid. Every vertex gets its share, supports included.
VertexData<double> tributary_self_weight(const VertexData<Point2>& points,
                                         const std::vector<Face>& faces, const Envelope& envelope,
                                         double density, int subdivisions);

}  // namespace vaultgraph::geometry
