// Point location over the plan projection of a triangle mesh: a uniform grid of buckets, each
// listing the triangles whose bounding box meets it (no CGAL). For mesh envelopes.
#pragma once

#include <vector>

#include "geometry/core/types.hpp"

namespace vaultgraph::geometry {

/// Where a plan point fell: the triangle (-1: outside every triangle) and its barycentric
/// coordinates there.
struct PlanHit {
  int face = -1;
  double b[3] = {0, 0, 0};
};

class PlanLocator {
 public:
  /// `points` are the plan positions of the vertices; about two triangles per bucket.
  PlanLocator(const VertexData<Point2>& points, const std::vector<Face>& faces);
  /// The lowest-index triangle containing p (edges included, to a relative 1e-12), or -1.
  PlanHit locate(const Point2& p) const;

 private:
  const VertexData<Point2>* points_;
  const std::vector<Face>* faces_;
  Point2 origin_ = Point2::Zero();
  double cell_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<int> start_, items_;  // CSR: bucket k holds items_[start_[k] .. start_[k+1])
};

}  // namespace vaultgraph::geometry
