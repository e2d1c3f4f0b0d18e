// ODTRemesh: self-supporting remeshing as a generalized optimal Delaunay triangulation
// (paper Sec. 4.3, Eqs. 9-14, Remark 2): interior vertices move towards the Eq. 14 point,
// weights follow the target stress potential Phi_0.
#include <stdexcept>
#include <string>

#include "builtin_nodes.hpp"
#include "geometry/input/expression.hpp"
#include "geometry/processing/odt_remesh.hpp"
#include "geometry/processing/stress_potential.hpp"
#include "iteration_progress.hpp"
#include "loads/loads_params.hpp"
#include "loads/loads_value.hpp"
#include "processing_params.hpp"
#include "values.hpp"

namespace vaultgraph::nodes {

namespace g = geometry;
using nlohmann::json;

namespace {

g::ButterflyEvaluation evaluation(const std::string& name) {
  if (name == "linear") return g::ButterflyEvaluation::linear;
  if (name == "mls_direct") return g::ButterflyEvaluation::mls_direct;
  return g::ButterflyEvaluation::mls;
}

/// The log's quantities: E of Eq. 12 integrates Phi_0 - Phi (kN m) over the plan (m^2); a
/// proposed move adds |p' - p| (m) and |w' - w| (m^2), compared with tolerance * L.
json odtUnits() {
  return {{"L", "m"},
          {"loads", "kN"},
          {"log.energy", "kN m^3"},
          {"log.max_move", "m (|p' - p|) + m^2 (|w' - w|)"},
          {"log.alpha", "1"},
          {"log.momentum", "1"}};
}

void compute(ComputeContext& ctx) {
  const auto& in = ctx.input<TriangulationValue>("triangulation");
  const g::PowerDiagram d = g::power_dual(in.triangulation);
  // without a loads input: the paper's load per power-cell area, c = 1
  g::LoadModel perCell{{g::LoadCase{}}};
  perCell.cases[0].per_power_cell_area = 1.0;
  const g::VertexData<double> F0 = fixedLoadsOn(
      ctx.hasInput("loads") ? ctx.input<LoadsValue>("loads").model : perCell, d, "input loads");
  const g::StressPotential phi =
      ctx.hasParam("phi")
          ? g::analytic_stress_potential(g::Expression(ctx.string("phi")))
          : g::butterfly_stress_potential(in.triangulation, int(ctx.integer("levels")),
                                          evaluation(ctx.string("evaluation")));
  g::OdtOptions o;
  o.max_iterations = int(ctx.integer("max_iterations"));
  o.tolerance = ctx.number("tolerance");
  const std::string step = ctx.string("step");
  o.step = step == "plain"    ? g::OdtStep::plain
           : step == "damped" ? g::OdtStep::damped
                              : g::OdtStep::line_search;
  o.damping = ctx.number("damping");
  o.precondition = ctx.flag("precondition");
  o.momentum = ctx.number("momentum");
  IterationProgress progress(ctx, o.max_iterations);
  o.on_iteration = [&progress](const g::OdtIteration& L) {
    progress(L.iteration, "energy " + std::to_string(L.energy));
  };
  g::OdtResult r = g::odt_remesh(in.triangulation, phi, F0, o);
  json its = json::array();
  for (const g::OdtIteration& L : r.log)
    its.push_back({{"iteration", L.iteration},
                   {"energy", L.energy},
                   {"max_move", L.max_move},
                   {"alpha", L.alpha},
                   {"momentum", L.momentum},
                   {"flips", L.flips}});
  auto out = std::make_shared<TriangulationValue>();
  out->triangulation = std::move(r.triangulation);
  ctx.setOutput("triangulation", out);
  ctx.setOutput("loads", std::make_shared<NumberListValue>(r.loads));
  ctx.setOutput("log", std::make_shared<RecordValue>(json{{"phi", phi.description},
                                                          {"converged", r.converged},
                                                          {"iterations", int(r.log.size()) - 1},
                                                          {"L", r.L},
                                                          {"loads", r.loads},
                                                          {"log", its},
                                                          {"units", odtUnits()}}));
}

std::string checkPhiExpression(const json& v) {
  try {
    g::Expression(v.get<std::string>());
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace

NodeType odtRemeshNode() {
  NodeType t;
  t.name = "ODTRemesh";
  t.version = 1;
  t.summary = "Remeshing towards a smooth stress potential Φ0: generalized ODT (Sec. 4.3).";
  t.doc =
      "Moves every interior vertex to p' = Σ|T| c_T / Σ|T| + ∇w0(p)/2 (paper Eq. 14, c_T the "
      "weighted circumcenters), sets w_i = w0(p_i) = |p_i|² − 2Φ0(p_i) (Eq. 10) and "
      "re-triangulates, until the largest proposed move |p' − p| + |w' − w| is below "
      "`tolerance` · L (L the bounding-box diagonal). Φ0 is the expression `phi`, or, when "
      "`phi` is omitted, the input's discrete potential Φ_i = (|p_i|² − w_i)/2 (Eq. 9) "
      "subdivided `levels` times by modified butterfly subdivision, evaluated between the "
      "subdivided vertices by a moving-least-squares quadratic over a radius of 1.25 input "
      "edges: `mls` (default) tabulates the fit on a grid of half that spacing and "
      "interpolates it by bicubic Hermite patches (C1, gradient and Hessian included: a few "
      "dozen flops per evaluation), `mls_direct` fits anew at every point (the reference, "
      "~12x slower on Fig. 6c), `linear` uses point location and linear interpolation (kinks "
      "at the input's vertices that stall the line search on nearly optimal meshes). With "
      "Φ0 = (x² + y²)/2 this is classic ODT.\n\n"
      "`step`: `line_search` (default) takes the largest α in {1, ½, …} that lowers the "
      "discretization error E of Eq. 12, with the move preconditioned by the local Hessian of "
      "Φ0 (`precondition`; the Newton step of E for fixed connectivity), first trying the "
      "step plus `momentum` times the previous one after a full step (heavy ball; 194 → 48 "
      "iterations on Fig. 6b, each vertex's step capped at half its shortest edge, a run "
      "stalled at a sliver repeated without it); `plain` is "
      "Eq. 14 as printed (diverges for anisotropic Φ0), `damped` a fixed α = `damping`. Step (e): "
      "the output `loads` (also in the log) are A(p_i)·F(p_i) per vertex of the output, F the "
      "piecewise-linear pressure of the input loads (the `loads` input, a Loads node evaluated "
      "on the input's plan with heights 0; default: the paper's load per power-cell area, "
      "c = 1), "
      "A(p_i) the new one-ring area / 3, 0 on supports; connect them to HeightSolve's `loads` "
      "input.";
  t.inputs = {{"triangulation", "Triangulation", true, "a regular triangulation"},
              {"loads", "Loads", false,
               "loads on the input mesh, step (e) (default: 1 per unit power-cell area)"}};
  t.outputs = {{"triangulation", "Triangulation", true, "the remeshed regular triangulation"},
               {"loads", "NumberList", true, "step (e): the remapped per-vertex loads"},
               {"log", "Record", true, "per-iteration log and the remapped loads"}};
  ParamSpec phi =
      makeParam("phi", ParamKind::String, nullptr, "target Φ0(x, y) (default: estimated)");
  phi.check = checkPhiExpression;
  ParamSpec levels =
      makeParam("levels", ParamKind::Integer, 2, "butterfly subdivisions of the estimate");
  levels.min = 0;
  levels.max = 4;
  ParamSpec eval = makeParam("evaluation", ParamKind::Enum, "mls",
                             "how the subdivided estimate is evaluated between its vertices");
  eval.choices = {"mls", "mls_direct", "linear"};
  ParamSpec step = makeParam("step", ParamKind::Enum, "line_search", "how far to move");
  step.choices = {"line_search", "plain", "damped"};
  ParamSpec damping = makeParam("damping", ParamKind::Number, 0.1, "α for step `damped`");
  damping.min = 1e-6;
  damping.max = 1;
  ParamSpec momentum = makeParam("momentum", ParamKind::Number, 0.7,
                                 "heavy-ball term β for step `line_search` (0: off)");
  momentum.min = 0;
  momentum.max = 0.95;
  ParamSpec its = makeParam("max_iterations", ParamKind::Integer, 300, "maximal iterations");
  its.min = 0;
  its.max = kMaxIterations;
  ParamSpec tol = makeParam("tolerance", ParamKind::Number, 1e-4,
                            "stop when the largest proposed move < tolerance · L");
  tol.min = 0;
  ParamSpec loads = makeParam("loads", ParamKind::Json, nullptr,
                              "removed: link a Loads node to the `loads` input");
  loads.check = removedLoadsParam("1 per unit power-cell area");
  ParamSpec precondition = makeParam("precondition", ParamKind::Bool, true,
                                     "precondition moves by the local Hessian of Φ0 (line_search)");
  const ParamSpec::Use estimated = {"the estimated Φ0 (no `phi`)", [](const json& params) {
                                      return !params.contains("phi") || params["phi"].is_null();
                                    }};
  levels.usedOnlyWith = eval.usedOnlyWith = estimated;
  damping.usedOnlyWith = usedWithMode("step", {"damped"});
  momentum.usedOnlyWith = precondition.usedOnlyWith = usedWithMode("step", {"line_search"});
  t.params = {phi, levels, eval, step, damping, momentum, precondition, its, tol, loads};
  t.compute = compute;
  return t;
}

}  // namespace vaultgraph::nodes
