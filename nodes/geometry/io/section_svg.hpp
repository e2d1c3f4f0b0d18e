// Section cuts through an envelope and a thrust network: for the vertical plane through two
// plan points, the intrados and extrados curves, the network's crossing of the plane (the
// polyline through the points where its edges cross it, heights interpolated along the
// edges) and its supports, drawn to scale as SVG (docs/assessment.md, "Section cuts").
#pragma once

#include <string>
#include <vector>

#include "geometry/assessment/envelope.hpp"

namespace vaultgraph::geometry {

/// Where a network crosses the vertical plane through the plan points a and b: the crossing
/// points (3D, on the plane) ordered by their distance from a along a -> b, kept within the
/// segment; `supports` the crossings on edges between two supported vertices and the
/// supported vertices on the plane.
struct SectionCrossing {
  std::vector<Point3> thrust;
  std::vector<Point3> supports;
};
SectionCrossing section_crossing(const VertexData<Point3>& points, const std::vector<Edge>& edges,
                                 const VertexData<bool>& supported, const Point2& a,
                                 const Point2& b);

struct SectionSvgOptions {
  double width_px = 900;  ///< drawing width; the height follows (1 m across = 1 m up)
  int samples = 400;      ///< points along the cut where the envelope is sampled
  double s = 1.0;         ///< thickness scale of the envelope drawn
  std::string caption;    ///< first line of the caption (the units line follows)
  /// hinge points (e.g. the vertices touching the intrados / extrados), drawn as circles at
  /// their distance along the cut and height when within `hinge_band` of the cut in plan
  std::vector<Point3> intrados_hinges, extrados_hinges;
  double hinge_band = 0;
};

/// The section as SVG: masonry between intrados and extrados in grey (outlines dark grey),
/// the thrust polyline in red, supports as black triangles, hinges near the cut as circles
/// (blue: intrados, orange: extrados), axes in m along the cut (from a)
/// and up, everything clipped to the frame, a caption with the units.
std::string write_section_svg(const Envelope& envelope, const VertexData<Point3>& points,
                              const std::vector<Edge>& edges, const VertexData<bool>& supported,
                              const Point2& a, const Point2& b,
                              const SectionSvgOptions& options = {});

}  // namespace vaultgraph::geometry
