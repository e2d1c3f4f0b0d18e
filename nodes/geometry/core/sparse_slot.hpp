// The position of entry (r, c) in a compressed column-major sparse matrix's value array: for
// filling a matrix whose pattern is fixed once (KKT systems re-factorized with new values).
#pragma once

#include <Eigen/Sparse>
#include <algorithm>
#include <string>

#include "geometry/core/types.hpp"

namespace vaultgraph::geometry {

/// Throws GeometryError (naming `who`) when (r, c) is not in M's pattern.
inline int sparse_slot(const Eigen::SparseMatrix<double>& M, int r, int c, const char* who) {
  const int* inner = M.innerIndexPtr();
  const int b = M.outerIndexPtr()[c], e = M.outerIndexPtr()[c + 1];
  const int* it = std::lower_bound(inner + b, inner + e, r);
  if (it == inner + e || *it != r)
    throw GeometryError(std::string(who) + ": pattern entry missing");
  return int(it - inner);
}

}  // namespace vaultgraph::geometry
