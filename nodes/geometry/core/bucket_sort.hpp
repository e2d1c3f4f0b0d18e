// Counting sort of (key, value) pairs into compressed lists (CSR): the building block of the
// per-vertex and per-column lists that sparse and mesh code fill from unordered pairs.
#pragma once

#include <vector>

namespace vaultgraph::geometry {

/// The values grouped by key, stable: key k's values are out[start[k] .. start[k + 1]) in
/// their input order. keys: the number of distinct keys (each key in [0, keys)).
inline void bucket_sort(int keys, const std::vector<int>& key, const std::vector<int>& value,
                        std::vector<int>& start, std::vector<int>& out) {
  start.assign(keys + 1, 0);
  for (int k : key)
    ++start[k + 1];
  for (int k = 0; k < keys; ++k)
    start[k + 1] += start[k];
  out.resize(key.size());
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (std::size_t e = 0; e < key.size(); ++e)
    out[fill[key[e]]++] = value[e];
}

}  // namespace vaultgraph::geometry
