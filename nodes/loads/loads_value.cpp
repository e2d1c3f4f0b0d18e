// The Loads value (see loads_value.hpp).
#include "loads_value.hpp"

#include "vaultgraph/engine/hash.hpp"

namespace vaultgraph::nodes {

namespace g = geometry;
using nlohmann::json;

namespace {
json fieldJson(const g::ScalarField& f) {
  if (f.function) return json{{"function", f.function_name}};
  if (!f.values.empty()) return f.values;
  if (!f.expression.empty()) return f.expression;
  return f.constant;
}
}  // namespace

g::LoadCase defaultLoadCase() {
  g::LoadCase c;
  c.thickness = g::ScalarField::of(kDefaultThickness);
  c.density = kDefaultDensity;
  return c;
}

json loadUnitsJson() {
  return {{"length", "m"},
          {"force", "kN"},
          {"thickness", "m"},
          {"density", "kN/m^3"},
          {"pressure", "kN/m^2"},
          {"point_load", "kN"},
          {"per_power_cell_area", "kN per unit force-diagram area"},
          // every member with numbers (docs/conventions.md, "Units in the JSON")
          {"cases.factor", "1"},
          {"cases.self_weight.thickness", "m"},
          {"cases.self_weight.density", "kN/m^3"},
          {"cases.plan_pressure", "kN/m^2"},
          {"cases.surface_pressure", "kN/m^2"},
          {"cases.fill.density", "kN/m^3"},
          {"cases.fill.level", "m"},
          {"cases.point_loads.at", "m"},
          {"cases.point_loads.force", "kN"},
          {"cases.per_power_cell_area", "kN per unit force-diagram area"},
          {"cases.per_vertex", "kN"}};
}

std::size_t LoadsValue::approxBytes() const {
  std::size_t n = sizeof(*this);
  for (const g::LoadCase& c : model.cases)
    n += sizeof(c) +
         8 * (c.thickness.values.size() + c.plan_pressure.values.size() +
              c.surface_pressure.values.size() + c.per_vertex.values.size()) +
         sizeof(g::PointLoad) * c.point_loads.size();
  return n;
}

std::optional<Hash64> LoadsValue::contentHash() const {
  Hasher h;
  h.add(kTypeName).add(toJson().dump());
  return h.digest();
}

json LoadsValue::toJson() const {
  json cases = json::array();
  for (const g::LoadCase& c : model.cases) {
    json j;
    j["factor"] = c.factor;
    if (!c.thickness.is_zero() && c.density != 0) {
      j["self_weight"] = {
          {"thickness", c.network_thickness ? json("network") : fieldJson(c.thickness)},
          {"density", c.density}};
      if (c.compas_tributary) j["self_weight"]["tributary"] = "compas";
    }
    if (!c.plan_pressure.is_zero()) j["plan_pressure"] = fieldJson(c.plan_pressure);
    if (!c.surface_pressure.is_zero()) j["surface_pressure"] = fieldJson(c.surface_pressure);
    if (c.fill_density != 0) j["fill"] = {{"density", c.fill_density}, {"level", c.fill_level}};
    if (!c.point_loads.empty()) {
      json points = json::array();
      for (const g::PointLoad& p : c.point_loads)
        points.push_back(p.vertex >= 0 ? json{{"vertex", p.vertex}, {"force", p.force}}
                                       : json{{"at", {p.at.x(), p.at.y()}}, {"force", p.force}});
      j["point_loads"] = points;
    }
    if (c.per_power_cell_area != 0) j["per_power_cell_area"] = c.per_power_cell_area;
    if (!c.per_vertex.is_zero()) j["per_vertex"] = fieldJson(c.per_vertex);
    cases.push_back(j);
  }
  return {{"cases", cases}, {"units", loadUnitsJson()}};
}

}  // namespace vaultgraph::nodes
