// Bucketed point location (see point_location.hpp).
#include "geometry/triangulation/point_location.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vaultgraph::geometry {

FaceLocator::FaceLocator(VertexData<Point2> p, std::vector<Face> faces) : p_(std::move(p)) {
  for (const Face& f : faces) {
    const Point2 a = p_[f[0]], b = p_[f[1]], c = p_[f[2]];
    const double ar = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    if (ar != 0) faces_.push_back(f);
  }
  if (faces_.empty()) throw GeometryError("FaceLocator: no face with non-zero area");
  Point2 lo(1e300, 1e300), hi(-1e300, -1e300);
  for (const Face& f : faces_)
    for (int v : f) {
      lo = lo.cwiseMin(p_[v]);
      hi = hi.cwiseMax(p_[v]);
    }
  const double n = std::max(1.0, std::sqrt(double(faces_.size()) / 2));
  const Point2 ext = (hi - lo).cwiseMax(Point2(1e-300, 1e-300));
  nx_ = std::max(1, int(std::ceil(n * ext.x() / std::max(ext.x(), ext.y()))));
  ny_ = std::max(1, int(std::ceil(n * ext.y() / std::max(ext.x(), ext.y()))));
  lo_ = lo;
  cell_ = Point2(ext.x() / nx_, ext.y() / ny_);
  buckets_.assign(std::size_t(nx_) * ny_, {});
  for (int k = 0; k < int(faces_.size()); ++k) {
    Point2 flo(1e300, 1e300), fhi(-1e300, -1e300);
    for (int v : faces_[k]) {
      flo = flo.cwiseMin(p_[v]);
      fhi = fhi.cwiseMax(p_[v]);
    }
    const int x0 = std::clamp(int((flo.x() - lo_.x()) / cell_.x()), 0, nx_ - 1);
    const int x1 = std::clamp(int((fhi.x() - lo_.x()) / cell_.x()), 0, nx_ - 1);
    const int y0 = std::clamp(int((flo.y() - lo_.y()) / cell_.y()), 0, ny_ - 1);
    const int y1 = std::clamp(int((fhi.y() - lo_.y()) / cell_.y()), 0, ny_ - 1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        buckets_[std::size_t(y) * nx_ + x].push_back(k);
  }
}

Eigen::Vector3d FaceLocator::bary(int k, const Point2& q) const {
  const Face& f = faces_[k];
  const Point2 a = p_[f[0]], b = p_[f[1]], c = p_[f[2]];
  auto cr = [](const Point2& u, const Point2& v) { return u.x() * v.y() - u.y() * v.x(); };
  const double ar = cr(b - a, c - a);
  const double l0 = cr(b - q, c - q) / ar, l1 = cr(c - q, a - q) / ar;
  return {l0, l1, 1 - l0 - l1};
}

FaceLocator::Hit FaceLocator::locate(const Point2& q, bool nearest) const {
  const int cx = int(std::floor((q.x() - lo_.x()) / cell_.x()));
  const int cy = int(std::floor((q.y() - lo_.y()) / cell_.y()));
  Hit best;
  double bestScore = -std::numeric_limits<double>::infinity();
  for (int ring = 0; ring <= (nearest ? 2 : 0); ++ring) {
    for (int y = cy - ring; y <= cy + ring; ++y)
      for (int x = cx - ring; x <= cx + ring; ++x) {
        const int xx = std::clamp(x, 0, nx_ - 1), yy = std::clamp(y, 0, ny_ - 1);
        for (int k : buckets_[std::size_t(yy) * nx_ + xx]) {
          const Eigen::Vector3d b = bary(k, q);
          const double score = b.minCoeff();
          if (score >= -1e-12) return {k, b};
          if (score > bestScore) {
            bestScore = score;
            best = {k, b};
          }
        }
      }
    if (best.face >= 0 && ring >= 1) break;
  }
  if (!nearest || best.face < 0) return {};
  Eigen::Vector3d b = best.bary.cwiseMax(0.0);
  best.bary = b / b.sum();
  return best;
}

double FaceLocator::interpolate(const VertexData<double>& f, const Point2& q, bool nearest) const {
  const Hit h = locate(q, nearest);
  if (h.face < 0) return std::numeric_limits<double>::quiet_NaN();
  const Face& F = faces_[h.face];
  return h.bary[0] * f[F[0]] + h.bary[1] * f[F[1]] + h.bary[2] * f[F[2]];
}

}  // namespace vaultgraph::geometry
