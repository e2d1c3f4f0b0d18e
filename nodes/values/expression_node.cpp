// Expression: a formula over any number of named Number inputs ("span/5 + a*b" with inputs
// span, a, b), for deriving one parameter from others inside a graph.
#include "../builtin_nodes.hpp"
#include "geometry/core/types.hpp"
#include "geometry/input/formula.hpp"

namespace vaultgraph::nodes {

NodeType expressionNode() {
  NodeType t;
  t.name = "Expression";
  t.version = 1;
  t.summary = "A muparser formula over named Number inputs: value = f(span, a, b, ...).";
  t.doc =
      "Each input names a variable of `expression` (`\"inputs\": {\"span\": \"s.value\", \"a\": "
      "\"a.value\"}`, `\"expression\": \"span/5 + a*b\"`). muparser syntax: `+ - * / ^`, "
      "`sqrt`, `sin`, `exp`, `rint`, `min`, `max`, `_pi`, `_e`, `a < b ? x : y`. A syntax error is "
      "reported when the graph loads, a variable without an input (or an input the formula "
      "cannot name) or a non-finite result when the node runs; both are located at the formula.";
  t.moreInputs = PortSpec{"VARIABLE", "Number", false, "a variable of the formula, by name"};
  t.outputs = {{"value", "Number", true, "the result"}};
  ParamSpec expression = makeParam("expression", ParamKind::String, nullptr,
                                   "the formula, in the names of the inputs");
  expression.required = true;
  expression.check = [](const nlohmann::json& v) {
    return geometry::Formula::syntaxProblem(v.get<std::string>());
  };
  t.params = {expression};
  t.metrics = {makeMetric<NumberValue>("value", "value", "the result",
                                       [](const NumberValue& v) { return v.value; })};
  t.compute = [](ComputeContext& ctx) {
    std::vector<std::string> names;
    std::vector<double> values;
    for (const auto& [name, value] : ctx.moreInputs()) {
      names.push_back(name);
      values.push_back(dynamic_cast<const NumberValue&>(*value).value);
    }
    try {
      geometry::Formula f(ctx.string("expression"), names);
      ctx.setOutput("value", makeValue<NumberValue>(f(values)));
    } catch (const geometry::GeometryError& e) {
      throw ParamError("expression", e.what());
    }
  };
  return t;
}

}  // namespace vaultgraph::nodes
