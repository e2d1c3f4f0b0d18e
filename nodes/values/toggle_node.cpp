// Toggle: a constant bool, to switch an option of several nodes at once.
#include "../builtin_nodes.hpp"

namespace vaultgraph::nodes {

NodeType toggleNode() {
  NodeType t;
  t.name = "Toggle";
  t.version = 1;
  t.summary = "A constant bool (a switch), to drive bool params.";
  t.doc = "Outputs its `value` param as a Bool, which drives bool params.";
  t.outputs = {{"value", "Bool", true, "the bool"}};
  t.params = {makeParam("value", ParamKind::Bool, false, "the bool")};
  t.metrics = {makeMetric<BoolValue>("value", "value", "1 when true, 0 when false",
                                     [](const BoolValue& v) { return v.value ? 1 : 0; })};
  t.compute = [](ComputeContext& ctx) {
    ctx.setOutput("value", makeValue<BoolValue>(ctx.flag("value")));
  };
  return t;
}

}  // namespace vaultgraph::nodes
