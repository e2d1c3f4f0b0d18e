// The uniform bucket grid of PlanLocator (see plan_locator.hpp).
#include "geometry/assessment/plan_locator.hpp"

#include <algorithm>
#include <cmath>

namespace vaultgraph::geometry {

PlanLocator::PlanLocator(const VertexData<Point2>& points, const std::vector<Face>& faces)
    : points_(&points), faces_(&faces) {
  if (faces.empty()) throw GeometryError("plan locator: the mesh has no triangles");
  Point2 lo = points[faces[0][0]], hi = lo;
  for (const Face& f : faces)
    for (int v : f)
      lo = lo.cwiseMin(points[v]), hi = hi.cwiseMax(points[v]);
  const Point2 size = (hi - lo).cwiseMax(1e-12);
  cell_ = std::sqrt(size.x() * size.y() / (0.5 * static_cast<double>(faces.size())));
  nx_ = std::clamp(static_cast<int>(std::ceil(size.x() / cell_)), 1, 4096);
  ny_ = std::clamp(static_cast<int>(std::ceil(size.y() / cell_)), 1, 4096);
  cell_ = std::max(size.x() / nx_, size.y() / ny_);
  origin_ = lo;
  auto cell_range = [&](const Face& f, int& i0, int& i1, int& j0, int& j1) {
    Point2 a = points[f[0]], b = a;
    for (int v : f)
      a = a.cwiseMin(points[v]), b = b.cwiseMax(points[v]);
    i0 = std::clamp(static_cast<int>((a.x() - lo.x()) / cell_), 0, nx_ - 1);
    i1 = std::clamp(static_cast<int>((b.x() - lo.x()) / cell_), 0, nx_ - 1);
    j0 = std::clamp(static_cast<int>((a.y() - lo.y()) / cell_), 0, ny_ - 1);
    j1 = std::clamp(static_cast<int>((b.y() - lo.y()) / cell_), 0, ny_ - 1);
  };
  start_.assign(static_cast<size_t>(nx_) * ny_ + 1, 0);
  int i0, i1, j0, j1;
  for (const Face& f : faces) {
    cell_range(f, i0, i1, j0, j1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i)
        ++start_[static_cast<size_t>(j) * nx_ + i + 1];
  }
  for (size_t k = 1; k < start_.size(); ++k)
    start_[k] += start_[k - 1];
  items_.resize(start_.back());
  std::vector<int> fill(start_.begin(), start_.end() - 1);
  for (int fi = 0; fi < static_cast<int>(faces.size()); ++fi) {  // ascending: lowest index first
    cell_range(faces[fi], i0, i1, j0, j1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i)
        items_[fill[static_cast<size_t>(j) * nx_ + i]++] = fi;
  }
}

PlanHit PlanLocator::locate(const Point2& p) const {
  PlanHit hit;
  const double fx = (p.x() - origin_.x()) / cell_, fy = (p.y() - origin_.y()) / cell_;
  if (!(fx >= -1e-9 && fy >= -1e-9 && fx <= nx_ + 1e-9 && fy <= ny_ + 1e-9)) return hit;
  const int i = std::clamp(static_cast<int>(fx), 0, nx_ - 1);
  const int j = std::clamp(static_cast<int>(fy), 0, ny_ - 1);
  const size_t k = static_cast<size_t>(j) * nx_ + i;
  for (int t = start_[k]; t < start_[k + 1]; ++t) {
    const Face& f = (*faces_)[items_[t]];
    const Point2 &a = (*points_)[f[0]], &b = (*points_)[f[1]], &c = (*points_)[f[2]];
    // Barycentric coordinates from signed areas (either orientation).
    const auto cross = [](const Point2& u, const Point2& v) {
      return u.x() * v.y() - u.y() * v.x();
    };
    const double area = cross(b - a, c - a);
    if (area == 0) continue;
    const double b0 = cross(b - p, c - p) / area, b1 = cross(c - p, a - p) / area;
    const double b2 = 1 - b0 - b1, tol = -1e-12;
    if (b0 >= tol && b1 >= tol && b2 >= tol) {
      hit.face = items_[t];
      hit.b[0] = b0, hit.b[1] = b1, hit.b[2] = b2;
      return hit;
    }
  }
  return hit;
}

}  // namespace vaultgraph::geometry
