// Discrete Hodge star / force density (see hodge_star.hpp).
#include "geometry/equilibrium/hodge_star.hpp"

#include <algorithm>
#include <cmath>

namespace vaultgraph::geometry {

static Point2 perp(const Point2& e) {
  return Point2(-e.y(), e.x());
}

EdgeData<double> hodge_star(const PowerDiagram& d) {
  const auto& p = d.triangulation.points;
  EdgeData<double> r(d.topology.num_edges());
  for (int e = 0; e < d.topology.num_edges(); ++e) {
    const auto [i, j] = d.topology.edges[e];
    const Point2 ev = p[j] - p[i];
    const Point2 dual = d.dual_edges[e][0] - d.dual_edges[e][1];  // c_ijk - c_ijl
    const double s = dual.dot(perp(ev));
    r[e] = (s > 0 ? 1.0 : s < 0 ? -1.0 : 0.0) * dual.norm() / ev.norm();  // Eq. 4
  }
  return r;
}

// One face's half of Eq. 5 for edge (i, j) with opposite vertex k:
//  1/2 (cot a_k + [(w_i - w_k) cot a_j + (w_j - w_k) cot a_i] / |e|^2)
static double cotan_half(const VertexData<Point2>& p, const VertexData<double>& w, int i, int j,
                         int k) {
  auto cot = [&](int at, int u, int v) {  // cot of the angle at `at` between u and v
    const Point2 a = p[u] - p[at], b = p[v] - p[at];
    return a.dot(b) / std::abs(a.x() * b.y() - a.y() * b.x());
  };
  const double e2 = (p[j] - p[i]).squaredNorm();
  return 0.5 * (cot(k, i, j) + ((w[i] - w[k]) * cot(j, k, i) + (w[j] - w[k]) * cot(i, j, k)) / e2);
}

EdgeData<double> hodge_star_cotan(const PowerDiagram& d) {
  const auto& p = d.triangulation.points;
  const auto& w = d.triangulation.weights;
  const auto& topo = d.topology;
  EdgeData<double> r(topo.num_edges(), 0.0);
  for (int e = 0; e < topo.num_edges(); ++e) {
    const auto [i, j] = topo.edges[e];
    double s = 0.0;
    for (int f : topo.edge_faces[e]) {
      if (f < 0) continue;
      const Face& F = topo.faces[f];
      const int k = F[0] != i && F[0] != j ? F[0] : F[1] != i && F[1] != j ? F[1] : F[2];
      s += cotan_half(p, w, i, j, k);
    }
    if (topo.is_boundary_edge(e)) {
      if (d.edge_segment[e] < 0) {
        s = 0.0;  // supported boundary edge: zero-length dual edge
      } else {
        // outer half: signed distance of c_k from the edge line, toward the outside
        const auto& sg = d.segments[d.edge_segment[e]];
        const Point2 ev = p[j] - p[i];
        const Point2 n = perp(ev) / ev.norm();  // left normal of i->j
        const double dist = (Point2(sg.a, sg.b) - p[i]).dot(n);
        // inner face on the left: outside is to the right, so the outer half is -dist
        s += (topo.edge_faces[e][0] >= 0 ? -dist : dist) / ev.norm();
      }
    }
    r[e] = s;
  }
  return r;
}

ForceDensitySummary summarize(const EdgeData<double>& r, int bins,
                              const std::vector<bool>& include) {
  ForceDensitySummary s;
  std::vector<double> v;
  v.reserve(r.size());
  for (std::size_t e = 0; e < r.size(); ++e)
    if (include.empty() || include[e]) v.push_back(r[e]);
  s.count = static_cast<int>(v.size());
  if (v.empty()) return s;
  s.min = s.max = v.front();
  double sum = 0;
  for (double x : v) {
    s.min = std::min(s.min, x);
    s.max = std::max(s.max, x);
    sum += x, s.negative += x < 0 ? 1 : 0;
  }
  s.mean = sum / v.size();
  // the median by selection, not a full sort (3e6 edges: ~0.3 s -> ~0.02 s)
  const std::size_t n = v.size();
  std::nth_element(v.begin(), v.begin() + n / 2, v.end());
  const double upper = v[n / 2];
  s.median = n % 2 ? upper : 0.5 * (*std::max_element(v.begin(), v.begin() + n / 2) + upper);
  bins = std::max(bins, 1);
  s.histogram.assign(bins, 0);
  s.bin_width = (s.max - s.min) / bins;
  for (double x : v) {
    int k = s.bin_width > 0 ? static_cast<int>((x - s.min) / s.bin_width) : 0;
    s.histogram[std::clamp(k, 0, bins - 1)]++;
  }
  return s;
}

}  // namespace vaultgraph::geometry
