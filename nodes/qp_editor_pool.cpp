// QpEditorPool (see qp_editor_pool.hpp).
#include "qp_editor_pool.hpp"

#include <algorithm>

namespace vaultgraph::nodes {

namespace g = vaultgraph::geometry;

namespace {

// Every field of the triangulation: the diagram, the constraint rows and the output's copy
// of the input all come from it.
bool sameTriangulation(const g::Triangulation& a, const g::Triangulation& b) {
  return a.points == b.points && a.weights == b.weights && a.faces == b.faces &&
         a.hidden == b.hidden && a.loops == b.loops && a.supported == b.supported &&
         a.support_z == b.support_z && a.flips == b.flips && a.nonregular == b.nonregular &&
         a.method == b.method;
}

bool sameQp(const g::QpOptions& a, const g::QpOptions& b) {
  return a.max_active_set_iterations == b.max_active_set_iterations &&
         a.active_set_start_changes == b.active_set_start_changes &&
         a.max_polish_iterations == b.max_polish_iterations &&
         a.max_admm_iterations == b.max_admm_iterations && a.tolerance == b.tolerance &&
         a.admm_eps == b.admm_eps && a.dense_limit == b.dense_limit &&
         a.interior_point == b.interior_point && a.schur_active_set == b.schur_active_set &&
         a.schur_max_border == b.schur_max_border;
}

bool sameOptions(const g::QpEditOptions& a, const g::QpEditOptions& b) {
  if (a.segments.size() != b.segments.size()) return false;
  for (std::size_t k = 0; k < a.segments.size(); ++k)
    if (a.segments[k].segment != b.segments[k].segment || a.segments[k].a != b.segments[k].a ||
        a.segments[k].b != b.segments[k].b)
      return false;
  return a.epsilon == b.epsilon && a.fixed == b.fixed && a.free_offsets == b.free_offsets &&
         a.warm_start == b.warm_start && sameQp(a.qp, b.qp);
}

}  // namespace

QpEditorPool& QpEditorPool::instance() {
  static QpEditorPool pool;
  return pool;
}

QpEditorPool::Lease::Lease(Lease&& other) noexcept
    : pool_(other.pool_), kept_(std::move(other.kept_)), reused_(other.reused_) {
  other.pool_ = nullptr;
}

QpEditorPool::Lease::~Lease() {
  if (pool_ && kept_) pool_->release(kept_.get());
}

void QpEditorPool::release(const Kept* kept) {
  std::lock_guard<std::mutex> pool(mutex_);
  for (Entry& e : entries_)
    if (e.kept.get() == kept) e.in_use = false;
  trim();
}

QpEditorPool::Lease QpEditorPool::acquire(const g::Triangulation& t, g::QpEditOptions options) {
  Lease lease;
  {
    std::lock_guard<std::mutex> pool(mutex_);
    for (Entry& e : entries_) {
      if (e.in_use || !sameOptions(e.kept->options, options) ||
          !sameTriangulation(e.kept->diagram.triangulation, t))
        continue;
      e.in_use = true;
      e.last_use = ++clock_;
      lease.kept_ = e.kept;
      lease.pool_ = this;
      lease.reused_ = true;
      return lease;
    }
  }
  // new: built outside the pool's lock, then kept (small enough)
  auto kept = std::make_shared<Kept>();
  kept->diagram = g::power_dual(t);
  kept->options = options;
  kept->editor = std::make_unique<g::QpEditor>(kept->diagram, options);
  lease.kept_ = kept;
  if (t.points.size() > kMaxVertices) return lease;  // pool_ null: not kept
  std::lock_guard<std::mutex> pool(mutex_);
  Entry entry;
  entry.kept = kept;
  entry.in_use = true;
  entry.last_use = ++clock_;
  entries_.push_back(std::move(entry));
  lease.pool_ = this;
  trim();
  return lease;
}

void QpEditorPool::trim() {
  // least recently used first; editors in use stay (their lease keeps them alive anyway)
  while (entries_.size() > kMaxEditors) {
    auto oldest = entries_.end();
    for (auto it = entries_.begin(); it != entries_.end(); ++it)
      if (!it->in_use && (oldest == entries_.end() || it->last_use < oldest->last_use)) oldest = it;
    if (oldest == entries_.end()) return;
    entries_.erase(oldest);
  }
}

void QpEditorPool::clear() {
  std::lock_guard<std::mutex> pool(mutex_);
  entries_.erase(
      std::remove_if(entries_.begin(), entries_.end(), [](const Entry& e) { return !e.in_use; }),
      entries_.end());
}

}  // namespace vaultgraph::nodes
