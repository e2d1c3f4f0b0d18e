// Scalar summaries of a thrust network (see network_metrics.hpp).
#include "geometry/equilibrium/network_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vaultgraph::geometry {

NetworkMetrics network_metrics(const ThrustNetwork& net) {
  NetworkMetrics m;
  const std::size_t n = net.vertices.size();
  double lo = std::numeric_limits<double>::infinity(), hi = -lo, lowestSupport = lo;
  double xmin = lo, xmax = -lo, ymin = lo, ymax = -lo, sum = 0;
  int count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (net.hidden[i]) {
      ++m.hidden;
      continue;
    }
    const Point3& v = net.vertices[i];
    lo = std::min(lo, v.z());
    hi = std::max(hi, v.z());
    xmin = std::min(xmin, v.x());
    xmax = std::max(xmax, v.x());
    ymin = std::min(ymin, v.y());
    ymax = std::max(ymax, v.y());
    sum += v.z();
    ++count;
    m.total_load += net.loads[i];
    if (net.supported[i]) {
      ++m.supports;
      lowestSupport = std::min(lowestSupport, v.z());
      m.total_reaction += net.reactions[i];
    }
  }
  if (count == 0) return m;
  m.max_height = hi;
  m.min_height = lo;
  m.mean_height = sum / count;
  m.rise = m.supports ? hi - lowestSupport : 0;
  m.span = std::max(xmax - xmin, ymax - ymin);
  std::vector<Point2> thrust(n, Point2::Zero());
  for (std::size_t e = 0; e < net.edges.size(); ++e) {
    const int i = net.edges[e][0], j = net.edges[e][1];
    const Point2 d(net.vertices[j].x() - net.vertices[i].x(),
                   net.vertices[j].y() - net.vertices[i].y());
    thrust[i] += net.force_densities[e] * d;
    thrust[j] -= net.force_densities[e] * d;
    m.max_axial_force = std::max(m.max_axial_force, std::fabs(net.axial_forces[e]));
    m.load_path +=
        std::fabs(net.force_densities[e]) * (net.vertices[j] - net.vertices[i]).squaredNorm();
  }
  for (const Face& f : net.faces) {
    const Point3 &a = net.vertices[f[0]], &b = net.vertices[f[1]], &c = net.vertices[f[2]];
    const double area =
        0.5 * ((b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x()));
    m.volume += area * (a.z() + b.z() + c.z()) / 3.0;
  }
  for (std::size_t i = 0; i < n; ++i)
    if (net.supported[i] && !net.hidden[i]) m.horizontal_thrust += thrust[i].norm();
  return m;
}

}  // namespace vaultgraph::geometry
