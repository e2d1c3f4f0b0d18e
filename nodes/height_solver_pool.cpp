// HeightSolverPool (see height_solver_pool.hpp).
#include "height_solver_pool.hpp"

#include <algorithm>

#include "qp_editor_pool.hpp"
#include "vaultgraph/vaultgraph.hpp"

namespace vaultgraph::nodes {

namespace g = vaultgraph::geometry;

HeightSolverPool& HeightSolverPool::instance() {
  static HeightSolverPool pool;
  return pool;
}

HeightSolverPool::Lease::Lease(Lease&& other) noexcept
    : pool_(other.pool_), solver_(std::move(other.solver_)), reuse_(other.reuse_) {
  other.pool_ = nullptr;
}

HeightSolverPool::Lease::~Lease() {
  if (pool_ && solver_) pool_->release(solver_.get());
}

void HeightSolverPool::release(const g::HeightSolver* solver) {
  std::lock_guard<std::mutex> pool(mutex_);
  for (Entry& e : entries_)
    if (e.solver.get() == solver) e.in_use = false;
  trim();
}

void HeightSolverPool::drop(const g::HeightSolver* solver) {
  std::lock_guard<std::mutex> pool(mutex_);
  entries_.erase(std::remove_if(entries_.begin(), entries_.end(),
                                [&](const Entry& e) { return e.solver.get() == solver; }),
                 entries_.end());
}

HeightSolverPool::Lease HeightSolverPool::acquire(const g::MeshTopology& topo,
                                                  const g::VertexData<bool>& fixed,
                                                  const g::EdgeData<double>& r,
                                                  const g::HeightSolverOptions& options) {
  Lease lease;
  {
    std::lock_guard<std::mutex> pool(mutex_);
    for (Entry& e : entries_) {
      if (e.in_use || !(e.options == options) || !e.solver->same_pattern(topo, fixed)) continue;
      e.in_use = true;
      e.last_use = ++clock_;
      lease.solver_ = e.solver;
      lease.pool_ = this;
      break;
    }
  }
  if (lease.solver_) {
    lease.solver_->reset_warm_start();
    if (lease.solver_->factorized_for(r)) {
      lease.reuse_ = Reuse::factorization;
      return lease;
    }
    try {
      lease.solver_->factorize(r);
    } catch (...) {  // a failed factorization leaves the solver unusable: forget it
      drop(lease.solver_.get());
      throw;
    }
    std::lock_guard<std::mutex> pool(mutex_);
    lease.reuse_ = Reuse::pattern;
    for (Entry& e : entries_)
      if (e.solver == lease.solver_) e.bytes = e.solver->approx_bytes();
    return lease;
  }
  // a new pattern: built and factorized outside the pool's lock, then kept
  auto solver = std::make_shared<g::HeightSolver>(topo, fixed, options);
  solver->factorize(r);
  std::lock_guard<std::mutex> pool(mutex_);
  Entry entry;
  entry.solver = solver;
  entry.options = options;
  entry.in_use = true;
  entry.bytes = solver->approx_bytes();
  entry.last_use = ++clock_;
  entries_.push_back(std::move(entry));
  lease.solver_ = solver;
  lease.pool_ = this;
  trim();
  return lease;
}

void HeightSolverPool::trim() {
  // least recently used first; solvers in use stay (their lease keeps them alive anyway)
  for (;;) {
    std::size_t bytes = 0;
    for (const Entry& e : entries_)
      bytes += e.bytes;
    if (entries_.size() <= kMaxSolvers && bytes <= kBudgetBytes) return;
    auto oldest = entries_.end();
    for (auto it = entries_.begin(); it != entries_.end(); ++it)
      if (!it->in_use && (oldest == entries_.end() || it->last_use < oldest->last_use)) oldest = it;
    if (oldest == entries_.end()) return;
    entries_.erase(oldest);
  }
}

void HeightSolverPool::clear() {
  std::lock_guard<std::mutex> pool(mutex_);
  entries_.erase(
      std::remove_if(entries_.begin(), entries_.end(), [](const Entry& e) { return !e.in_use; }),
      entries_.end());
}

}  // namespace vaultgraph::nodes

namespace vaultgraph {
void releaseKeptSolvers() {
  nodes::HeightSolverPool::instance().clear();
  nodes::QpEditorPool::instance().clear();
}
}  // namespace vaultgraph
