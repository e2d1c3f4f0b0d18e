// Loads: one load case with units — self-weight from a thickness and a density, plan and
// surface pressures, fill, point loads — times a factor, plus the cases linked to `add`
// (load combinations). Or the paper's loads: per power-cell area (mode per_power_cell_area) or
// per vertex (mode per_vertex).
// HeightSolve resolves the model on its network (nodes/geometry/loads/load_model.hpp).
#include <stdexcept>

#include "../builtin_nodes.hpp"
#include "../node_params.hpp"
#include "loads_value.hpp"

namespace vaultgraph::nodes {

namespace g = geometry;
using nlohmann::json;

namespace {

/// A number, a list (one per vertex) or an expression, as a field (checked by the param).
g::ScalarField fieldFrom(const json& v) {
  g::ScalarField f;
  if (v.is_number())
    f.constant = v.get<double>();
  else if (v.is_string())
    f.expression = v.get<std::string>();
  else
    f.values = v.get<std::vector<double>>();
  return f;
}

/// A field param: a number >= 0, a list of numbers >= 0, or an expression (checked >= 0 on
/// the network).
std::string checkNonNegativeField(const json& v) {
  if (v.is_number() && !(v.get<double>() >= 0)) return "must be >= 0 (loads point down)";
  if (v.is_array())
    for (std::size_t i = 0; i < v.size(); ++i)
      if (v[i].is_number() && !(v[i].get<double>() >= 0))
        return "element " + std::to_string(i) + " must be >= 0 (loads point down)";
  return checkNumberListOrExpression(v);
}

/// [{"at": [x, y] | "vertex": i, "force": P}, ...], P >= 0 (kN, down).
std::string checkPointLoads(const json& v) {
  const char* help =
      "must be a list of {\"at\": [x, y], \"force\": kN} or {\"vertex\": i, "
      "\"force\": kN}";
  if (!v.is_array()) return help;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const json& p = v[k];
    const std::string at = "element " + std::to_string(k) + ": ";
    if (!p.is_object()) return at + help;
    for (auto it = p.begin(); it != p.end(); ++it)
      if (it.key() != "at" && it.key() != "vertex" && it.key() != "force")
        return at + "unknown key '" + it.key() + "'";
    if (p.contains("at") == p.contains("vertex")) return at + "give exactly one of at, vertex";
    if (p.contains("at") && !(p["at"].is_array() && p["at"].size() == 2 && p["at"][0].is_number() &&
                              p["at"][1].is_number()))
      return at + "at must be [x, y]";
    if (p.contains("vertex") &&
        !(p["vertex"].is_number_integer() && p["vertex"].get<long long>() >= 0 &&
          p["vertex"].get<long long>() <= kMaxIndexParam))
      return at + "vertex must be an index >= 0";
    if (!p.contains("force") || !p["force"].is_number() || !(p["force"].get<double>() >= 0))
      return at + "force must be a number >= 0 (kN, downward)";
  }
  return "";
}

/// The thickness field: also the word "network" (the imported network's own t, with
/// tributary compas).
std::string checkThickness(const json& v) {
  return v == "network" ? "" : checkNonNegativeField(v);
}

void compute(ComputeContext& ctx) {
  auto value = std::make_shared<LoadsValue>();
  g::LoadCase c;
  c.factor = ctx.number("factor");
  const std::string mode = ctx.string("mode");
  if (mode == "per_power_cell_area") {
    c.per_power_cell_area = ctx.number("per_power_cell_area");
  } else if (mode == "per_vertex") {
    c.per_vertex = fieldFrom(ctx.param("per_vertex"));
  } else {
    c.compas_tributary = ctx.string("tributary") == "compas";
    c.network_thickness = ctx.param("thickness") == "network";
    if (c.network_thickness && !c.compas_tributary)
      throw ParamError("thickness",
                       "thickness \"network\" (the imported network's own t) needs tributary "
                       "\"compas\"");
    c.thickness = c.network_thickness ? g::ScalarField::of(1.0) : fieldFrom(ctx.param("thickness"));
    c.density = ctx.number("density");
    c.plan_pressure = fieldFrom(ctx.param("plan_pressure"));
    c.surface_pressure = fieldFrom(ctx.param("surface_pressure"));
    c.fill_density = ctx.number("fill_density");
    c.fill_level = ctx.number("fill_level");
    for (const json& p : ctx.param("point_loads")) {
      g::PointLoad P;
      if (p.contains("vertex"))
        P.vertex = p["vertex"].get<int>();
      else
        P.at = g::Point2(p["at"][0].get<double>(), p["at"][1].get<double>());
      P.force = p["force"].get<double>();
      c.point_loads.push_back(P);
    }
    const bool selfWeightOnly = c.plan_pressure.is_zero() && c.surface_pressure.is_zero() &&
                                c.fill_density == 0 && c.point_loads.empty();
    if (c.compas_tributary && (!selfWeightOnly || c.thickness.is_zero() || c.density == 0 ||
                               !c.thickness.expression.empty() || !c.thickness.values.empty()))
      throw ParamError("tributary",
                       "tributary \"compas\" (RhinoVAULT's areas) takes self-weight only, of a "
                       "thickness number or \"network\": put pressures, fill and point loads "
                       "in a Loads node linked to `add`");
  }
  value->model.cases.push_back(c);
  if (ctx.hasInput("add"))
    for (const g::LoadCase& other : ctx.input<LoadsValue>("add").model.cases)
      value->model.cases.push_back(other);
  ctx.setOutput("loads", value);
}

}  // namespace

NodeType loadsNode() {
  NodeType t;
  t.name = "Loads";
  t.version = 1;
  t.summary = "Vertical loads with units: self-weight, pressures, fill, point loads, × factor.";
  t.doc =
      "One load case for HeightSolve, in kN, m, kN/m³ and kN/m² (docs/conventions.md). Mode "
      "`physical` (the default) sums, at every vertex i: self-weight ρ·t_i·A3_i (`thickness` t "
      "in m — a number, an expression in x, y or one value per vertex — times `density` ρ in "
      "kN/m³, A3_i a third of the 3D area of the faces around i, recomputed as the heights "
      "change), `surface_pressure` q_i·A3_i and `plan_pressure` q_i·A_i (kN/m², A_i a third of "
      "the planar area of the faces around i), `fill_density` ρ_f·max(0, `fill_level` − z_i)·A_i "
      "(the fill above the intrados up to a level, kN/m³ and m) and `point_loads` (kN, at a "
      "vertex or at (x, y), split over the face containing it by barycentric weights). The "
      "default is the self-weight of 0.1 m of masonry at 20 kN/m³ (2 kN/m² of surface).\n\n"
      "Mode `per_power_cell_area` is the paper's load: F_i = c·A_i with A_i the power-cell area "
      "(measured in the force diagram, so the load scales with Φ; CIMC's 2F = A·H and the "
      "paper's figures use it). It needs a power diagram (not an imported network).\n\n"
      "Mode `per_vertex`: F_i = `per_vertex` (kN) — a number at every free vertex (supports "
      "carry nothing), or a list (one per vertex) or an expression in x, y at every vertex: the "
      "paper's per-vertex loads (Fig. 5, Fig. 9), not a physical load.\n\n"
      "`tributary` `compas` shares the self-weight by RhinoVAULT's tributary areas (for each "
      "vertex u, a quarter of |(p_v − p_u) × (c_f − p_u)| per edge (u, v) and loaded face f "
      "beside it, c_f the face centroid) instead of one-ring thirds; `thickness` may then be "
      "\"network\": an imported RhinoVAULT / COMPAS network's own t per vertex. It takes "
      "self-weight only (other terms go in a Loads node linked to `add`), in a case of its "
      "own.\n\n"
      "Everything is multiplied by `factor` (a load-case factor, e.g. 1.35 for dead load); the "
      "cases linked to `add` are added unchanged, so a chain of Loads nodes is a load "
      "combination. All terms must be ≥ 0: loads point down.";
  t.inputs = {{"add", "Loads", false, "load cases to add to this one (a load combination)"}};
  t.outputs = {{"loads", "Loads", true, "the load model (cases with their factors)"}};
  ParamSpec mode = makeParam("mode", ParamKind::Enum, "physical",
                             "physical (the terms below) or per_power_cell_area (the paper's)");
  mode.choices = {"physical", "per_power_cell_area", "per_vertex"};
  const auto physical = usedWithMode("mode", {"physical"});
  auto field = [&](std::string name, json dflt, std::string doc) {
    ParamSpec p = makeParam(std::move(name), ParamKind::Json, std::move(dflt), std::move(doc));
    p.check = checkNonNegativeField;
    p.usedOnlyWith = physical;
    return p;
  };
  auto number = [&](std::string name, double dflt, std::string doc) {
    ParamSpec p = makeParam(std::move(name), ParamKind::Number, dflt, std::move(doc));
    p.min = 0;
    p.usedOnlyWith = physical;
    return p;
  };
  ParamSpec points = makeParam("point_loads", ParamKind::Json, json::array(),
                               "point loads [{\"at\": [x, y] | \"vertex\": i, \"force\": kN}]");
  points.check = checkPointLoads;
  points.usedOnlyWith = physical;
  ParamSpec perCell = makeParam("per_power_cell_area", ParamKind::Number, 1.0,
                                "c: F_i = c·A_i (power-cell area), mode per_power_cell_area");
  perCell.min = 0;
  perCell.usedOnlyWith = usedWithMode("mode", {"per_power_cell_area"});
  ParamSpec perVertex = makeParam("per_vertex", ParamKind::Json, 1.0,
                                  "F_i (kN), mode per_vertex: a number (every free vertex), a "
                                  "list or an expression");
  perVertex.check = checkNonNegativeField;
  perVertex.usedOnlyWith = usedWithMode("mode", {"per_vertex"});
  ParamSpec tributary = makeParam("tributary", ParamKind::Enum, "one_ring",
                                  "self-weight areas: one_ring (3D one-ring area / 3) or compas "
                                  "(RhinoVAULT's)");
  tributary.choices = {"one_ring", "compas"};
  tributary.usedOnlyWith = physical;
  ParamSpec thickness = field("thickness", kDefaultThickness,
                              "self-weight: thickness t (m), number, expression or list (or "
                              "\"network\" with tributary compas)");
  thickness.check = checkThickness;
  ParamSpec factor = makeParam("factor", ParamKind::Number, 1.0, "load-case factor (≥ 0)");
  factor.min = 0;
  t.params = {mode,
              thickness,
              number("density", kDefaultDensity, "self-weight: density ρ (kN/m³)"),
              tributary,
              field("plan_pressure", 0.0, "pressure per plan area (kN/m²)"),
              field("surface_pressure", 0.0, "pressure per surface area (kN/m²)"),
              number("fill_density", 0.0, "fill: density ρ_f (kN/m³), 0: no fill"),
              number("fill_level", 0.0, "fill: its top z (m)"),
              points,
              perCell,
              perVertex,
              factor};
  for (ParamSpec& p : t.params)
    if (p.name == "fill_level") p.min.reset();
  t.compute = compute;
  return t;
}

}  // namespace vaultgraph::nodes
