// Discrete Hodge star / force density (see hodge_star.hpp).
#include "geometry/equilibrium/hodge_star.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/core/parallel.hpp"

namespace vaultgraph::geometry {

static Point2 perp(const Point2& e) {
  return Point2(-e.y(), e.x());
}

EdgeData<double> hodge_star(const PowerDiagram& d) {
  const auto& p = d.triangulation.points;
  const auto& edges = d.topology.edges;
  const auto& dual_edges = d.dual_edges;
  EdgeData<double> r(d.topology.num_edges());
  // element-wise, so the chunks give the same bytes on any number of threads
  parallel_chunks(d.topology.num_edges(), kParallelChunk, [&](int begin, int end) {
    for (int e = begin; e < end; ++e) {
      const auto [i, j] = edges[e];
      const Point2 ev = p[j] - p[i];
      const Point2 dual = dual_edges[e][0] - dual_edges[e][1];  // c_ijk - c_ijl
      const double s = dual.dot(perp(ev));
      r[e] = (s > 0 ? 1.0 : s < 0 ? -1.0 : 0.0) * dual.norm() / ev.norm();  // Eq. 4
    }
  });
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

// The summary in parallel passes over fixed chunks of edges, so it is the same bytes on any
// number of threads: (1) count, min, max and the sum (added in chunk order); (2) the tension
// count (is_tension needs max |r| from pass 1), the histogram and a fine histogram of
// kMedianBuckets buckets over [min, max] (integer counts: any order); (3) the values of the
// bucket(s) holding the middle rank(s), where a selection finds the median. No copy of all values
// and no sort of them.
namespace {

constexpr int kMedianBuckets = 4096;
constexpr int kCountChunk = 1 << 16;  // edges per chunk of the counting passes

// Bucket of t = (x - min) * scale in [0, buckets); monotone in x, NaN to 0 (never UB).
int bucket_of(double t, int buckets) {
  return t >= buckets ? buckets - 1 : t > 0 ? static_cast<int>(t) : 0;
}

struct Moments {
  int count = 0;
  double min = 0, max = 0, sum = 0;
};

template <class Include>
ForceDensitySummary summarize_where(const EdgeData<double>& r, int bins, const Include& include) {
  ForceDensitySummary s;
  const int n = static_cast<int>(r.size());
  Moments total;
  for (const Moments& m : chunk_partials(n, [&](int begin, int end) {
         Moments m;
         for (int e = begin; e < end; ++e) {
           if (!include(e)) continue;
           const double x = r[e];
           m.min = m.count ? std::min(m.min, x) : x;
           m.max = m.count ? std::max(m.max, x) : x;
           m.sum += x, ++m.count;
         }
         return m;
       })) {
    if (!m.count) continue;
    total.min = total.count ? std::min(total.min, m.min) : m.min;
    total.max = total.count ? std::max(total.max, m.max) : m.max;
    total.sum += m.sum, total.count += m.count;
  }
  s.count = total.count;
  if (!s.count) return s;
  s.min = total.min, s.max = total.max;
  const double max_abs = std::max(std::abs(s.min), std::abs(s.max));
  s.mean = total.sum / s.count;
  bins = std::max(bins, 1);
  s.bin_width = (s.max - s.min) / bins;
  const double fine_scale = s.max > s.min ? kMedianBuckets / (s.max - s.min) : 0.0;

  // (2) both histograms, one row of counts per chunk, added afterwards
  const int chunks = (n + kCountChunk - 1) / kCountChunk;
  const int row = bins + kMedianBuckets + 1;  // + the tension count
  std::vector<int> rows(std::size_t(chunks) * row, 0);
  parallel_chunks(n, kCountChunk, [&](int begin, int end) {
    int* hist = rows.data() + std::size_t(begin / kCountChunk) * row;
    int* fine = hist + bins;
    int* tension = fine + kMedianBuckets;
    for (int e = begin; e < end; ++e) {
      if (!include(e)) continue;
      const double x = r[e];
      *tension += is_tension(x, max_abs) ? 1 : 0;
      // (x - min) / w, divided as before: a multiplication could move a value across a bin edge
      hist[s.bin_width > 0 ? bucket_of((x - s.min) / s.bin_width, bins) : 0]++;
      fine[bucket_of((x - s.min) * fine_scale, kMedianBuckets)]++;
    }
  });
  s.histogram.assign(bins, 0);
  std::vector<long long> fine(kMedianBuckets, 0);
  for (int c = 0; c < chunks; ++c) {
    const int* hist = rows.data() + std::size_t(c) * row;
    for (int k = 0; k < bins; ++k)
      s.histogram[k] += hist[k];
    for (int k = 0; k < kMedianBuckets; ++k)
      fine[k] += hist[bins + k];
    s.negative += hist[bins + kMedianBuckets];
  }

  // (3) the median: rank m (and m - 1 for an even count) lies in buckets [lo, hi]
  const long long m = s.count / 2, first_rank = s.count % 2 ? m : m - 1;
  long long before = 0;  // values in buckets below lo
  int lo = 0;
  while (before + fine[lo] <= first_rank)
    before += fine[lo++];
  int hi = lo;
  for (long long upto = before + fine[lo]; upto <= m;)
    upto += fine[++hi];
  std::vector<std::vector<double>> picked(chunks);
  parallel_chunks(n, kCountChunk, [&](int begin, int end) {
    auto& out = picked[begin / kCountChunk];
    for (int e = begin; e < end; ++e) {
      if (!include(e)) continue;
      const int k = bucket_of((r[e] - s.min) * fine_scale, kMedianBuckets);
      if (k >= lo && k <= hi) out.push_back(r[e]);
    }
  });
  std::vector<double> middle;
  for (const auto& part : picked)
    middle.insert(middle.end(), part.begin(), part.end());
  const std::size_t at = static_cast<std::size_t>(m - before);
  std::nth_element(middle.begin(), middle.begin() + at, middle.end());
  const double upper = middle[at];
  s.median =
      s.count % 2 ? upper : 0.5 * (*std::max_element(middle.begin(), middle.begin() + at) + upper);
  return s;
}

}  // namespace

ForceDensitySummary summarize(const EdgeData<double>& r, int bins,
                              const std::vector<bool>& include) {
  if (include.empty()) return summarize_where(r, bins, [](int) { return true; });
  return summarize_where(r, bins, [&](int e) { return bool(include[e]); });
}

ForceDensitySummary summarize_interior(const EdgeData<double>& r, const MeshTopology& topology,
                                       int bins) {
  return summarize_where(r, bins, [&](int e) { return !topology.is_boundary_edge(e); });
}

}  // namespace vaultgraph::geometry
