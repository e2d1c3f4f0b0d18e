// How nodes take loads from a Loads node (see loads_params.hpp).
#include "loads_params.hpp"

#include <stdexcept>

#include "loads_value.hpp"

namespace vaultgraph::nodes {

namespace g = geometry;
using nlohmann::json;

json loadsNodeParamsFor(const json& v) {
  if (v.is_number() || v.is_array() || v.is_string())
    return {{"mode", "per_vertex"}, {"per_vertex", v}};
  if (v.is_object() && v.contains("per_power_cell_area"))
    return {{"mode", "per_power_cell_area"}, {"per_power_cell_area", v["per_power_cell_area"]}};
  if (v.is_object() && v.contains("pressure"))
    return {{"thickness", 0}, {"plan_pressure", v["pressure"]}};
  if (v.is_object() && v.contains("self_weight") && v["self_weight"].is_object()) {
    const json& s = v["self_weight"];
    json p = {{"thickness", s.contains("thickness") ? s["thickness"] : json("network")},
              {"density", s.value("density", json(kDefaultDensity))}};
    if (v.value("tributary", "one_ring") == "compas" || !s.contains("thickness"))
      p["tributary"] = "compas";
    return p;
  }
  return {{"thickness", kDefaultThickness}, {"density", kDefaultDensity}};
}

std::function<std::string(const json&)> removedLoadsParam(std::string without) {
  return [without](const json& v) {
    return "was removed: loads come from a Loads node linked to the `loads` input. Write "
           "instead a node \"ld\": {\"type\": \"Loads\", \"params\": " +
           loadsNodeParamsFor(v).dump() +
           "} and, in this node, \"inputs\": {\"loads\": \"ld.loads\"} (without a loads input "
           "it takes " +
           without + ")";
  };
}

g::VertexData<double> fixedLoadsOn(const g::LoadModel& model, const g::PowerDiagram& d,
                                   const std::string& what) {
  const g::Triangulation& t = d.triangulation;
  g::LoadMesh m;
  m.points = &t.points;
  m.faces = &d.topology.faces;
  m.cell_areas = &d.cell_areas;
  m.fixed = &t.supported;
  try {
    const g::ResolvedLoads r = g::resolve_loads(model, m);
    return g::evaluate_loads(r, m, g::VertexData<double>(t.points.size(), 0.0));
  } catch (const g::GeometryError& e) {
    throw std::runtime_error(what + ": " + e.what());
  }
}

}  // namespace vaultgraph::nodes
