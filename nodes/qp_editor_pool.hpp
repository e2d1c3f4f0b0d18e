// QP editors kept between evaluations of QPEdit (issue 13: a weight slider re-evaluates it on
// every move with the same triangulation and new desired weights).
//
// A re-evaluation whose triangulation and options are unchanged (compared in full, not by a
// hash) reuses the kept power diagram and QpEditor: the constraint matrix (Eq. 5's affine
// rows), the row scaling and the normal matrix's AMD ordering and symbolic factorization
// (1.4-1.8 ms at 758 vertices) are not rebuilt, and the solve starts from the previous
// answer's active set (QpSolver's Schur-complement method on a factorization it keeps). Every
// solve ends with the same final step from the active set it identified, so the weights, the
// active edges and the residuals are the bits of a fresh editor's; only the solver's path
// statistics (method, iteration and factorization counts) tell a warm start from a cold one.
//
// Process-wide, thread-safe: an editor serves one evaluation at a time (a concurrent one on
// the same triangulation builds its own and keeps it too). At most kMaxEditors are kept, the
// least recently used go first; triangulations above kMaxVertices are not kept (their solve
// dwarfs the set-up).
#pragma once

#include <cstddef>
#include <memory>
#include <mutex>
#include <vector>

#include "geometry/processing/qp_edit.hpp"

namespace vaultgraph::nodes {

class QpEditorPool {
 public:
  static constexpr std::size_t kMaxEditors = 4;
  static constexpr std::size_t kMaxVertices = 50000;

  struct Kept {
    geometry::PowerDiagram diagram;  // the editor points into it
    geometry::QpEditOptions options;
    std::unique_ptr<geometry::QpEditor> editor;
  };

  /// An editor for (t, options), held exclusively until destroyed.
  class Lease {
   public:
    Lease() = default;
    Lease(Lease&& other) noexcept;
    Lease& operator=(Lease&&) = delete;
    ~Lease();
    geometry::QpEditor& editor() const { return *kept_->editor; }
    const geometry::PowerDiagram& diagram() const { return kept_->diagram; }
    bool reused() const { return reused_; }

   private:
    friend class QpEditorPool;
    QpEditorPool* pool_ = nullptr;
    std::shared_ptr<Kept> kept_;
    bool reused_ = false;
  };

  static QpEditorPool& instance();

  /// Finds a kept editor for this triangulation and these options or builds one (throws what
  /// power_dual or the QpEditor constructor throw).
  Lease acquire(const geometry::Triangulation& t, geometry::QpEditOptions options);

  /// Drops every kept editor that is not in use.
  void clear();

 private:
  struct Entry {
    std::shared_ptr<Kept> kept;
    bool in_use = false;
    long last_use = 0;
  };
  void trim();  // with mutex_ held
  void release(const Kept* kept);

  mutable std::mutex mutex_;
  std::vector<Entry> entries_;
  long clock_ = 0;
};

}  // namespace vaultgraph::nodes
