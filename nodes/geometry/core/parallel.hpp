// Deterministic data-parallel loops (oneTBB) for the large linear-algebra kernels.
//
// Work is cut into chunks of a fixed size that does not depend on the number of threads, and
// reductions add the per-chunk partial results in chunk order. So a result is the same bytes
// on 1 core or 64, inside a sweep's 1-thread arena or in the CLI's full one; only the wall
// time changes. Below one chunk everything runs inline on the calling thread.
#pragma once

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <type_traits>
#include <vector>

namespace vaultgraph::geometry {

/// Elements per chunk of the vector kernels (a few pages of doubles: large enough that the
/// scheduling cost vanishes, small enough for two threads to balance at 1e5 unknowns).
constexpr int kParallelChunk = 8192;

/// Calls body(begin, end) on consecutive chunks [begin, end) of [0, n), in parallel.
template <class Body>
void parallel_chunks(int n, int chunk, const Body& body) {
  if (n <= chunk) {
    if (n > 0) body(0, n);
    return;
  }
  const int chunks = (n + chunk - 1) / chunk;
  tbb::parallel_for(tbb::blocked_range<int>(0, chunks, 1), [&](const tbb::blocked_range<int>& r) {
    for (int c = r.begin(); c != r.end(); ++c)
      body(c * chunk, std::min(n, (c + 1) * chunk));
  });
}

/// partial(begin, end) of every kParallelChunk-sized chunk of [0, n), in chunk order (T: what
/// partial returns; combine the results in this order for a deterministic reduction).
template <class Partial, class T = std::invoke_result_t<Partial, int, int>>
std::vector<T> chunk_partials(int n, const Partial& partial) {
  const int chunks = (n + kParallelChunk - 1) / kParallelChunk;
  std::vector<T> out(chunks);
  parallel_chunks(chunks, 1, [&](int c0, int c1) {
    for (int c = c0; c < c1; ++c)
      out[c] = partial(c * kParallelChunk, std::min(n, (c + 1) * kParallelChunk));
  });
  return out;
}

/// Sum of the chunks' partial(begin, end), added in chunk order (deterministic).
template <class Partial>
double parallel_sum(int n, const Partial& partial) {
  if (n <= kParallelChunk) return n > 0 ? partial(0, n) : 0.0;
  double s = 0;
  for (double v : chunk_partials(n, partial))
    s += v;
  return s;
}

/// Max of the chunks' partial(begin, end) (order-independent, hence deterministic).
template <class Partial>
double parallel_max(int n, const Partial& partial) {
  if (n <= kParallelChunk) return n > 0 ? partial(0, n) : 0.0;
  const std::vector<double> m = chunk_partials(n, partial);
  return *std::max_element(m.begin(), m.end());
}

}  // namespace vaultgraph::geometry
