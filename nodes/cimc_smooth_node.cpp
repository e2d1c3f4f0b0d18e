// CIMCSmooth: smoothing towards constant isotropic mean curvature (paper Sec. 4.2, Eqs. 6-8):
// Newton updates of the interior weights so that 2 F_i = A_i H, the regular triangulation
// recomputed after every iteration.
#include <cmath>
#include <string>

#include "builtin_nodes.hpp"
#include "geometry/processing/cimc_smooth.hpp"
#include "iteration_progress.hpp"
#include "loads/loads_params.hpp"
#include "loads/loads_value.hpp"
#include "processing_params.hpp"
#include "values.hpp"

namespace vaultgraph::nodes {

namespace g = geometry;
using nlohmann::json;

namespace {

json finite(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

/// 2F_i/A_i: loads (kN) over power-cell areas (kN^2, docs/conventions.md).
json cimcUnits() {
  return {{"H", "1/kN"},          {"initial_spread", "1/kN"},
          {"spread", "1/kN"},     {"spread_reduction", "1"},
          {"log.spread", "1/kN"}, {"log.max_deviation", "1/kN"},
          {"log.merit", "kN^4"},  // sum (4 A_i - 8 F_i / H)^2
          {"log.lambda", "1"}};
}

void compute(ComputeContext& ctx) {
  const auto& in = ctx.input<TriangulationValue>("triangulation");
  const g::PowerDiagram d = g::power_dual(in.triangulation);
  // without a loads input: 1 at every free vertex (the paper's loads of Sec. 4.2)
  g::LoadModel unit{{g::LoadCase{}}};
  unit.cases[0].per_vertex = g::ScalarField::of(1.0);
  const g::VertexData<double> F = fixedLoadsOn(
      ctx.hasInput("loads") ? ctx.input<LoadsValue>("loads").model : unit, d, "input loads");
  g::CimcOptions o;
  if (ctx.hasParam("H")) o.H = ctx.number("H");
  o.iterations = int(ctx.integer("iterations"));
  o.tolerance = ctx.number("tolerance");
  o.lambda = ctx.number("lambda");
  o.keep_topology = ctx.flag("keep_topology");
  o.repair_hidden = ctx.flag("repair_hidden");
  IterationProgress progress(ctx, o.iterations);
  o.on_iteration = [&progress](const g::CimcIteration& L) {
    progress(L.iteration, "spread " + std::to_string(L.spread));
  };
  g::CimcResult r = g::cimc_smooth(in.triangulation, F, o);
  json its = json::array();
  for (const g::CimcIteration& L : r.log)
    its.push_back({{"iteration", L.iteration},
                   {"spread", L.spread},
                   {"max_deviation", finite(L.max_deviation)},
                   {"merit", L.merit},
                   {"flips", L.flips},
                   {"hidden", L.hidden},
                   {"repaired", L.repaired},
                   {"lambda", L.lambda},
                   {"trials", L.trials}});
  const double s0 = r.log.front().spread, s1 = r.log.back().spread;
  auto out = std::make_shared<TriangulationValue>();
  out->triangulation = std::move(r.triangulation);
  ctx.setOutput("triangulation", out);
  ctx.setOutput("log", std::make_shared<RecordValue>(
                           json{{"H", r.H},
                                {"converged", r.converged},
                                {"initial_spread", s0},
                                {"spread", s1},
                                {"iterations", int(r.log.size()) - 1},
                                {"spread_reduction", s1 > 0 ? json(s0 / s1) : json(nullptr)},
                                {"log", its},
                                {"units", cimcUnits()}}));
}

}  // namespace

NodeType cimcSmoothNode() {
  NodeType t;
  t.name = "CIMCSmooth";
  t.version = 1;
  t.summary = "Smoothing towards constant isotropic mean curvature 2F_i = A_i H (Sec. 4.2).";
  t.doc =
      "Newton updates of the interior weights (paper Eq. 8) so that every free vertex meets "
      "2 F_i = A_i H (Eq. 6, A_i the power-cell area); boundary weights stay fixed and the "
      "regular triangulation and its dual are recomputed after every iteration. `H` defaults "
      "to the median of 2F_i/A_i on the input. The `loads` input (a Loads node) is evaluated "
      "once on the input's plan (heights 0) and then held fixed; without it every free vertex "
      "carries 1 (a Loads node in mode per_vertex).\n\n"
      "Damping: a step λ·Δw is kept only if it lowers Σ(4A_i − 8F_i/H)²; otherwise λ is "
      "halved (down to 1/1024), and after a kept step it doubles again (≤ 1). Hidden vertices "
      "(`repair_hidden`) get the weight that puts their lifted point just below the lifted "
      "triangle containing them. `keep_topology` halves λ until no edge changes. The log "
      "lists per iteration the spread (standard deviation) and max |2F_i/A_i − H|, flips, "
      "hidden vertices and λ.";
  t.inputs = {{"triangulation", "Triangulation", true, "a regular triangulation"},
              {"loads", "Loads", false, "fixed vertical loads F_i (default: 1 per free vertex)"}};
  t.outputs = {{"triangulation", "Triangulation", true, "the smoothed regular triangulation"},
               {"log", "Record", true, "per-iteration log"}};
  ParamSpec loads = makeParam("loads", ParamKind::Json, nullptr,
                              "removed: link a Loads node to the `loads` input");
  loads.check = removedLoadsParam("1 at every free vertex");
  ParamSpec H = makeParam("H", ParamKind::Number, nullptr,
                          "curvature constant (default: median of 2F_i/A_i)");
  H.min = 0;
  ParamSpec it = makeParam("iterations", ParamKind::Integer, 35, "maximal iterations");
  it.min = 0;
  it.max = kMaxIterations;
  ParamSpec tol = makeParam("tolerance", ParamKind::Number, 1e-6,
                            "stop when max |2F_i/A_i − H| <= tolerance · H");
  tol.min = 0;
  ParamSpec lambda = makeParam("lambda", ParamKind::Number, 1.0, "initial damping λ");
  lambda.min = 1.0 / 1024;
  lambda.max = 1;
  t.params = {loads,
              H,
              it,
              tol,
              lambda,
              makeParam("keep_topology", ParamKind::Bool, false, "reduce λ until no edge flips"),
              makeParam("repair_hidden", ParamKind::Bool, true,
                        "reset hidden vertices onto their lifted triangle")};
  t.compute = compute;
  // sweep metrics (`--metric s=cimc.log:spread`), read from the log record
  auto field = [](std::string name, std::string doc) {
    return makeMetric<RecordValue>(name, "log", std::move(doc), [name](const RecordValue& v) {
      const json& x = v.value.at(name);
      return x.is_number() ? x.get<double>() : std::nan("");
    });
  };
  MetricSpec iterations = field("iterations", "iterations run");
  iterations.integer = true;
  t.metrics = {field("spread", "final spread (standard deviation) of 2F_i/A_i over free vertices"),
               field("initial_spread", "spread of 2F_i/A_i before smoothing"),
               field("spread_reduction", "initial spread / final spread"), iterations,
               field("H", "the curvature constant used")};
  return t;
}

}  // namespace vaultgraph::nodes
