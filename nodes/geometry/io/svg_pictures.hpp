// The three SVG pictures, one per kind of value, each with a caption and scale bars in m / kN
// (docs/formats.md):
//  - a thrust network in an axonometric view of its 3D vertices (orthographic, turned by an
//    azimuth about z and tilted by an elevation), edges coloured and widened by the axial force
//    N_e = r_e |e| (kN, |e| the 3D length), supports, and the 3D support reactions R_s as arrows
//    that end at their support (every support with R_s != 0, corners too);
//  - a triangulation in plan: its edges and supported / free / hidden vertices;
//  - a power diagram with force densities: the primal plan (width ~ r_e) beside the force
//    diagram (the power diagram turned +90 degrees, as RhinoVAULT shows it, so each dual edge is
//    parallel to its primal edge and |dual edge| = r_e |e| the horizontal force, kN) at its own
//    scale, and the histogram of the summary's bins (the edges the summary counts).
// Tension (is_tension, docs/conventions.md) is drawn dashed orange. Every element lies inside
// the viewBox: segments are clipped to their panel (svg_canvas.hpp).
#pragma once

#include <ostream>

#include "geometry/equilibrium/height_solve.hpp"
#include "geometry/equilibrium/hodge_star.hpp"
#include "geometry/equilibrium/power_diagram.hpp"

namespace vaultgraph::geometry {

struct SvgOptions {
  double width_px = 800;         ///< picture width; the height follows the drawing's aspect
  double max_edge_width_px = 4;  ///< width of the edge with the largest force
  double azimuth_deg = 30;       ///< network view: plan turned by this about z ...
  double elevation_deg = 30;     ///< ... and seen from this angle above the horizon
};

void write_network_svg(std::ostream& os, const ThrustNetwork& net, const SvgOptions& o = {});
void write_triangulation_svg(std::ostream& os, const Triangulation& t, const SvgOptions& o = {});
/// `summary` is the one reported with `r` (e.g. summarize_interior): its histogram is drawn.
void write_force_diagram_svg(std::ostream& os, const PowerDiagram& d, const EdgeData<double>& r,
                             const ForceDensitySummary& summary, const SvgOptions& o = {});

}  // namespace vaultgraph::geometry
