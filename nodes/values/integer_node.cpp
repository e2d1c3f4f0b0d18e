// Integer: a constant integer (lattice columns, iteration counts), with optional slider
// metadata (min, max, step).
#include "../builtin_nodes.hpp"
#include "slider.hpp"

namespace vaultgraph::nodes {

NodeType integerNode() {
  NodeType t;
  t.name = "Integer";
  t.version = 1;
  t.summary = "A constant integer, to share a count between several nodes.";
  t.doc =
      "Outputs its `value` param as an Integer, which drives integer and number params "
      "(`\"inputs\": {\"nx\": \"cols.value\"}`). `min`, `max` and `step` describe a slider; "
      "`value` must lie within [min, max].";
  t.outputs = {{"value", "Integer", true, "the integer"}};
  t.params = {makeParam("value", ParamKind::Integer, 0, "the integer")};
  t.params[0].min = -2147483648.0;  // it feeds int params: no silent narrowing
  t.params[0].max = 2147483647.0;
  for (ParamSpec& p : sliderParams(ParamKind::Integer))
    t.params.push_back(std::move(p));
  t.checkParams = checkSlider;
  t.metrics = {makeMetric<IntegerValue>("value", "value", "the integer",
                                        [](const IntegerValue& v) { return v.value; })};
  t.compute = [](ComputeContext& ctx) {
    ctx.setOutput("value", makeValue<IntegerValue>(ctx.integer("value")));
  };
  return t;
}

}  // namespace vaultgraph::nodes
