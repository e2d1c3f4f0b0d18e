// Weights: one power weight per point (the paper's design variables), from a constant, a
// list, random values, an expression w(x, y) or a stress potential Phi (Eq. 10), plus the
// paper's edits (Sec. 5): Gaussian bumps and offsets along feature polylines.
#include <stdexcept>

#include "builtin_nodes.hpp"
#include "geometry/input/boundary_segments.hpp"
#include "geometry/input/expression.hpp"
#include "geometry/input/weights.hpp"
#include "node_params.hpp"
#include "values.hpp"

namespace vaultgraph::nodes {

namespace g = geometry;
using nlohmann::json;

namespace {

std::string checkBumps(const json& v) {
  if (!v.is_array())
    return "must be a list of {\"vertex\": I | \"point\": [x, y], \"dw\": D, \"sigma\": S}";
  for (std::size_t k = 0; k < v.size(); ++k) {
    const json& b = v[k];
    const std::string at = "bump " + std::to_string(k) + ": ";
    if (!b.is_object()) return at + "must be an object";
    if (b.contains("vertex") == b.contains("point"))
      return at + "needs exactly one of vertex, point";
    if (b.contains("vertex") && !b["vertex"].is_number_integer())
      return at + "vertex must be an integer";
    if (b.contains("point") && !checkPointList(json::array({b["point"]})).empty())
      return at + "point must be [x, y]";
    if (!b.contains("dw") || !b["dw"].is_number()) return at + "needs a number dw";
    if (!b.contains("sigma") || !b["sigma"].is_number() || b["sigma"].get<double>() <= 0)
      return at + "needs a positive number sigma";
  }
  return "";
}

std::string checkFeatures(const json& v) {
  if (!v.is_array())
    return "must be a list of {\"polyline\": [[x, y], ...], \"distance\": D, \"offset\": O}";
  for (std::size_t k = 0; k < v.size(); ++k) {
    const json& f = v[k];
    const std::string at = "feature " + std::to_string(k) + ": ";
    if (!f.is_object() || !f.contains("polyline")) return at + "needs a polyline";
    if (std::string e = checkPointList(f["polyline"]); !e.empty()) return at + "polyline " + e;
    if (f["polyline"].size() < 2) return at + "polyline needs at least 2 points";
    if (!f.contains("distance") || !f["distance"].is_number() || f["distance"].get<double>() <= 0)
      return at + "needs a positive number distance";
    if (!f.contains("offset") || !f["offset"].is_number()) return at + "needs a number offset";
  }
  return "";
}

void compute(ComputeContext& ctx) {
  auto points = ctx.inputShared<PointSetValue>("points");
  const g::PointSet& ps = points->points;
  const std::size_t n = ps.points.size();
  const std::string mode = ctx.string("mode");
  g::VertexData<double> w;
  if (mode == "constant") {
    w = g::constant_weights(n, ctx.number("value"));
  } else if (mode == "list") {
    if (!ctx.hasParam("values")) throw std::runtime_error("mode 'list' needs param 'values'");
    w = ctx.param("values").get<std::vector<double>>();
    if (w.size() != n)
      throw std::runtime_error("values has " + std::to_string(w.size()) + " weights for " +
                               std::to_string(n) + " points");
  } else if (mode == "random") {
    const auto range = ctx.param("range").get<std::vector<double>>();
    w = g::random_weights(n, range[0], range[1], std::uint64_t(ctx.integer("seed")));
  } else if (mode == "expression") {
    if (!ctx.hasParam("expression"))
      throw std::runtime_error("mode 'expression' needs param 'expression'");
    w = g::expression_weights(ps.points, g::Expression(ctx.string("expression")));
  } else {  // stress_potential: w = x^2 + y^2 - 2 Phi (Eq. 10)
    if (!ctx.hasParam("phi")) throw std::runtime_error("mode 'stress_potential' needs param 'phi'");
    w = g::stress_potential_weights(ps.points, g::Expression(ctx.string("phi")));
  }
  if (ctx.hasParam("bumps"))
    for (const json& b : ctx.param("bumps")) {
      g::Point2 center;
      if (b.contains("vertex")) {
        const int v = b["vertex"];
        if (v < 0 || v >= int(n))
          throw std::runtime_error("bump vertex " + std::to_string(v) + " does not exist (" +
                                   std::to_string(n) + " points)");
        center = ps.points[v];
      } else {
        center = g::Point2(b["point"][0].get<double>(), b["point"][1].get<double>());
      }
      w = g::gaussian_bump(ps.points, std::move(w), center, b["dw"], b["sigma"]);
    }
  if (ctx.hasParam("features"))
    for (const json& f : ctx.param("features"))
      w = g::feature_offset(ps.points, std::move(w), {pointsFromJson(f["polyline"], "polyline")},
                            f["distance"], f["offset"]);
  if (ctx.flag("close_segments")) w = g::close_segments(ps, std::move(w));
  g::validate_weights(w, n);
  auto value = std::make_shared<WeightsValue>();
  value->points = points;
  value->weights = std::move(w);
  ctx.setOutput("weights", value);
}

}  // namespace

NodeType weightsNode() {
  NodeType t;
  t.name = "Weights";
  t.version = 1;
  t.summary =
      "One power weight per point: constant, list, random, expression or stress potential, plus "
      "edits.";
  t.doc =
      "`mode`: `constant` (`value`), `list` (`values`, one per point), `random` (uniform in "
      "`range`, `seed`), `expression` (w(x, y) in `expression`) or `stress_potential` (Φ(x, y) "
      "in `phi`; w = x² + y² − 2Φ, paper Eq. 10, so the lifted heights are Φ). Expressions use "
      "muparser syntax (`x^2 + 5*y^2 + x*y`, `sin`, `exp`, `pi`). A param of another mode "
      "(say `phi` with `constant`) is an error.\n\n"
      "Edits (paper Sec. 5), applied in order: `bumps` add Δw·exp(−|p − p*|²/σ) around a "
      "vertex or a point; `features` add `offset` to the weights of points within `distance` "
      "of a polyline (sharp features, Fig. 11). Finally `close_segments` moves the weights of "
      "the unsupported vertices of every boundary segment onto the plane through the lifted "
      "supported ends, with the dual vertex fitted by least squares to the current weights, "
      "so that the segment's power cells close at one dual vertex (Sec. 3.4).";
  t.inputs = {{"points", "PointSet", true, "the sites"}};
  t.outputs = {{"weights", "Weights", true, "one weight per point (shares the points)"}};
  ParamSpec mode = makeParam("mode", ParamKind::Enum, "constant", "how the weights are made");
  mode.choices = {"constant", "list", "random", "expression", "stress_potential"};
  ParamSpec values =
      makeParam("values", ParamKind::NumberList, nullptr, "one weight per point (list)");
  ParamSpec range = makeParam("range", ParamKind::NumberList, json::array({0.0, 0.01}),
                              "[lo, hi] of uniform random weights (random)");
  range.check = [](const json& v) -> std::string {
    return v.size() == 2 && v[0].get<double>() <= v[1].get<double>()
               ? ""
               : "must be [lo, hi] with lo <= hi";
  };
  ParamSpec seed = makeParam("seed", ParamKind::Integer, 1, "random seed (random)");
  seed.min = 0;
  ParamSpec expression =
      makeParam("expression", ParamKind::String, nullptr, "w(x, y) (expression)");
  expression.check = checkExpression;
  ParamSpec phi =
      makeParam("phi", ParamKind::String, nullptr, "stress potential Φ(x, y) (stress_potential)");
  phi.check = checkExpression;
  ParamSpec bumps =
      makeParam("bumps", ParamKind::Json, nullptr,
                "[{\"vertex\": I | \"point\": [x, y], \"dw\": Δw, \"sigma\": σ}, ...]");
  bumps.check = checkBumps;
  ParamSpec features =
      makeParam("features", ParamKind::Json, nullptr,
                "[{\"polyline\": [[x, y], ...], \"distance\": d, \"offset\": o}, ...]");
  features.check = checkFeatures;
  ParamSpec value = makeParam("value", ParamKind::Number, 0.0, "the weight (constant)");
  value.usedOnlyWith = usedWithMode("mode", {"constant"});
  values.usedOnlyWith = usedWithMode("mode", {"list"});
  range.usedOnlyWith = seed.usedOnlyWith = usedWithMode("mode", {"random"});
  expression.usedOnlyWith = usedWithMode("mode", {"expression"});
  phi.usedOnlyWith = usedWithMode("mode", {"stress_potential"});
  t.params = {mode,
              value,
              values,
              range,
              seed,
              expression,
              phi,
              bumps,
              features,
              makeParam("close_segments", ParamKind::Bool, true,
                        "move unsupported segment weights so their cells close (Sec. 3.4)")};
  t.compute = compute;
  return t;
}

}  // namespace vaultgraph::nodes
