// Height solvers kept between evaluations of HeightSolve (issue 3: "reuse the symbolic
// analysis while the connectivity is unchanged").
//
// A re-evaluation whose connectivity and supports are unchanged (same edges, same fixed
// vertices) reuses the kept solver's pattern and, on the direct path, its symbolic analysis
// (AMD ordering + elimination tree): only the numeric factorization runs. When the force
// densities are unchanged too (only the loads changed), the factorization or multigrid
// hierarchy is reused whole and only the solve runs. Results do not depend on what was kept:
// the direct path's refactorization is the same arithmetic as a fresh one, and the multigrid
// CG always starts from zero here.
//
// Process-wide, thread-safe: a solver serves one evaluation at a time (a concurrent one on
// the same pattern builds its own and keeps it too). At most kMaxSolvers are kept, and only while
// their bytes fit kBudgetBytes; the least recently used go first.
#pragma once

#include <cstddef>
#include <memory>
#include <mutex>
#include <vector>

#include "geometry/equilibrium/height_solve.hpp"

namespace vaultgraph::nodes {

class HeightSolverPool {
 public:
  static constexpr std::size_t kMaxSolvers = 4;
  static constexpr std::size_t kBudgetBytes = std::size_t(768) << 20;

  /// What an acquire() could reuse.
  enum class Reuse { none, pattern, factorization };

  /// A solver factorized for (topo, fixed, r), held exclusively until destroyed.
  class Lease {
   public:
    Reuse reuse() const { return reuse_; }
    Lease() = default;
    Lease(Lease&& other) noexcept;
    Lease& operator=(Lease&&) = delete;
    ~Lease();
    const geometry::HeightSolver& solver() const { return *solver_; }

   private:
    friend class HeightSolverPool;
    HeightSolverPool* pool_ = nullptr;
    std::shared_ptr<geometry::HeightSolver> solver_;
    Reuse reuse_ = Reuse::none;
  };

  static HeightSolverPool& instance();

  /// Finds a kept solver with this pattern (refactorizing it when r differs) or builds one.
  Lease acquire(const geometry::MeshTopology& topo, const geometry::VertexData<bool>& fixed,
                const geometry::EdgeData<double>& r,
                const geometry::HeightSolverOptions& options = {});

  /// Drops every kept solver that is not in use.
  void clear();

 private:
  struct Entry {
    std::shared_ptr<geometry::HeightSolver> solver;
    geometry::HeightSolverOptions options;  // what it was built with (part of the match)
    bool in_use = false;                    // leased to an evaluation
    std::size_t bytes = 0;
    long last_use = 0;
  };
  void trim();  // with mutex_ held
  void release(const geometry::HeightSolver* solver);
  void drop(const geometry::HeightSolver* solver);

  mutable std::mutex mutex_;
  std::vector<Entry> entries_;
  long clock_ = 0;
};

}  // namespace vaultgraph::nodes
