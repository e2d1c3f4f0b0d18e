// Number: a constant, the usual source of a parameter that several nodes share; with
// optional slider metadata (min, max, step).
#include "../builtin_nodes.hpp"
#include "slider.hpp"

namespace vaultgraph::nodes {

NodeType numberNode() {
  NodeType t;
  t.name = "Number";
  t.version = 1;
  t.summary = "A constant number, to share one parameter between several nodes.";
  t.doc =
      "Outputs its `value` param. Link it into any number or integer param (`\"inputs\": "
      "{\"nx\": \"n.value\"}`), or into a node's Number input; sweep or `--set` it to drive "
      "everything downstream. `min`, `max` and `step` describe a slider for hosts and the "
      "viewer; `value` must lie within [min, max].";
  t.outputs = {{"value", "Number", true, "the number"}};
  t.params = {makeParam("value", ParamKind::Number, 0.0, "the number")};
  for (ParamSpec& p : sliderParams(ParamKind::Number))
    t.params.push_back(std::move(p));
  t.checkParams = checkSlider;
  t.metrics = {makeMetric<NumberValue>("value", "value", "the number",
                                       [](const NumberValue& v) { return v.value; })};
  t.compute = [](ComputeContext& ctx) {
    ctx.setOutput("value", makeValue<NumberValue>(ctx.number("value")));
  };
  return t;
}

}  // namespace vaultgraph::nodes
