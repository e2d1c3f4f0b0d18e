// Least-squares closing of unsupported segments (see segment_closure.hpp).
#include "geometry/segment_closure.hpp"

#include <Eigen/Dense>

#include "geometry/weights.hpp"

namespace vaultgraph::geometry {

std::vector<std::vector<int>> unsupported_segments(const PointSet& ps) {
  std::vector<std::vector<int>> segments;
  for (const std::vector<int>& loop : ps.loops) {
    const int n = int(loop.size());
    int supportedCount = 0, firstSupported = -1;
    for (int k = 0; k < n; ++k)
      if (ps.supported[loop[k]]) {
        ++supportedCount;
        if (firstSupported < 0) firstSupported = k;
      }
    if (supportedCount <= 1) {
      if (supportedCount < n) segments.push_back(loop);
      continue;
    }
    // Walk once around the loop starting at a supported vertex.
    std::vector<int> run;
    for (int step = 1; step <= n; ++step) {
      const int v = loop[(firstSupported + step) % n];
      if (!ps.supported[v]) {
        if (run.empty()) run.push_back(loop[(firstSupported + step - 1) % n]);
        run.push_back(v);
      } else if (!run.empty()) {
        run.push_back(v);
        segments.push_back(run);
        run.clear();
      }
    }
  }
  return segments;
}

VertexData<double> close_segment_weights(const PointSet& ps, VertexData<double> w) {
  const std::vector<std::vector<int>> segments = unsupported_segments(ps);
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const std::vector<int>& seg = segments[s];
    // Least squares for [x y 1] (a b h)^T = Phi over the segment's vertices.
    Eigen::MatrixXd A(seg.size(), 3);
    Eigen::VectorXd phi(seg.size());
    for (std::size_t k = 0; k < seg.size(); ++k) {
      const Point2& p = ps.points[seg[k]];
      A.row(Eigen::Index(k)) << p.x(), p.y(), 1.0;
      phi(Eigen::Index(k)) = 0.5 * (p.squaredNorm() - w[seg[k]]);
    }
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
    if (qr.rank() < 3)
      throw GeometryError("unsupported segment " + std::to_string(s) + " (vertices " +
                          std::to_string(seg.front()) + " .. " + std::to_string(seg.back()) +
                          ") is straight: its cells cannot close (Sec. 3.4 needs a concave, "
                          "curved segment)");
    const Eigen::Vector3d abh = qr.solve(phi);
    w = segment_weights(ps.points, std::move(w), seg, abh(0), abh(1), abh(2));
  }
  return w;
}

}  // namespace vaultgraph::geometry
