// NumberList: a list of numbers, given inline or as an evenly spaced range, to drive number
// list params (HeightSolve's loads, support heights).
#include <numeric>

#include "../builtin_nodes.hpp"

namespace vaultgraph::nodes {

namespace {
/// `count` numbers from `start` to `stop`, both included: x_k = start + k (stop - start) /
/// (count - 1), k = 0 .. count - 1 (the last is `stop` exactly); count 1 gives [start].
std::vector<double> evenRange(double start, double stop, std::int64_t count) {
  std::vector<double> x(static_cast<std::size_t>(count));
  for (std::int64_t k = 0; k < count; ++k)
    x[std::size_t(k)] = count == 1 ? start : start + (stop - start) * double(k) / double(count - 1);
  if (count > 1) x.back() = stop;
  return x;
}
}  // namespace

inline constexpr int kMaxListCount = 10000000;

NodeType numberListNode() {
  NodeType t;
  t.name = "NumberList";
  t.version = 1;
  t.summary = "A list of numbers, inline (`values`) or evenly spaced (`start`, `stop`, `count`).";
  t.doc =
      "With `mode` 'values' outputs `values`; with `mode` 'range' outputs `count` numbers from "
      "`start` to `stop`, both included (x_k = start + k (stop − start)/(count − 1); count 1 "
      "gives [start]).";
  t.outputs = {{"values", "NumberList", true, "the numbers"}};
  ParamSpec mode = makeParam("mode", ParamKind::Enum, "values", "inline list or range");
  mode.choices = {"values", "range"};
  ParamSpec values = makeParam("values", ParamKind::NumberList, nlohmann::json::array(),
                               "the numbers (mode 'values')");
  values.usedOnlyWith = usedWithMode("mode", {"values"});
  ParamSpec start = makeParam("start", ParamKind::Number, 0.0, "first number (mode 'range')");
  ParamSpec stop = makeParam("stop", ParamKind::Number, 1.0, "last number (mode 'range')");
  ParamSpec count = makeParam("count", ParamKind::Integer, 5, "how many numbers (mode 'range')");
  count.min = 1;
  count.max = kMaxListCount;
  for (ParamSpec* p : {&start, &stop, &count})
    p->usedOnlyWith = usedWithMode("mode", {"range"});
  t.params = {mode, values, start, stop, count};
  t.metrics = {
      makeMetric<NumberListValue>("count", "values", "how many numbers",
                                  [](const NumberListValue& v) { return v.values.size(); }),
      makeMetric<NumberListValue>("sum", "values", "their sum", [](const NumberListValue& v) {
        return std::accumulate(v.values.begin(), v.values.end(), 0.0);
      })};
  t.compute = [](ComputeContext& ctx) {
    std::vector<double> x =
        ctx.string("mode") == "values"
            ? ctx.param("values").get<std::vector<double>>()
            : evenRange(ctx.number("start"), ctx.number("stop"), ctx.integer("count"));
    ctx.setOutput("values", makeValue<NumberListValue>(std::move(x)));
  };
  return t;
}

}  // namespace vaultgraph::nodes
