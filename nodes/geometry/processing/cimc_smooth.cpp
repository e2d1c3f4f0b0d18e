// CIMC smoothing, paper Sec. 4.2 Eqs. 6-8 (see cimc_smooth.hpp).
#include "geometry/processing/cimc_smooth.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/equilibrium/hodge_star.hpp"
#include "geometry/equilibrium/hodge_star_linear.hpp"

namespace vaultgraph::geometry {

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

double cot_at(const VertexData<Point2>& p, int at, int u, int v) {
  const Point2 a = p[u] - p[at], b = p[v] - p[at];
  return a.dot(b) / std::abs(a.x() * b.y() - a.y() * b.x());
}

int third(const Face& F, int i, int j) {
  return F[0] != i && F[0] != j ? F[0] : F[1] != i && F[1] != j ? F[1] : F[2];
}

bool interior(const MeshTopology& topo, int i) {
  return !topo.isolated[i] && !topo.on_boundary[i];
}

struct State {
  PowerDiagram d;  ///< d.triangulation is the current triangulation
  double merit = 0;
};

double merit_of(const PowerDiagram& d, const VertexData<double>& F, double H,
                const VertexData<bool>& free) {
  double m = 0;
  for (int i = 0; i < d.topology.num_vertices; ++i) {
    if (!free[i]) continue;
    const double A = d.topology.isolated[i] ? 0.0 : d.cell_areas[i];
    const double g = 4 * A - 8 * F[i] / H;
    m += g * g;
  }
  return m;
}

// Resets the weights of hidden free vertices onto the lifted triangle containing them.
int repair_hidden(const Triangulation& t, VertexData<double>& w, const VertexData<bool>& free,
                  double margin) {
  int repaired = 0;
  const auto& p = t.points;
  for (int v : t.hidden) {
    if (!free[v]) continue;
    for (const Face& f : t.faces) {
      const Point2 &a = p[f[0]], &b = p[f[1]], &c = p[f[2]];
      const double area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
      const double l0 = ((b - p[v]).x() * (c - p[v]).y() - (b - p[v]).y() * (c - p[v]).x()) / area;
      const double l1 = ((c - p[v]).x() * (a - p[v]).y() - (c - p[v]).y() * (a - p[v]).x()) / area;
      const double l2 = 1 - l0 - l1;
      const double tol = -1e-12;
      if (l0 < tol || l1 < tol || l2 < tol) continue;
      auto phi = [&](int k) { return 0.5 * (p[k].squaredNorm() - w[k]); };  // Eq. 9
      const double h2 =
          std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
      const double plane = l0 * phi(f[0]) + l1 * phi(f[1]) + l2 * phi(f[2]);
      const double target = plane - margin * h2;  // just below the lifted triangle: visible
      w[v] = p[v].squaredNorm() - 2 * target;
      ++repaired;
      break;
    }
  }
  return repaired;
}

}  // namespace

double cimc_newton_denominator(const PowerDiagram& d, int i) {
  return cimc_newton_denominator(d, hodge_star(d), i);
}

double cimc_newton_denominator(const PowerDiagram& d, const EdgeData<double>& r, int i) {
  const auto& p = d.triangulation.points;
  const auto& w = d.triangulation.weights;
  const auto& topo = d.topology;
  double s = 0;
  for (std::size_t k = 0; k < topo.vertex_edges[i].size(); ++k) {
    const int e = topo.vertex_edges[i][k];
    const int j = topo.vertex_neighbors[i][k];
    double star0 = 0, dstar1 = 0;  // (*0)_ij and d(*1)_ij / dw_i (Eq. 5)
    const double e2 = (p[j] - p[i]).squaredNorm();
    for (int f : topo.edge_faces[e]) {
      if (f < 0) continue;
      const int l = third(topo.faces[f], i, j);
      star0 += 0.5 * cot_at(p, l, i, j);
      dstar1 += 0.5 * cot_at(p, j, l, i) / e2;
    }
    s += r[e] + star0 + dstar1 * (w[i] - w[j]);
  }
  return s;
}

VertexData<double> cimc_curvatures(const PowerDiagram& d, const VertexData<double>& F) {
  VertexData<double> H(d.topology.num_vertices, kNaN);
  for (int i = 0; i < d.topology.num_vertices; ++i)
    if (interior(d.topology, i) && d.cell_areas[i] > 0) H[i] = 2 * F[i] / d.cell_areas[i];
  return H;
}

CimcResult cimc_smooth(const Triangulation& t0, const VertexData<double>& F, const CimcOptions& o) {
  const int n = int(t0.points.size());
  if (int(F.size()) != n)
    throw GeometryError("cimc_smooth: " + std::to_string(F.size()) + " loads for " +
                        std::to_string(n) + " vertices");
  const PointSet ps = point_set_of(t0);
  const VertexData<bool> boundary = ps.boundary_flags();
  VertexData<bool> free(n);
  for (int i = 0; i < n; ++i)
    free[i] = !boundary[i] && !t0.supported[i];

  State cur{power_dual(t0), 0};
  // H: given, or the median of 2F_i/A_i over interior vertices of the input (Sec. 4.2).
  double H = 0;
  if (o.H) {
    H = *o.H;
  } else {
    std::vector<double> hs;
    for (double h : cimc_curvatures(cur.d, F))
      if (std::isfinite(h)) hs.push_back(h);
    if (hs.empty()) throw GeometryError("cimc_smooth: the triangulation has no interior vertex");
    std::nth_element(hs.begin(), hs.begin() + hs.size() / 2, hs.end());
    H = hs[hs.size() / 2];
  }
  if (!(H > 0)) throw GeometryError("cimc_smooth: H must be > 0 (got " + std::to_string(H) + ")");
  for (int i = 0; i < n; ++i)
    if (free[i] && !(F[i] >= 0))
      throw GeometryError("cimc_smooth: load at vertex " + std::to_string(i) + " is not >= 0");

  auto log_line = [&](const State& s, int it) {
    CimcIteration L;
    L.iteration = it;
    L.merit = merit_of(s.d, F, H, free);
    double sum = 0, sum2 = 0;
    int cnt = 0;
    for (double h : cimc_curvatures(s.d, F)) {
      if (!std::isfinite(h)) continue;
      sum += h;
      sum2 += h * h;
      ++cnt;
      L.max_deviation = std::max(L.max_deviation, std::abs(h - H));
    }
    for (int i = 0; i < n; ++i)
      if (free[i] && (s.d.topology.isolated[i] || !(s.d.cell_areas[i] > 0)))
        L.max_deviation = std::numeric_limits<double>::infinity();
    const double mean = cnt ? sum / cnt : 0;
    L.spread = cnt ? std::sqrt(std::max(0.0, sum2 / cnt - mean * mean)) : 0;
    return L;
  };

  CimcResult res;
  res.H = H;
  // the input's hidden vertices are repaired before the first iteration
  int input_hidden = 0, input_repaired = 0;
  for (int v : t0.hidden)
    input_hidden += free[v];
  for (int pass = 0; pass < 3 && o.repair_hidden; ++pass) {
    bool any = false;
    for (int v : cur.d.triangulation.hidden)
      any = any || free[v];
    if (!any) break;
    VertexData<double> w = cur.d.triangulation.weights;
    input_repaired += repair_hidden(cur.d.triangulation, w, free, 1e-3 * std::pow(10.0, pass));
    cur.d = power_dual(regular_triangulation_update(cur.d.triangulation, ps, w));
  }
  cur.merit = merit_of(cur.d, F, H, free);
  {
    CimcIteration L = log_line(cur, 0);
    L.hidden = input_hidden;
    L.repaired = input_repaired;
    res.log.push_back(L);
    if (o.on_iteration) o.on_iteration(L);
  }
  double lambda = o.lambda;
  for (int it = 1; it <= o.iterations; ++it) {
    if (res.log.back().max_deviation <= o.tolerance * H) {
      res.converged = true;
      break;
    }
    // Newton direction (Eq. 8) at every free visible vertex
    const auto& w = cur.d.triangulation.weights;
    VertexData<double> dw(n, 0.0);
    const EdgeData<double> r = hodge_star(cur.d);
    for (int i = 0; i < n; ++i) {
      if (!free[i] || cur.d.topology.isolated[i]) continue;
      const double den = cimc_newton_denominator(cur.d, r, i);
      if (den > 0) dw[i] = (8 * F[i] / H - 4 * cur.d.cell_areas[i]) / den;
    }
    bool accepted = false;
    CimcIteration L;
    int trials = 0;
    for (double lam = lambda; lam >= o.min_lambda; lam /= 2) {
      ++trials;
      VertexData<double> w1 = w;
      for (int i = 0; i < n; ++i)
        w1[i] += lam * dw[i];
      Triangulation t1 = regular_triangulation_update(cur.d.triangulation, ps, w1);
      int hidden = 0, repaired = 0;
      for (int v : t1.hidden)
        hidden += free[v];
      for (int pass = 0; pass < 3 && o.repair_hidden && hidden > 0; ++pass) {
        bool any = false;
        for (int v : t1.hidden)
          any = any || free[v];
        if (!any) break;
        // margin 1e-3 h^2, then 1e-2, 1e-1 for vertices that stayed hidden
        repaired += repair_hidden(t1, w1, free, 1e-3 * std::pow(10.0, pass));
        t1 =
            regular_triangulation_update(cur.d.triangulation, ps, w1);  // warm from the visible one
        ++trials;
      }
      // same (canonical) faces = same edges
      if (o.keep_topology && t1.faces != cur.d.triangulation.faces) continue;
      State next{power_dual(std::move(t1)), 0};
      next.merit = merit_of(next.d, F, H, free);
      if (!(next.merit < cur.merit)) continue;
      L = log_line(next, it);
      L.hidden = hidden;
      L.repaired = repaired;
      L.lambda = lam;
      L.flips = count_new_edges(cur.d.topology, next.d.topology);
      cur = std::move(next);
      lambda = std::min(1.0, 2 * lam);
      accepted = true;
      break;
    }
    if (!accepted) break;  // no damped step improves Eq. 6: a (local) optimum for this method
    L.trials = trials;
    res.log.push_back(L);
    if (o.on_iteration) o.on_iteration(L);
  }
  if (res.log.back().max_deviation <= o.tolerance * H) res.converged = true;
  res.triangulation = std::move(cur.d.triangulation);
  return res;
}

}  // namespace vaultgraph::geometry
