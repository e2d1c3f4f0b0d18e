// COMPAS mesh JSON, the format of COMPAS and RhinoVAULT: reading a form or thrust diagram
// (from a RhinoVAULT session file or a bare COMPAS mesh) into a PolygonNetwork, and writing a
// thrust network back so that it opens in COMPAS / RhinoVAULT.
//
// Read: vertices x, y, z, is_support, t, px, py, pz (defaults from default_vertex_attributes);
// faces as vertex lists, loaded unless facedata says _is_loaded false; edges from the faces
// and edgedata "(u, v)", kept when _is_edge, with force density q.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "geometry/equilibrium/polygon_network.hpp"

namespace vaultgraph::nodes {

/// Which diagram of a RhinoVAULT session to read.
enum class CompasDiagram { Automatic, Thrust, Form };

/// The network in `doc`: a RhinoVAULT session (scene items: the ThrustDiagram, else the
/// FormDiagram, or the one asked for) or a COMPAS mesh ({"dtype": ..., "data": {...}} or the
/// data object itself). `source` is set to what was read, e.g. "ThrustDiagram".
/// Throws std::runtime_error naming the missing or malformed part.
geometry::PolygonNetwork readCompasNetwork(const nlohmann::json& doc, CompasDiagram which,
                                           std::string& source);

/// COMPAS mesh JSON of a solved network: vertex x, y, z, is_support, px/py/pz (loads as
/// COMPAS point loads, + up), t; faces; edgedata q, _f (axial force), _is_edge. Written
/// straight to `out` (no document in memory: at 10^6 vertices it would take gigabytes).
void writeCompasMeshJson(std::ostream& out, const geometry::ThrustNetwork& net,
                         const std::vector<std::vector<int>>& polygons);

}  // namespace vaultgraph::nodes
