// FitWeights, paper Sec. 3.4 (see fit_weights.hpp).
#include "geometry/fitting/fit_weights.hpp"

#include <cmath>
#include <limits>

#include "geometry/equilibrium/hodge_star_linear.hpp"
#include "geometry/input/boundary_segments.hpp"
#include "geometry/triangulation/mesh_topology.hpp"
#include "geometry/triangulation/predicates.hpp"

namespace vaultgraph::geometry {

using Vec = Eigen::VectorXd;
using SpMat = Eigen::SparseMatrix<double>;

namespace {

void check(const FitMesh& m) {
  const std::size_t n = m.vertices.size();
  if (n < 3) throw GeometryError("fit_weights: the mesh has " + std::to_string(n) + " vertices");
  if (m.supported.size() != n || m.loads.size() != n)
    throw GeometryError("fit_weights: " + std::to_string(n) + " vertices but " +
                        std::to_string(m.supported.size()) + " support flags and " +
                        std::to_string(m.loads.size()) + " loads");
  for (std::size_t i = 0; i < n; ++i)
    if (!m.vertices[i].allFinite() || !std::isfinite(m.loads[i]))
      throw GeometryError("fit_weights: vertex " + std::to_string(i) + " is not finite");
  for (std::size_t k = 0; k < m.faces.size(); ++k)
    for (int v : m.faces[k])
      if (v < 0 || v >= int(n))
        throw GeometryError("fit_weights: face " + std::to_string(k) + " has vertex " +
                            std::to_string(v) + " out of range");
}

VertexData<Point2> xy(const FitMesh& m) {
  VertexData<Point2> p;
  for (const Point3& v : m.vertices)
    p.emplace_back(v.x(), v.y());
  return p;
}

// *1 of every force-carrying edge as an affine function S x + c of x = (w, then a_k, b_k, h_k
// per unsupported segment k): interior edges by Eq. 5; a segment edge (i, j) with its one face
// (i, j, k) by that face's half of Eq. 5 plus the outer half, the signed distance of the
// segment point c_k = (a_k, b_k) from the edge line over |e| (as hodge_star_cotan). Supported
// boundary edges carry no force (zero-length dual edge) and have no row.
struct StarSystem {
  SpMat S;
  Vec c;
  std::vector<int> edges;  // row -> edge
  std::vector<BoundarySegment> segments;
  int n = 0;
  int cols() const { return n + 3 * int(segments.size()); }
};

double cot_at(const Point2& v, const Point2& a, const Point2& b) {
  const Point2 u = a - v, w = b - v;
  return u.dot(w) / std::abs(u.x() * w.y() - u.y() * w.x());
}

StarSystem star_system(const VertexData<Point2>& p, const MeshTopology& topo,
                       const VertexData<bool>& supported) {
  StarSystem sys;
  sys.n = int(p.size());
  const HodgeStarLinear hs = hodge_star_linear(p, topo);
  sys.segments = boundary_segments(boundary_loops(topo), supported);
  std::vector<Eigen::Triplet<double>> t;
  for (int j = 0; j < hs.A.outerSize(); ++j)
    for (SpMat::InnerIterator it(hs.A, j); it; ++it)
      t.emplace_back(int(it.row()), j, it.value());
  std::vector<double> c(hs.c0.data(), hs.c0.data() + hs.c0.size());
  sys.edges = hs.edges;
  for (int k = 0; k < int(sys.segments.size()); ++k)
    for (const auto& [u, v] : sys.segments[k].edges()) {
      const int e = topo.find_edge(u, v);
      if (e < 0 || !topo.is_boundary_edge(e))
        throw GeometryError("fit_weights: segment edge (" + std::to_string(u) + ", " +
                            std::to_string(v) + ") is not a boundary edge");
      const auto [i, j] = topo.edges[e];
      const bool left = topo.edge_faces[e][0] >= 0;
      const Face& F = topo.faces[left ? topo.edge_faces[e][0] : topo.edge_faces[e][1]];
      const int o = F[0] != i && F[0] != j ? F[0] : F[1] != i && F[1] != j ? F[1] : F[2];
      const Point2 ev = p[j] - p[i];
      const double l2 = ev.squaredNorm(), ci = cot_at(p[i], p[j], p[o]),
                   cj = cot_at(p[j], p[i], p[o]);
      const int row = int(c.size());
      // the face's half of Eq. 5: 1/2 (cot a_o + [(w_i - w_o) cot a_j + (w_j - w_o) cot a_i] /
      // |e|^2)
      t.emplace_back(row, i, cj / (2 * l2));
      t.emplace_back(row, j, ci / (2 * l2));
      t.emplace_back(row, o, -(ci + cj) / (2 * l2));
      // outer half: -/+ (c_k - p_i).n / |e|, n the left normal of i -> j, the face on the left
      const Point2 nrm = Point2(-ev.y(), ev.x()) / std::sqrt(l2);
      const double sg = (left ? -1.0 : 1.0) / std::sqrt(l2);
      t.emplace_back(row, sys.n + 3 * k, sg * nrm.x());
      t.emplace_back(row, sys.n + 3 * k + 1, sg * nrm.y());
      c.push_back(0.5 * cot_at(p[o], p[i], p[j]) - sg * p[i].dot(nrm));
      sys.edges.push_back(e);
    }
  sys.S.resize(Eigen::Index(c.size()), sys.cols());
  sys.S.setFromTriplets(t.begin(), t.end());
  sys.c = Eigen::Map<Vec>(c.data(), Eigen::Index(c.size()));
  return sys;
}

// G (free rows x cols) and g with residual R = G x + g.
void residual_system(const FitMesh& m, const MeshTopology& topo, const StarSystem& sys, SpMat& G,
                     Vec& g, std::vector<int>& free_rows) {
  const int n = int(m.vertices.size());
  std::vector<int> row_of(n, -1);
  free_rows.clear();
  for (int i = 0; i < n; ++i)
    if (!m.supported[i] && !topo.isolated[i]) {
      row_of[i] = int(free_rows.size());
      free_rows.push_back(i);
    }
  // D: free rows x star rows, D_{i,e} = z_i - z_j
  std::vector<Eigen::Triplet<double>> td;
  for (int r = 0; r < int(sys.edges.size()); ++r) {
    const auto [a, b] = topo.edges[sys.edges[r]];
    const double dz = m.vertices[a].z() - m.vertices[b].z();
    if (row_of[a] >= 0) td.emplace_back(row_of[a], r, dz);
    if (row_of[b] >= 0) td.emplace_back(row_of[b], r, -dz);
  }
  SpMat D(Eigen::Index(free_rows.size()), sys.S.rows());
  D.setFromTriplets(td.begin(), td.end());
  G = D * sys.S;
  g = D * sys.c;
  for (std::size_t k = 0; k < free_rows.size(); ++k)
    g[Eigen::Index(k)] -= m.loads[free_rows[k]];
}

// x = (w, then per segment its least-squares point (a, b) for w and the plane offset h
// through its first vertex)
Vec variables_of(const StarSystem& sys, const VertexData<Point2>& p, const VertexData<double>& w) {
  Vec x = Vec::Zero(sys.cols());
  for (int i = 0; i < sys.n; ++i)
    x[i] = w[i];
  for (int k = 0; k < int(sys.segments.size()); ++k) {
    const Point2 ck = segment_dual_vertex(p, w, sys.segments[k], false);
    const int v = sys.segments[k].vertices.front();
    x[sys.n + 3 * k] = ck.x();
    x[sys.n + 3 * k + 1] = ck.y();
    x[sys.n + 3 * k + 2] = 0.5 * (p[v].squaredNorm() - w[v]) - ck.dot(p[v]);
  }
  return x;
}

// Convex boundary corners (outside angle >= pi, the mesh on the left of its loops) cannot be
// in horizontal equilibrium under compression (Sec. 3.4, "Boundary conditions").
void check_convex_supported(const VertexData<Point2>& p, const MeshTopology& topo,
                            const VertexData<bool>& supported) {
  for (const auto& L : boundary_loops(topo)) {
    const int q = int(L.size());
    for (int k = 0; k < q; ++k)
      if (!supported[L[k]] && orientation(p[L[(k + q - 1) % q]], p[L[k]], p[L[(k + 1) % q]]) >= 0)
        throw GeometryError("fit_weights: boundary vertex " + std::to_string(L[k]) + " " +
                            format_point(p[L[k]]) +
                            " is unsupported but convex (outside angle >= pi): it cannot be in "
                            "horizontal equilibrium and must be supported (Sec. 3.4)");
  }
}

}  // namespace

std::pair<double, double> vertical_residual(const FitMesh& m, const VertexData<double>& w) {
  check(m);
  const MeshTopology topo = build_topology(int(m.vertices.size()), m.faces);
  const VertexData<Point2> p = xy(m);
  const StarSystem sys = star_system(p, topo, m.supported);
  SpMat G;
  Vec g;
  std::vector<int> rows;
  residual_system(m, topo, sys, G, g, rows);
  const Vec R = G * variables_of(sys, p, w) + g;
  if (R.size() == 0) return {0.0, 0.0};
  return {R.lpNorm<Eigen::Infinity>(), std::sqrt(R.squaredNorm() / double(R.size()))};
}

FitWeightsResult fit_weights(const FitMesh& m, const FitWeightsOptions& o) {
  check(m);
  const int n = int(m.vertices.size());
  const MeshTopology topo = build_topology(n, m.faces);
  const VertexData<Point2> p = xy(m);
  int nsup = 0;
  for (int i = 0; i < n; ++i)
    nsup += m.supported[i] && !topo.isolated[i];
  if (nsup == 0)
    throw GeometryError("fit_weights: the mesh has no supported vertex (all are unsupported)");
  check_convex_supported(p, topo, m.supported);
  const StarSystem sys = star_system(p, topo, m.supported);
  const int K = int(sys.segments.size()), nx = sys.cols();
  SpMat G;
  Vec g;
  std::vector<int> rows;
  residual_system(m, topo, sys, G, g, rows);

  // gauge: three non-collinear vertices (first, farthest from it, farthest from their line)
  FitWeightsResult res;
  std::vector<int> cand;
  for (int i = 0; i < n; ++i)
    if (!topo.isolated[i]) cand.push_back(i);
  int a = cand.front(), b = a, c = a;
  for (int i : cand)
    if ((p[i] - p[a]).squaredNorm() > (p[b] - p[a]).squaredNorm()) b = i;
  auto dist = [&](int i) {
    const Point2 e = p[b] - p[a], f = p[i] - p[a];
    return std::abs(e.x() * f.y() - e.y() * f.x());
  };
  for (int i : cand)
    if (dist(i) > dist(c)) c = i;
  res.fixed = {a, b, c};

  SpMat GtG = SpMat(G.transpose()) * G;
  double mean_diag = 0;
  for (int i = 0; i < n; ++i)
    mean_diag += GtG.coeff(i, i);
  mean_diag = std::max(mean_diag / n, 1e-300);
  const double mu = o.regularization * mean_diag;
  SpMat I(nx, nx);
  I.setIdentity();
  // Tikhonov term mu |x - x_ref|^2, iterated (proximal point): x_ref starts at 0 for the
  // weights and the tuples that close the segments at w = 0, then is the previous solution,
  // so the regularization's bias on the residual (O(mu), seen with segments, whose G has a
  // larger kernel) vanishes geometrically
  Vec x_ref = variables_of(sys, p, VertexData<double>(n, 0.0));
  const SpMat P = 2.0 * (GtG + mu * I);
  const Vec Gtg = G.transpose() * g;

  // rows: *1 >= eps on every force-carrying edge; the segment planes
  // -w_v/2 - a_k x_v - b_k y_v - h_k = -|p_v|^2/2 (the cells of segment k close at (a_k, b_k),
  // Sec. 3.4); the three gauge weights = 0
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<Eigen::Triplet<double>> ta;
  for (int j = 0; j < sys.S.outerSize(); ++j)
    for (SpMat::InnerIterator it(sys.S, j); it; ++it)
      ta.emplace_back(int(it.row()), j, it.value());
  const int me = int(sys.S.rows());
  std::vector<double> l(me), u(me, inf);
  for (int r = 0; r < me; ++r)
    l[r] = o.epsilon - sys.c[r];
  for (int k = 0; k < K; ++k)
    for (int v : sys.segments[k].vertices) {
      const int row = int(l.size());
      ta.emplace_back(row, v, -0.5);
      ta.emplace_back(row, n + 3 * k, -p[v].x());
      ta.emplace_back(row, n + 3 * k + 1, -p[v].y());
      ta.emplace_back(row, n + 3 * k + 2, -1.0);
      l.push_back(-0.5 * p[v].squaredNorm());
      u.push_back(l.back());
    }
  for (int k = 0; k < 3; ++k) {
    ta.emplace_back(int(l.size()), res.fixed[k], 1.0);
    l.push_back(0);
    u.push_back(0);
  }
  SpMat A(Eigen::Index(l.size()), nx);
  A.setFromTriplets(ta.begin(), ta.end());
  QpSolver solver(P, A, o.qp);
  const Eigen::Map<Vec> lv(l.data(), Eigen::Index(l.size())), uv(u.data(), Eigen::Index(u.size()));
  const double R0 = g.size() ? g.lpNorm<Eigen::Infinity>() : 0.0;
  QpSolution s;
  double R_prev = std::numeric_limits<double>::infinity();
  for (int it = 0; it < std::max(1, o.proximal_iterations); ++it) {
    s = solver.solve(2.0 * (Gtg - mu * x_ref), lv, uv, it ? &s.active : nullptr);
    if (s.status == QpStatus::infeasible)
      throw GeometryError("fit_weights: infeasible: no weights keep *1 >= " +
                          std::to_string(o.epsilon) + " on every interior edge of this mesh");
    if (s.status != QpStatus::solved)
      throw GeometryError("fit_weights: the QP solver did not converge (max violation " +
                          std::to_string(s.max_violation) + ")");
    res.proximal_iterations = it + 1;
    const double R = g.size() ? (G * s.x + g).lpNorm<Eigen::Infinity>() : 0.0;
    if (R <= 1e-12 * R0 || R > 0.9 * R_prev) break;  // converged, or at round-off
    R_prev = R;
    x_ref = s.x;
  }
  VertexData<double> w(s.x.data(), s.x.data() + n);
  std::tie(res.residual_before_max, res.residual_before_rms) =
      vertical_residual(m, VertexData<double>(n, 0.0));
  std::tie(res.residual_after_max, res.residual_after_rms) = vertical_residual(m, w);
  const Vec star = sys.S * s.x + sys.c;
  res.min_star = star.size() ? star.minCoeff() : 0;
  for (int r = 0; r < me; ++r)
    res.active_edges += s.active[r] != 0;
  res.segments = K;
  Triangulation& t = res.triangulation;
  t.points = p;
  t.weights = w;
  t.faces = canonical_faces(m.faces);
  for (int i = 0; i < n; ++i)
    if (topo.isolated[i]) t.hidden.push_back(i);
  t.loops = boundary_loops(topo);
  t.supported = m.supported;
  t.support_z.resize(n);
  for (int i = 0; i < n; ++i)
    t.support_z[i] = m.vertices[i].z();
  t.method = TriangulationMethod::given_mesh_flips;
  res.qp = std::move(s);
  return res;
}

}  // namespace vaultgraph::geometry
