// ThrustInEnvelope: is the vault safe? A thrust network of the pipeline's connectivity inside
// an Envelope (Heyman's safe theorem), by Ipopt over weights, heights and the thickness scale
// (nodes/geometry/assessment/thrust_in_envelope.hpp; docs/assessment.md).
#include <cmath>
#include <cstdio>

#include "../builtin_nodes.hpp"
#include "../node_params.hpp"
#include "../values.hpp"
#include "envelope_value.hpp"
#include "geometry/assessment/network_thrust_in_envelope.hpp"
#include "geometry/assessment/thrust_in_envelope.hpp"
#include "geometry/equilibrium/hodge_star.hpp"
#include "geometry/io/section_svg.hpp"
#include "section_value.hpp"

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
          {"starts.thickness_scale", "1"},
          {"t_min", "m"},
          {"gsf", "1"},
          {"eps", "kN/m"},
          {"density", "kN/m^3"},
          // rows: heights within the envelope (m), r_e >= eps (kN/m)
          {"violation", "m (envelope rows), kN/m (r_e >= eps rows)"},
          // Ipopt's optimality at the answer: the Lagrangian's gradient and the products of
          // the rows' slacks and multipliers, in the objective's unit per variable unit
          {"dual_infeasibility", "objective unit / variable unit (Ipopt, unscaled)"},
          {"complementarity", "objective unit (Ipopt, unscaled)"}};
}

std::string number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", x);
  return text;
}

/// Is the vault shown safe (Heyman: one network within the given thickness)? Separately from
/// whether the optimisation succeeded: a min_thickness solve succeeds with s_min > 1 (GSF < 1)
/// for a vault too thin to stand.
bool shownSafe(const g::ThrustAssessment& a) {
  return a.feasible &&
         (a.objective != g::AssessmentObjective::min_thickness || a.thickness_scale <= 1);
}

/// Did min_thickness stop at the lower end s_min of its search? Then t_min is only an upper
/// bound (s_min t) and the GSF a lower bound: a thinner envelope might still contain a network.
bool atLowerScaleLimit(const g::ThrustAssessment& a, double s_min) {
  return a.objective == g::AssessmentObjective::min_thickness && a.feasible &&
         a.thickness_scale <= s_min * (1 + 1e-6);
}

/// One sentence for the report: safe or not, and why.
std::string verdict(const g::ThrustAssessment& a, double nominal_thickness, double s_min) {
  const bool thickness = a.objective == g::AssessmentObjective::min_thickness;
  if (!a.feasible)
    return "not shown safe: the optimisation did not succeed (status '" + a.status +
           "', least constraint violation " + number(a.violation) +
           "): no thrust network of this connectivity was found within the thickness";
  if (!thickness) return "safe: a compression-only thrust network lies within the thickness";
  const std::string t_min = number(a.thickness_scale * nominal_thickness) + " m";
  const std::string t = ", t = " + number(nominal_thickness) + " m, GSF ";
  if (atLowerScaleLimit(a, s_min))
    return "safe: a thrust network fits within the thickness (t_min <= " + t_min +
           ", the lower limit of the search s = " + number(s_min) + t + ">= " + number(a.gsf) + ")";
  const std::string figures = "t_min = " + t_min + t + number(a.gsf);
  if (shownSafe(a))
    return "safe: a thrust network fits within the thickness (" + figures + " >= 1)";
  // an acceptable point is a network within the envelope, not the thinnest: a thinner may exist
  if (a.status != "solved")
    return "not shown safe: the thinnest envelope found that contains a thrust network is "
           "thicker than the vault (" +
           figures + " < 1), but Ipopt stopped at an acceptable point, not at a minimum";
  return "not safe: the thinnest envelope that contains a thrust network is thicker than the "
         "vault (" +
         figures + " < 1)";
}

/// Ipopt's acceptable point (status solved_to_acceptable_level): what it means, with the
/// tolerances reached (docs/assessment.md "Reading the report").
std::string acceptableNotice(const g::ThrustAssessment& a) {
  const bool thickness = a.objective == g::AssessmentObjective::min_thickness;
  return "Ipopt stopped at an acceptable point, not within its tolerance: constraints met to " +
         number(a.violation) + ", optimality only to dual infeasibility " +
         number(a.dual_infeasibility) + " and complementarity " + number(a.complementarity) +
         (thickness ? "; the network lies within the envelope, so t_min is an upper bound of "
                      "the minimum and the GSF a lower bound"
                    : "; the network lies within the envelope, its objective may not be the "
                      "optimum");
}

/// Every start of a multi-start solve (the joint model's min_thickness): [] otherwise.
json startsJson(const g::ThrustAssessment& a) {
  json starts = json::array();
  for (const g::StartOutcome& o : a.starts)
    starts.push_back({{"start", o.start},
                      {"status", o.status},
                      {"thickness_scale", o.thickness_scale},
                      {"iterations", o.iterations}});
  return starts;
}

/// The report of an assessment (docs/assessment.md, "Reading the report").
json reportJson(const g::ThrustAssessment& a, double nominal_thickness, double s_min) {
  json r = {
      {"objective", g::to_string(a.objective)},
      {"support_model", g::to_string(a.supports)},
      {"safe", shownSafe(a)},
      {"solved", a.status == "solved"},
      {"verdict",
       verdict(a, nominal_thickness, s_min) +
           (a.feasible && a.status != "solved" ? " (Ipopt's acceptable point: notice)" : "")},
      {"status", a.status},
      {"start", a.start},
      {"starts", startsJson(a)},
      {"dual_infeasibility", a.dual_infeasibility},
      {"complementarity", a.complementarity},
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
  if (a.status == "solved_to_acceptable_level") r["notice"] = acceptableNotice(a);
  if (a.objective == g::AssessmentObjective::min_thickness) {
    r["t_min"] = a.thickness_scale * nominal_thickness;
    r["gsf"] = a.gsf;
    r["at_lower_scale_limit"] = atLowerScaleLimit(a, s_min);
  }
  return r;
}

using Answer = std::pair<g::ThrustAssessment, std::shared_ptr<NetworkValue>>;

/// A triangulation's force densities: the weights are the variables (Eqs. T1-T4).
Answer assessTriangulation(const ForceDensitiesValue& densities, const EnvelopeValue& envelope,
                           const g::ThrustInEnvelopeOptions& o) {
  const g::Triangulation& t = densities.dual->diagram.triangulation;
  g::ThrustAssessment a = g::assess_thrust_in_envelope(t, *envelope.envelope, o);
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
  return {std::move(a), network};
}

/// An imported network's force densities: q is the variable (Eqs. Q1-Q3, T3, T4).
Answer assessNetwork(const ForceDensitiesValue& densities, const EnvelopeValue& envelope,
                     const g::ThrustInEnvelopeOptions& o) {
  if (!densities.network)
    throw g::GeometryError("ThrustInEnvelope needs force densities with their network");
  g::PolygonNetwork net = *densities.network;
  net.q = densities.densities;
  g::ThrustAssessment a = g::assess_network_in_envelope(net, *envelope.envelope, o);
  // the answer as a network of the same connectivity: its heights and q
  auto solved = std::make_shared<g::PolygonNetwork>(net);
  solved->q = a.network.force_densities;
  for (std::size_t i = 0; i < solved->vertices.size(); ++i)
    solved->vertices[i].z() = a.network.vertices[i].z();
  auto fd = std::make_shared<ForceDensitiesValue>();
  fd->network = solved;
  fd->densities = solved->q;
  fd->summary = g::summarize(solved->q);
  auto network = std::make_shared<NetworkValue>();
  network->densities = fd;
  network->network = a.network;
  return {std::move(a), network};
}

/// The section cut through the envelope and the answer (docs/assessment.md, "Section cuts"):
/// `section` [[ax, ay], [bx, by]], else along x through the middle of the network's plan
/// (5 % beyond its extent); the hinges within half the mean edge length of the cut marked.
std::shared_ptr<SectionValue> sectionOf(const ComputeContext& ctx, const g::ThrustAssessment& a,
                                        const g::Envelope& envelope) {
  const g::ThrustNetwork& net = a.network;
  g::Point2 from, to;
  if (ctx.hasParam("section")) {
    const std::vector<g::Point2> ends = pointsFromJson(ctx.param("section"), "section");
    if (ends.size() != 2 || (ends[1] - ends[0]).norm() == 0)
      throw ParamError("section", "section must be two distinct plan points [[ax, ay], [bx, by]]");
    from = ends[0], to = ends[1];
  } else {
    g::Point2 lo = g::Point2::Constant(INFINITY), hi = -lo;
    for (std::size_t i = 0; i < net.vertices.size(); ++i)
      if (!net.hidden[i]) {
        lo = lo.cwiseMin(net.vertices[i].head<2>());
        hi = hi.cwiseMax(net.vertices[i].head<2>());
      }
    const double margin = 0.05 * (hi.x() - lo.x()), y = 0.5 * (lo.y() + hi.y());
    from = g::Point2(lo.x() - margin, y), to = g::Point2(hi.x() + margin, y);
  }
  double edge_length = 0;
  for (const g::Edge& e : net.edges)
    edge_length += (net.vertices[e[1]] - net.vertices[e[0]]).head<2>().norm();
  g::SectionSvgOptions o;
  o.s = a.thickness_scale;
  // half the mean edge length, to the mm (it is printed in the caption)
  o.hinge_band =
      net.edges.empty() ? 0.0 : std::round(500 * edge_length / double(net.edges.size())) / 1000;
  for (int i : a.intrados_contacts)
    o.intrados_hinges.push_back(net.vertices[i]);
  for (int i : a.extrados_contacts)
    o.extrados_hinges.push_back(net.vertices[i]);
  o.caption = "Thrust within the envelope (" + g::to_string(a.objective) + ", " +
              g::to_string(a.supports) + " supports, s = " + number(a.thickness_scale) + ")";
  const std::vector<g::Edge> edges(net.edges.begin(), net.edges.end());
  std::string svg = g::write_section_svg(envelope, net.vertices, edges, net.supported, from, to, o);
  const g::SectionCrossing cut = g::section_crossing(net.vertices, edges, net.supported, from, to);
  json description = {{"from", {from.x(), from.y()}},
                      {"to", {to.x(), to.y()}},
                      {"thickness_scale", a.thickness_scale},
                      {"crossings", cut.thrust.size()},
                      {"supports", cut.supports.size()},
                      {"hinge_band", o.hinge_band},
                      {"units", {{"length", "m"}}}};
  return std::make_shared<SectionValue>(std::move(svg), std::move(description));
}

void compute(ComputeContext& ctx) {
  auto densities = ctx.inputShared<ForceDensitiesValue>("densities");
  const auto& envelope = ctx.input<EnvelopeValue>("envelope");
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
  try {
    o.self_weight = g::self_weight_from(ctx.string("self_weight"));
  } catch (const g::GeometryError& e) {
    throw ParamError("self_weight", e.what());
  }
  // the unit weight: the Envelope node's `density` unless given here
  const bool ownDensity = ctx.hasParam("density");
  o.density = ownDensity ? ctx.number("density") : envelope.description.value("density", 20.0);
  o.eps_relative = ctx.number("eps");
  o.s_max = ctx.number("max_scale");
  o.ipopt.tolerance = ctx.number("tolerance");
  o.ipopt.max_iterations = static_cast<int>(ctx.integer("max_iterations"));
  const auto [a, network] = densities->dual ? assessTriangulation(*densities, envelope, o)
                                            : assessNetwork(*densities, envelope, o);
  // the nominal thickness reported with t_min: at the first free vertex
  g::Point2 at = g::Point2::Zero();
  for (std::size_t i = 0; i < a.network.vertices.size(); ++i)
    if (!a.network.supported[i] && !a.network.hidden[i]) {
      at = g::Point2(a.network.vertices[i].x(), a.network.vertices[i].y());
      break;
    }
  ctx.setOutput("network", network);
  ctx.setOutput("section", sectionOf(ctx, a, *envelope.envelope));
  json report = reportJson(a, envelope.envelope->thickness(at), o.s_min);
  report["density"] = o.density;
  report["density_from"] = ownDensity ? "param" : "envelope";
  // the fill of the Envelope's loads is not part of (T1): say so rather than drop it silently
  if (envelope.description.contains("fill"))
    report["fill"] = "not carried: the assessment loads the masonry's self-weight only";
  report["self_weight"] = g::to_string(o.self_weight);
  ctx.setOutput("report", makeValue<RecordValue>(std::move(report)));
}

}  // namespace

NodeType thrustInEnvelopeNode() {
  NodeType t;
  t.name = "ThrustInEnvelope";
  t.version = 2;  // 2: self_weight (default tributary; 1 lumped at the vertex)
  t.summary = "Is the vault safe? A compression-only thrust network within the envelope.";
  t.doc =
      "Looks for a thrust network of the input's connectivity that lies between the "
      "`envelope`'s intrados and extrados and carries the masonry's self-weight (`density` "
      "kN/m³ × s t × sqrt(1 + |∇z_m|²) per m² of plan), by Ipopt. `self_weight`: how it "
      "reaches the vertices — `tributary` (default: the middle surface's weight integrated "
      "against each vertex's hat function, Eq. A7; exact in total, the supports get their "
      "share, which bears on the joint; the hemisphere's t_min closest to Heyman's) or "
      "`vertex` (the weight per plan area at the vertex times its plan area share, Eq. A5; "
      "supports carry nothing; under-counts where the surface steepens, as at a dome's rim). "
      "Force densities of a power diagram (a triangulation's): over the weights (r(w) ≥ eps: "
      "compression and a valid regular triangulation; `vertex` loads on plan one-ring areas "
      "/ 3), the "
      "heights, and for `min_thickness` the thickness scale s (docs/assessment.md, Eqs. "
      "T1–T4). Force densities of an imported network (ImportNetwork: RhinoVAULT session, "
      "COMPAS mesh, quad diagram): over its q (q ≥ 0, horizontal equilibrium of the fixed "
      "plan as linear constraints, compas_tno's formulation; `vertex` loads on compas "
      "tributary areas in plan, `tributary` on the faces' fan triangles), the heights and s "
      "(Eqs. Q1–Q3); edges between two supports carry q = 0. "
      "`objective`: `feasible` (any network inside; the closest to the middle surface, least "
      "squares), `best_fit` (heights closest to the middle surface), `min_thrust` / "
      "`max_thrust` (the outward horizontal thrust Σ_s H_s·n_s at the supports, kN), "
      "`min_thickness` (the smallest s; GSF = 1 / s). `support_model`: `fixed` (supports at "
      "the springing height), `free` (support heights free within the shell above them), "
      "`joint` (free, and the reaction line through each support meets the springing plane "
      "within the joint, half-width t/2 in plan). `eps` is relative to the mean starting "
      "force density; `tolerance` and `max_iterations` are Ipopt's. The start: the input's "
      "weights (or q), heights from a height solve scaled to fit the middle surface; "
      "min_thickness with the joint model solves twice, by continuation: first with the "
      "supports on the springing pinned at its height, then the joint model from that answer "
      "(`start`: `joint_continuation`).\n\n"
      "Outputs: `network` (the answer, viewable like any ThrustNetwork; its force diagram is "
      "the solution's weights, or q, on the same connectivity) and `report` ({objective, "
      "support_model, self_weight, safe, solved, verdict, status, start, dual_infeasibility, "
      "complementarity, notice (when Ipopt stopped at an acceptable point, status "
      "`solved_to_acceptable_level`: a result, not an error — safe when its network meets the "
      "constraints, but not optimal: t_min is then an upper bound), objective_value, thrust, "
      "thickness_scale, t_min, gsf and at_lower_scale_limit for min_thickness (true: the "
      "search stopped at its lower limit s = 0.001, so t_min is at most that and GSF at least), "
      "iterations, violation, "
      "intrados_contacts, extrados_contacts — the hinge vertices}) and `section` (the "
      "vertical cut through the plan points `section` — by default along x through the "
      "middle of the plan —: masonry at the answer's thickness scale, the thrust's crossing "
      "of the plane, supports, and the hinges within half the mean edge length of the cut; "
      "SVG, `NAME.svg` with `--out`). `safe`: the vault is "
      "shown safe, a network lies within the given thickness (for min_thickness: GSF ≥ 1); "
      "`solved`: the optimisation succeeded (Ipopt's status `solved`); `verdict` says it in "
      "words. Neither is an "
      "error: when not solved `status` says why (`infeasible`: Ipopt found the constraints "
      "locally infeasible) and `violation` is the least violation it reached (its "
      "restoration phase minimises it); the network is that point. For a triangulation every "
      "boundary vertex must be supported.";
  t.inputs = {{"densities", "ForceDensities", true,
               "force densities of a triangulation or of an imported network"},
              {"envelope", "Envelope", true, "intrados and extrados (an Envelope node)"}};
  t.outputs = {{"network", "ThrustNetwork", true, "the thrust network found"},
               {"report", "Record", false, "objective, thrust, s, GSF, hinges, status"},
               {"section", "Section", false,
                "section cut through envelope and thrust as SVG (NAME.svg with --out)"}};
  ParamSpec objective = makeParam("objective", ParamKind::Enum, "feasible",
                                  "feasible, best_fit, min_thrust, max_thrust or min_thickness");
  objective.choices = {"feasible", "best_fit", "min_thrust", "max_thrust", "min_thickness"};
  ParamSpec supports =
      makeParam("support_model", ParamKind::Enum, "joint", "fixed, free or joint (see above)");
  supports.choices = {"fixed", "free", "joint"};
  ParamSpec self_weight = makeParam("self_weight", ParamKind::Enum, "tributary",
                                    "tributary or vertex: how the self-weight reaches the "
                                    "vertices (see above)");
  self_weight.choices = {"tributary", "vertex"};
  ParamSpec density =
      makeParam("density", ParamKind::Number, nullptr,
                "unit weight (kN/m³); default: the Envelope node's `density` (the report says "
                "which: `density`, `density_from`)");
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
  ParamSpec section = makeParam("section", ParamKind::Json, nullptr,
                                "plan points [[ax, ay], [bx, by]] of the section cut (default: "
                                "along x through the middle of the plan)");
  section.check = [](const json& v) {
    const std::string problem = checkPointList(v);
    if (!problem.empty()) return problem;
    return v.size() == 2 ? std::string() : std::string("needs exactly two points");
  };
  t.params = {objective, supports,   self_weight, density, eps,
              tolerance, iterations, scale,       section};
  auto m = [](std::string name, std::string doc) {
    const std::string key = name;
    return makeMetric<RecordValue>(
        std::move(name), "report", std::move(doc), [key](const RecordValue& v) {
          const json& x = v.value.contains(key) ? v.value[key] : json(0.0);
          return x.is_boolean() ? (x.get<bool>() ? 1.0 : 0.0) : x.get<double>();
        });
  };
  t.metrics = {m("safe",
                 "1 when the vault is shown safe: a network within the given thickness "
                 "(min_thickness: GSF >= 1)"),
               m("solved", "1 when the optimisation succeeded (Ipopt converged)"),
               m("objective_value", "the objective at the answer"),
               m("thrust", "outward horizontal thrust at the supports (kN)"),
               m("thickness_scale", "s (min_thickness: s_min)"),
               m("gsf", "geometric safety factor 1 / s_min (min_thickness; 0 otherwise)"),
               m("iterations", "Ipopt iterations")};
  t.compute = compute;
  return t;
}

}  // namespace vaultgraph::nodes
