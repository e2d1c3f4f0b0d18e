// Math: arithmetic on numbers, for deriving one parameter from another inside a graph.
#include <cmath>
#include <stdexcept>

#include "builtin_nodes.hpp"

namespace vaultgraph::nodes {

namespace {
double apply(const std::string& op, double a, double b) {
  if (op == "add") return a + b;
  if (op == "sub") return a - b;
  if (op == "mul") return a * b;
  if (op == "div") {
    if (b == 0) throw std::runtime_error("division by zero");
    return a / b;
  }
  if (op == "pow") return std::pow(a, b);
  if (op == "min") return std::min(a, b);
  if (op == "max") return std::max(a, b);
  if (op == "neg") return -a;
  if (op == "abs") return std::fabs(a);
  if (op == "sqrt") {
    if (a < 0) throw std::runtime_error("square root of a negative number");
    return std::sqrt(a);
  }
  throw std::logic_error("unknown op " + op);
}
}  // namespace

NodeType mathNode() {
  NodeType t;
  t.name = "Math";
  t.version = 1;
  t.summary = "Arithmetic on two numbers: value = a OP b.";
  t.doc =
      "Binary ops (`add`, `sub`, `mul`, `div`, `pow`, `min`, `max`) use input `b` when it is "
      "connected, else param `b`. Unary ops (`neg`, `abs`, `sqrt`) ignore `b`. A division by "
      "zero, a square root of a negative number or a non-finite result is an error.";
  t.inputs = {{"a", "Number", true, "left operand"}, {"b", "Number", false, "right operand"}};
  t.outputs = {{"value", "Number", true, "the result"}};
  ParamSpec op = makeParam("op", ParamKind::Enum, "add", "the operation");
  op.choices = {"add", "sub", "mul", "div", "pow", "min", "max", "neg", "abs", "sqrt"};
  t.params = {
      op, makeParam("b", ParamKind::Number, 0.0, "right operand when input b is not connected")};
  t.metrics = {makeMetric<NumberValue>("value", "value", "the result",
                                       [](const NumberValue& v) { return v.value; })};
  t.compute = [](ComputeContext& ctx) {
    double a = ctx.input<NumberValue>("a").value;
    double b = ctx.hasInput("b") ? ctx.input<NumberValue>("b").value : ctx.number("b");
    double r = apply(ctx.string("op"), a, b);
    if (!std::isfinite(r)) throw std::runtime_error("result is not finite");
    ctx.setOutput("value", makeValue<NumberValue>(r));
  };
  return t;
}

}  // namespace vaultgraph::nodes
