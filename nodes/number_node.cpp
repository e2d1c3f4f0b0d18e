// Number: a constant, the usual source of a parameter that several nodes share.
#include "builtin_nodes.hpp"

namespace vaultgraph::nodes {

NodeType numberNode() {
  NodeType t;
  t.name = "Number";
  t.version = 1;
  t.summary = "A constant number, to share one parameter between several nodes.";
  t.doc = "Outputs its `value` param. Sweep or `--set` it to drive everything downstream.";
  t.outputs = {{"value", "Number", true, "the number"}};
  t.params = {makeParam("value", ParamKind::Number, 0.0, "the number")};
  t.metrics = {makeMetric<NumberValue>("value", "value", "the number",
                                       [](const NumberValue& v) { return v.value; })};
  t.compute = [](ComputeContext& ctx) {
    ctx.setOutput("value", makeValue<NumberValue>(ctx.number("value")));
  };
  return t;
}

}  // namespace vaultgraph::nodes
