// The small graphs that the session and `--set` harnesses drive: quick to evaluate, so that
// the fuzzer spends its time in request and assignment handling, not in geometry.
#pragma once

namespace vaultgraph::fuzz {

/// graphs/arithmetic.json, plus a point set and weights that are validated but never
/// evaluated by the harnesses' outputs (their params have structural checks).
constexpr const char* kFuzzGraph = R"({
  "vaultgraph": 1,
  "nodes": {
    "span": {"type": "Number", "params": {"value": 12.0}},
    "rise": {"type": "Number", "params": {"value": 3.0}},
    "ratio": {"type": "Math", "params": {"op": "div"},
              "inputs": {"a": "rise.value", "b": "span.value"}},
    "pts": {"type": "PointSet", "params": {"layout": "grid", "nx": 3, "ny": 3}},
    "w": {"type": "Weights", "params": {"mode": "stress_potential", "phi": "(x^2 + y^2)/2"},
          "inputs": {"points": "pts.points"}}
  },
  "outputs": {"rise_to_span": "ratio.value"}
})";

}  // namespace vaultgraph::fuzz
