// Test-only node types (see test_nodes.hpp).
#include "test_nodes.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace vaultgraph::test {

std::atomic<int> spinSteps{0};
std::atomic<Graph*> spinCancelTarget{nullptr};

namespace {

struct OpaqueNumber final : Value {
  explicit OpaqueNumber(double v) : value(v) {}
  double value;
  static constexpr std::string_view kTypeName = "Number";
  std::string_view typeName() const override { return kTypeName; }
  std::size_t approxBytes() const override { return sizeof(*this); }
  std::optional<Hash64> contentHash() const override { return std::nullopt; }
  nlohmann::json toJson() const override { return value; }
};

double numberInput(const ComputeContext& ctx, std::string_view name) {
  ValuePtr v = ctx.inputValue(name);
  if (auto n = dynamic_cast<const NumberValue*>(v.get())) return n->value;
  if (auto o = dynamic_cast<const OpaqueNumber*>(v.get())) return o->value;
  throw std::runtime_error("not a number");
}

ParamSpec param(std::string name, ParamKind kind, nlohmann::json def) {
  ParamSpec p;
  p.name = std::move(name);
  p.kind = kind;
  p.defaultValue = std::move(def);
  p.doc = "a test param";
  return p;
}

ParamSpec numberParam(std::string name, double def) {
  return param(std::move(name), ParamKind::Number, def);
}

NodeType source() {
  NodeType t;
  t.name = "Source";
  t.summary = "A number from a param.";
  t.outputs = {{"value", "Number", true, "the number"}};
  ParamSpec value = numberParam("value", 0.0);
  value.min = -1e6;
  value.max = 1e6;
  ParamSpec mode = param("mode", ParamKind::Enum, "plain");
  mode.choices = {"plain", "fancy"};
  ParamSpec count = param("count", ParamKind::Integer, 1);
  count.min = 0;
  count.max = 100;
  ParamSpec spec;
  spec.name = "spec";
  spec.kind = ParamKind::Json;
  spec.check = [](const nlohmann::json& j) -> std::string {
    return j.is_object() ? "" : "must be an object";
  };
  t.params = {value, mode, count, spec};
  t.compute = [](ComputeContext& ctx) {
    ctx.setOutput("value", makeValue<NumberValue>(ctx.number("value")));
  };
  return t;
}

NodeType add() {
  NodeType t;
  t.name = "Add";
  t.summary = "a + b + offset.";
  t.inputs = {{"a", "Number", true, "left"}, {"b", "Number", false, "right"}};
  t.outputs = {{"sum", "Number", true, "the sum"}};
  t.params = {numberParam("offset", 0.0)};
  t.compute = [](ComputeContext& ctx) {
    double b = ctx.hasInput("b") ? numberInput(ctx, "b") : 0.0;
    ctx.setOutput("sum", makeValue<NumberValue>(numberInput(ctx, "a") + b + ctx.number("offset")));
  };
  return t;
}

NodeType floorNode() {
  NodeType t;
  t.name = "Floor";
  t.summary = "floor(x).";
  t.inputs = {{"x", "Number", true, "x"}};
  t.outputs = {{"value", "Number", true, "floor(x)"}};
  t.compute = [](ComputeContext& ctx) {
    ctx.setOutput("value", makeValue<NumberValue>(std::floor(numberInput(ctx, "x"))));
  };
  return t;
}

NodeType split() {
  NodeType t;
  t.name = "Split";
  t.summary = "Integer and fractional parts.";
  t.inputs = {{"x", "Number", true, "x"}};
  t.outputs = {{"int_part", "Number", true, "integer part"},
               {"frac_part", "Number", true, "fractional part"}};
  t.compute = [](ComputeContext& ctx) {
    double x = numberInput(ctx, "x");
    double ip = 0;
    double fp = std::modf(x, &ip);
    ctx.setOutput("int_part", makeValue<NumberValue>(ip));
    ctx.setOutput("frac_part", makeValue<NumberValue>(fp));
  };
  return t;
}

NodeType fail() {
  NodeType t;
  t.name = "Fail";
  t.summary = "Passes x through, or throws.";
  t.inputs = {{"x", "Number", true, "x"}};
  t.outputs = {{"value", "Number", true, "x"}};
  ParamSpec f = param("fail", ParamKind::Bool, true);
  t.params = {f};
  t.compute = [](ComputeContext& ctx) {
    if (ctx.flag("fail")) throw std::runtime_error("deliberate failure");
    ctx.setOutput("value", makeValue<NumberValue>(numberInput(ctx, "x")));
  };
  return t;
}

NodeType blob() {
  NodeType t;
  t.name = "Blob";
  t.summary = "A value of a given size.";
  t.outputs = {{"blob", "Blob", true, "the blob"}};
  ParamSpec bytes = param("bytes", ParamKind::Integer, 100);
  bytes.min = 0;
  ParamSpec tag = param("tag", ParamKind::Integer, 0);
  t.params = {bytes, tag};
  t.compute = [](ComputeContext& ctx) {
    ctx.setOutput("blob",
                  makeValue<BlobValue>(std::size_t(ctx.integer("bytes")), ctx.integer("tag")));
  };
  return t;
}

NodeType spin() {
  NodeType t;
  t.name = "Spin";
  t.summary = "A long compute that honours cancellation.";
  t.inputs = {{"x", "Number", true, "x"}};
  t.outputs = {{"value", "Number", true, "x"}};
  ParamSpec steps = param("steps", ParamKind::Integer, 10);
  steps.min = 1;
  ParamSpec cancelAt = param("cancel_at", ParamKind::Integer, -1);
  t.params = {steps, cancelAt};
  t.compute = [](ComputeContext& ctx) {
    const std::int64_t n = ctx.integer("steps");
    for (std::int64_t i = 0; i < n; ++i) {
      if (i == ctx.integer("cancel_at") && spinCancelTarget.load())
        spinCancelTarget.load()->cancel();
      ctx.throwIfCancelled();
      ++spinSteps;
      ctx.progress(double(i + 1) / double(n), "step");
    }
    ctx.setOutput("value", makeValue<NumberValue>(numberInput(ctx, "x")));
  };
  return t;
}

NodeType opaque() {
  NodeType t;
  t.name = "Opaque";
  t.summary = "x, as a value without a content hash.";
  t.inputs = {{"x", "Number", true, "x"}};
  t.outputs = {{"value", "Number", true, "x"}};
  t.compute = [](ComputeContext& ctx) {
    ctx.setOutput("value", makeValue<OpaqueNumber>(std::floor(numberInput(ctx, "x"))));
  };
  return t;
}

NodeType readFile() {
  NodeType t;
  t.name = "ReadFile";
  t.summary = "The bytes of a file.";
  t.outputs = {{"text", "String", true, "file content"}};
  ParamSpec file = param("file", ParamKind::Path, nullptr);
  file.required = true;
  t.params = {file};
  t.compute = [](ComputeContext& ctx) {
    std::ifstream in(ctx.path("file"), std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    ctx.setOutput("text", makeValue<StringValue>(s.str()));
  };
  return t;
}

// One output of each JSON-like type (and a Blob), for the param-link type rules; `list` is a
// number list param to link into.
NodeType values() {
  NodeType t;
  t.name = "Values";
  t.summary = "One value of each JSON-like type.";
  t.outputs = {{"flag", "Bool", true, "param flag"},        {"text", "String", true, "param text"},
               {"list", "NumberList", true, "param list"},  {"record", "Record", true, "{text}"},
               {"integer", "Integer", true, "param count"}, {"blob", "Blob", true, "a blob"}};
  ParamSpec flag = param("flag", ParamKind::Bool, false);
  ParamSpec text = param("text", ParamKind::String, "plain");
  ParamSpec list = param("list", ParamKind::NumberList, nlohmann::json::array());
  ParamSpec count = param("count", ParamKind::Integer, 3);
  ParamSpec locked = param("locked", ParamKind::Number, 0.0);
  locked.notLinkable = "it is a test of notLinkable";
  t.params = {flag, text, list, count, locked};
  t.compute = [](ComputeContext& ctx) {
    ctx.setOutput("flag", makeValue<BoolValue>(ctx.flag("flag")));
    ctx.setOutput("text", makeValue<StringValue>(ctx.string("text")));
    ctx.setOutput("list", makeValue<NumberListValue>(ctx.param("list").get<std::vector<double>>()));
    ctx.setOutput("record", makeValue<RecordValue>(nlohmann::json{{"text", ctx.string("text")}}));
    ctx.setOutput("integer", makeValue<IntegerValue>(ctx.integer("count")));
    ctx.setOutput("blob", makeValue<BlobValue>(10, 0));
  };
  return t;
}

}  // namespace

const Registry& testRegistry() {
  static const Registry registry = [] {
    Registry r;
    for (NodeType t : {source(), add(), floorNode(), split(), fail(), blob(), spin(), opaque(),
                       readFile(), values()})
      r.add(std::move(t));
    return r;
  }();
  return registry;
}

}  // namespace vaultgraph::test
