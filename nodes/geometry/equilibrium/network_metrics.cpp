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
  for (std::size_t e = 0; e < net.edges.size(); ++e) {
    const int i = net.edges[e][0], j = net.edges[e][1];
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
    if (net.supported[i] && !net.hidden[i]) {
      const double H = net.reaction_vectors[i].head<2>().norm();
      m.horizontal_thrust += H;
      m.max_horizontal_reaction = std::max(m.max_horizontal_reaction, H);
    }
  m.support_loops = support_loops(net);
  for (const SupportLoop& l : m.support_loops)
    m.max_loop_thrust = std::max(m.max_loop_thrust, l.thrust);
  return m;
}

std::vector<SupportLoop> support_loops(const ThrustNetwork& net) {
  // union-find over the edges joining two supports
  const std::size_t n = net.vertices.size();
  std::vector<int> parent(n);
  for (std::size_t i = 0; i < n; ++i)
    parent[i] = int(i);
  auto root = [&](int i) {
    while (parent[i] != i)
      i = parent[i] = parent[parent[i]];
    return i;
  };
  for (const Edge& e : net.edges)
    if (net.supported[e[0]] && net.supported[e[1]]) {
      const int a = root(e[0]), b = root(e[1]);
      parent[std::max(a, b)] = std::min(a, b);
    }
  std::vector<int> loopOf(n, -1);
  std::vector<SupportLoop> loops;
  for (std::size_t i = 0; i < n; ++i) {
    if (!net.supported[i] || net.hidden[i]) continue;
    const int r = root(int(i));
    if (loopOf[r] < 0) {
      loopOf[r] = int(loops.size());
      loops.emplace_back();
    }
    SupportLoop& l = loops[loopOf[r]];
    const Point3& R = net.reaction_vectors[i];
    l.vertices.push_back(int(i));
    l.thrust += R.head<2>().norm();
    l.resultant += R;
  }
  return loops;
}

}  // namespace vaultgraph::geometry
