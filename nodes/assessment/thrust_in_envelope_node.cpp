// ThrustInEnvelope: is the vault safe? A thrust network of the pipeline's connectivity inside
// an Envelope (Heyman's safe theorem), by Ipopt over weights, heights and the thickness scale
// (nodes/geometry/assessment/thrust_in_envelope.hpp; docs/assessment.md).
#include "../builtin_nodes.hpp"
#include "../node_params.hpp"
#include "../values.hpp"
#include "envelope_value.hpp"
#include "geometry/assessment/thrust_in_envelope.hpp"
#include "geometry/equilibrium/hodge_star.hpp"

namespace vaultgraph::nodes {

namespace g = geometry;
using nlohmann::json;

namespace {

/// The units of the report's numbers; objective_value's follows the objective.
json reportUnits(g::AssessmentObjective objective) {
  using O = g::AssessmentObjective;
  // feasible and best_fit: sum (z_i - target_i)^2; min/max_thrust: +-T; min_thickness: s
  const char* value = objective == O::min_thickness                              ? "1"
                      : objective == O::min_thrust || objective == O::max_thrust ? "kN"
                                                                                 : "m^2";
  return {{"length", "m"},
          {"force", "kN"},
          {"objective_value", value},
          {"thrust", "kN"},
          {"thickness_scale", "1"},
          {"t_min", "m"},
          {"gsf", "1"},
          {"eps", "kN/m"},
          // rows: heights within the envelope (m), r_e >= eps (kN/m)
          {"violation", "m (envelope rows), kN/m (r_e >= eps rows)"}};
}

/// The report of an assessment (docs/assessment.md, "Reading the report").
json reportJson(const g::ThrustAssessment& a, double nominal_thickness) {
  json r = {
      {"objective", g::to_string(a.objective)},
      {"support_model", g::to_string(a.supports)},
      {"feasible", a.feasible},
      {"status", a.status},
      {"objective_value", a.objective_value},
      {"thrust", a.thrust},
      {"thrust_definition", "sum over supports of the outward horizontal reaction H_s . n_s (kN)"},
      {"thickness_scale", a.thickness_scale},
      {"iterations", a.iterations},
      {"violation", a.violation},
      {"eps", a.eps},
      {"intrados_contacts", a.intrados_contacts},
      {"extrados_contacts", a.extrados_contacts},
      {"units", reportUnits(a.objective)}};
  if (a.objective == g::AssessmentObjective::min_thickness) {
    r["t_min"] = a.thickness_scale * nominal_thickness;
    r["gsf"] = a.gsf;
  }
  return r;
}

void compute(ComputeContext& ctx) {
  auto densities = ctx.inputShared<ForceDensitiesValue>("densities");
  const auto& envelope = ctx.input<EnvelopeValue>("envelope");
  if (!densities->dual)
    throw g::GeometryError(
        "ThrustInEnvelope needs force densities of a power diagram (a triangulation's); "
        "imported networks are not supported yet");
  g::ThrustInEnvelopeOptions o;
  try {
    o.objective = g::assessment_objective_from(ctx.string("objective"));
  } catch (const g::GeometryError& e) {
    throw ParamError("objective", e.what());
  }
  try {
    o.supports = g::support_model_from(ctx.string("support_model"));
  } catch (const g::GeometryError& e) {
    throw ParamError("support_model", e.what());
  }
  o.density = ctx.number("density");
  o.eps_relative = ctx.number("eps");
  o.s_max = ctx.number("max_scale");
  o.ipopt.tolerance = ctx.number("tolerance");
  o.ipopt.max_iterations = static_cast<int>(ctx.integer("max_iterations"));
  const g::Triangulation& t = densities->dual->diagram.triangulation;
  const g::ThrustAssessment a = g::assess_thrust_in_envelope(t, *envelope.envelope, o);

  // the answer's force diagram: the same connectivity with the solution's weights
  g::Triangulation solved = t;
  auto dual = std::make_shared<PowerDiagramValue>();
  solved.weights = a.weights;
  dual->diagram = g::power_dual(std::move(solved));
  auto fd = std::make_shared<ForceDensitiesValue>();
  fd->dual = dual;
  fd->densities = a.network.force_densities;
  fd->summary = g::summarize_interior(fd->densities, dual->diagram.topology);
  auto network = std::make_shared<NetworkValue>();
  network->densities = fd;
  network->network = a.network;
  network->network.power_cell_areas = dual->diagram.cell_areas;
  // the nominal thickness reported with t_min: at the first free vertex
  g::Point2 at = g::Point2::Zero();
  for (std::size_t i = 0; i < t.points.size(); ++i)
    if (!t.supported[i] && !a.network.hidden[i]) {
      at = t.points[i];
      break;
    }
  ctx.setOutput("network", network);
  ctx.setOutput("report", makeValue<RecordValue>(reportJson(a, envelope.envelope->thickness(at))));
}

}  // namespace

NodeType thrustInEnvelopeNode() {
  NodeType t;
  t.name = "ThrustInEnvelope";
  t.version = 1;
  t.summary = "Is the vault safe? A compression-only thrust network within the envelope.";
  t.doc =
      "Looks for a thrust network of the input's connectivity (force densities of a power "
      "diagram) that lies between the `envelope`'s intrados and extrados and carries the "
      "masonry's self-weight (`density` kN/m³ × s t × sqrt(1 + |∇z_m|²) per m² of plan, "
      "lumped at the vertices on their plan one-ring areas / 3), by Ipopt over the weights "
      "(r(w) ≥ eps: compression and a valid regular triangulation), the heights, and for "
      "`min_thickness` the thickness scale s (docs/assessment.md, Eqs. T1–T4). `objective`: "
      "`feasible` (any network inside; the closest to the middle surface, least squares), "
      "`best_fit` (heights closest to the middle surface), `min_thrust` / `max_thrust` (the "
      "outward horizontal thrust Σ_s H_s·n_s at the supports, kN), `min_thickness` (the "
      "smallest s; GSF = 1 / s). `support_model`: `fixed` (supports at the springing "
      "height), `free` (support heights free within the shell above them), `joint` (free, "
      "and the reaction line through each support meets the springing plane within the "
      "joint, half-width t/2 in plan). `eps` is relative to the mean starting force density; "
      "`tolerance` and `max_iterations` are Ipopt's. The start: the input's weights, heights "
      "from a height solve scaled to fit the middle surface.\n\n"
      "Outputs: `network` (the answer, viewable like any ThrustNetwork; its force diagram is "
      "the solution's weights on the same connectivity) and `report` ({objective, "
      "support_model, feasible, status, objective_value, thrust, thickness_scale, t_min and "
      "gsf for min_thickness, iterations, violation, intrados_contacts, extrados_contacts — "
      "the hinge vertices}). Infeasible is not an error: `feasible` is false, `status` says "
      "why (`infeasible`: Ipopt found the constraints locally infeasible) and `violation` "
      "is the least violation it reached (its restoration phase minimises it); the network is "
      "that point. Every boundary vertex must be supported.";
  t.inputs = {
      {"densities", "ForceDensities", true, "the pipeline's force densities (and triangulation)"},
      {"envelope", "Envelope", true, "intrados and extrados (an Envelope node)"}};
  t.outputs = {{"network", "ThrustNetwork", true, "the thrust network found"},
               {"report", "Record", false, "objective, thrust, s, GSF, hinges, status"}};
  ParamSpec objective = makeParam("objective", ParamKind::Enum, "feasible",
                                  "feasible, best_fit, min_thrust, max_thrust or min_thickness");
  objective.choices = {"feasible", "best_fit", "min_thrust", "max_thrust", "min_thickness"};
  ParamSpec supports =
      makeParam("support_model", ParamKind::Enum, "joint", "fixed, free or joint (see above)");
  supports.choices = {"fixed", "free", "joint"};
  ParamSpec density = makeParam("density", ParamKind::Number, 20.0, "unit weight (kN/m³)");
  density.min = 0;
  ParamSpec eps = makeParam("eps", ParamKind::Number, 1e-6,
                            "r_e >= eps x mean starting force density on interior edges");
  eps.min = 0;
  ParamSpec tolerance = makeParam("tolerance", ParamKind::Number, 1e-8, "Ipopt's tol");
  tolerance.min = 0;
  ParamSpec iterations =
      makeParam("max_iterations", ParamKind::Integer, 3000, "Ipopt's iterations at most");
  iterations.min = 1;
  iterations.max = 1000000;
  ParamSpec scale = makeParam("max_scale", ParamKind::Number, 10.0,
                              "min_thickness: largest thickness scale s searched");
  scale.min = 0;
  t.params = {objective, supports, density, eps, tolerance, iterations, scale};
  auto m = [](std::string name, std::string doc) {
    const std::string key = name;
    return makeMetric<RecordValue>(
        std::move(name), "report", std::move(doc), [key](const RecordValue& v) {
          const json& x = v.value.contains(key) ? v.value[key] : json(0.0);
          return x.is_boolean() ? (x.get<bool>() ? 1.0 : 0.0) : x.get<double>();
        });
  };
  t.metrics = {m("feasible", "1 when a network within the envelope was found"),
               m("objective_value", "the objective at the answer"),
               m("thrust", "outward horizontal thrust at the supports (kN)"),
               m("thickness_scale", "s (min_thickness: s_min)"),
               m("gsf", "geometric safety factor 1 / s_min (min_thickness; 0 otherwise)"),
               m("iterations", "Ipopt iterations")};
  t.compute = compute;
  return t;
}

}  // namespace vaultgraph::nodes
