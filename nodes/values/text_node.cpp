// Text: a constant string, to drive string, enum and path params.
#include "../builtin_nodes.hpp"

namespace vaultgraph::nodes {

NodeType textNode() {
  NodeType t;
  t.name = "Text";
  t.version = 1;
  t.summary = "A constant string, to drive string, enum and path params.";
  t.doc =
      "Outputs its `value` param as a String. A linked enum param checks it against its "
      "choices, a linked path param checks that the file exists (relative to the graph file).";
  t.outputs = {{"value", "String", true, "the string"}};
  t.params = {makeParam("value", ParamKind::String, "", "the string")};
  t.compute = [](ComputeContext& ctx) {
    ctx.setOutput("value", makeValue<StringValue>(ctx.string("value")));
  };
  return t;
}

}  // namespace vaultgraph::nodes
