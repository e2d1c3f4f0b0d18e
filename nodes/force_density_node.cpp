// ForceDensity: r_e = *1_e, the discrete Hodge star of every edge (paper Eq. 4, or the cotan
// form Eq. 5), and their summary. Positive = compression; tension is reported, not clamped.
#include "builtin_nodes.hpp"
#include "geometry/equilibrium/hodge_star.hpp"
#include "values.hpp"

namespace vaultgraph::nodes {

namespace g = geometry;

NodeType forceDensityNode() {
  NodeType t;
  t.name = "ForceDensity";
  t.version = 1;
  t.summary = "Force densities r_e = ⋆1_e from the power dual (Eq. 4 or Eq. 5) and their summary.";
  t.doc =
      "`formula` `eq4`: r_e = sgn((c_ijk − c_ijl)·e⊥) |c_ijk − c_ijl| / |e| from the dual edge; "
      "`eq5`: the cotan form from positions and weights (they agree to round-off). r_e ≥ 0 is "
      "compression; tension edges (r_e < −1e-12·max|r_e|: smaller magnitudes are round-off zeros) "
      "are counted in the summary. The summary (min, "
      "max, mean, median, negative count, histogram of `bins` bins) is over interior edges "
      "and is also published as the `summary` record (for sweeps and metrics).";
  t.inputs = {{"dual", "PowerDiagram", true, "the power diagram"}};
  t.outputs = {{"densities", "ForceDensities", true, "r_e per edge (shares the diagram)"},
               {"summary", "Record", true, "min, max, mean, median, negative, count, histogram"}};
  ParamSpec formula =
      makeParam("formula", ParamKind::Enum, "eq4", "Eq. 4 (dual edges) or Eq. 5 (cotan)");
  formula.choices = {"eq4", "eq5"};
  ParamSpec bins = makeParam("bins", ParamKind::Integer, 20, "histogram bins");
  bins.min = 1;
  bins.max = 1000;
  t.params = {formula, bins};
  using FD = ForceDensitiesValue;
  auto m = [](std::string name, std::string doc, auto f) {
    return makeMetric<FD>(std::move(name), "densities", std::move(doc), std::move(f));
  };
  t.metrics = {
      m("min", "smallest r_e over interior edges", [](const FD& v) { return v.summary.min; }),
      m("max", "largest r_e over interior edges", [](const FD& v) { return v.summary.max; }),
      m("mean", "mean r_e over interior edges", [](const FD& v) { return v.summary.mean; }),
      m("median", "median r_e over interior edges", [](const FD& v) { return v.summary.median; }),
      m("negative", "number of tension (r_e < -1e-12 max |r_e|) interior edges",
        [](const FD& v) { return v.summary.negative; }),
      m("count", "number of interior edges", [](const FD& v) { return v.summary.count; }),
  };
  t.compute = [](ComputeContext& ctx) {
    auto dual = ctx.inputShared<PowerDiagramValue>("dual");
    auto value = std::make_shared<ForceDensitiesValue>();
    value->dual = dual;
    value->densities = ctx.string("formula") == "eq4" ? g::hodge_star(dual->diagram)
                                                      : g::hodge_star_cotan(dual->diagram);
    value->summary =
        g::summarize_interior(value->densities, dual->diagram.topology, int(ctx.integer("bins")));
    ctx.setOutput("summary", makeValue<RecordValue>(summaryJson(value->summary)));
    ctx.setOutput("densities", value);
  };
  return t;
}

}  // namespace vaultgraph::nodes
