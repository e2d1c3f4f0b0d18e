// Progress of an iterating node (CIMCSmooth, ODTRemesh, HeightSolve's load fixed point) for
// hosts: the studio's progress bar and its cancel button. Each iteration stops the node when
// the host cancelled; progress goes out at most every 50 ms (a smoothing step of 5,000
// vertices takes ~2 ms: a push per step would flood the page), the first iteration always.
#pragma once

#include <algorithm>
#include <chrono>
#include <string>

#include "vaultgraph/engine/node_type.hpp"

namespace vaultgraph::nodes {

class IterationProgress {
 public:
  IterationProgress(const ComputeContext& ctx, int maxIterations)
      : ctx_(ctx), max_(std::max(maxIterations, 1)) {}

  /// Iteration `iteration` (0 = the start) of at most maxIterations; `detail` is appended to
  /// the message ("iteration 12 of at most 35, spread 0.013"). Throws Cancelled.
  void operator()(int iteration, const std::string& detail = {}) {
    ctx_.throwIfCancelled();
    const auto now = std::chrono::steady_clock::now();
    if (reported_ && now - last_ < std::chrono::milliseconds(50)) return;
    reported_ = true;
    last_ = now;
    ctx_.progress(std::min(1.0, double(iteration) / max_),
                  "iteration " + std::to_string(iteration) + " of at most " + std::to_string(max_) +
                      (detail.empty() ? "" : ", " + detail));
  }

 private:
  const ComputeContext& ctx_;
  int max_;
  bool reported_ = false;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace vaultgraph::nodes
