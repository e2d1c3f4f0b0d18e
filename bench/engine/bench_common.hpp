// What the engine benchmarks share: the trivial node type they chain (Inc: x + offset) and
// the timing helpers (seconds since a time point, the median of the runs).
#pragma once

#include <algorithm>
#include <chrono>
#include <vector>

#include "vaultgraph/engine.hpp"

namespace vaultgraph::bench {

using Clock = std::chrono::steady_clock;

inline NodeType incNode() {
  NodeType t;
  t.name = "Inc";
  t.summary = "x + offset (x = 0 when unconnected).";
  t.inputs = {{"x", "Number", false, "x"}};
  t.outputs = {{"value", "Number", true, "x + offset"}};
  ParamSpec offset;
  offset.name = "offset";
  offset.kind = ParamKind::Number;
  offset.defaultValue = 1.0;
  t.params = {offset};
  t.compute = [](ComputeContext& ctx) {
    double x = ctx.hasInput("x") ? ctx.input<NumberValue>("x").value : 0.0;
    ctx.setOutput("value", makeValue<NumberValue>(x + ctx.number("offset")));
  };
  return t;
}

inline double seconds(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace vaultgraph::bench
