// FitWeights, paper Sec. 3.4 (see fit_weights.hpp).
#include "geometry/fit_weights.hpp"

#include <cmath>
#include <limits>

#include "geometry/hodge_star_linear.hpp"
#include "geometry/mesh_topology.hpp"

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

// G (free rows x #V) and g with residual R = G w + g.
void residual_system(const FitMesh& m, const MeshTopology& topo, const HodgeStarLinear& hs,
                     SpMat& G, Vec& g, std::vector<int>& free_rows) {
  const int n = int(m.vertices.size());
  std::vector<int> row_of(n, -1);
  free_rows.clear();
  for (int i = 0; i < n; ++i)
    if (!m.supported[i] && !topo.isolated[i]) {
      row_of[i] = int(free_rows.size());
      free_rows.push_back(i);
    }
  // D: free rows x hs rows, D_{i,e} = z_i - z_j
  std::vector<Eigen::Triplet<double>> td;
  for (int r = 0; r < int(hs.edges.size()); ++r) {
    const auto [a, b] = topo.edges[hs.edges[r]];
    const double dz = m.vertices[a].z() - m.vertices[b].z();
    if (row_of[a] >= 0) td.emplace_back(row_of[a], r, dz);
    if (row_of[b] >= 0) td.emplace_back(row_of[b], r, -dz);
  }
  SpMat D(Eigen::Index(free_rows.size()), hs.A.rows());
  D.setFromTriplets(td.begin(), td.end());
  G = D * hs.A;
  g = D * hs.c0;
  for (std::size_t k = 0; k < free_rows.size(); ++k)
    g[Eigen::Index(k)] -= m.loads[free_rows[k]];
}

}  // namespace

std::pair<double, double> vertical_residual(const FitMesh& m, const VertexData<double>& w) {
  check(m);
  const MeshTopology topo = build_topology(int(m.vertices.size()), m.faces);
  const HodgeStarLinear hs = hodge_star_linear(xy(m), topo);
  SpMat G;
  Vec g;
  std::vector<int> rows;
  residual_system(m, topo, hs, G, g, rows);
  const Vec R = G * Eigen::Map<const Vec>(w.data(), Eigen::Index(w.size())) + g;
  if (R.size() == 0) return {0.0, 0.0};
  return {R.lpNorm<Eigen::Infinity>(), std::sqrt(R.squaredNorm() / double(R.size()))};
}

FitWeightsResult fit_weights(const FitMesh& m, const FitWeightsOptions& o) {
  check(m);
  const int n = int(m.vertices.size());
  const MeshTopology topo = build_topology(n, m.faces);
  const VertexData<Point2> p = xy(m);
  int nsup = 0;
  for (int i = 0; i < n; ++i) {
    if (topo.on_boundary[i] && !m.supported[i])
      throw GeometryError("fit_weights: boundary vertex " + std::to_string(i) +
                          " is unsupported (only supported boundaries are handled)");
    nsup += m.supported[i] && !topo.isolated[i];
  }
  if (nsup == 0) throw GeometryError("fit_weights: the mesh has no supported vertex");
  const HodgeStarLinear hs = hodge_star_linear(p, topo);
  SpMat G;
  Vec g;
  std::vector<int> rows;
  residual_system(m, topo, hs, G, g, rows);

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
  SpMat I(n, n);
  I.setIdentity();
  const SpMat P = 2.0 * (GtG + mu * I);
  const Vec q = 2.0 * (G.transpose() * g);

  const double inf = std::numeric_limits<double>::infinity();
  std::vector<Eigen::Triplet<double>> ta;
  for (int j = 0; j < hs.A.outerSize(); ++j)
    for (SpMat::InnerIterator it(hs.A, j); it; ++it)
      ta.emplace_back(int(it.row()), j, it.value());
  const int me = int(hs.A.rows());
  for (int k = 0; k < 3; ++k)
    ta.emplace_back(me + k, res.fixed[k], 1.0);
  SpMat A(me + 3, n);
  A.setFromTriplets(ta.begin(), ta.end());
  Vec l(me + 3), u(me + 3);
  for (int r = 0; r < me; ++r) {
    l[r] = o.epsilon - hs.c0[r];
    u[r] = inf;
  }
  for (int k = 0; k < 3; ++k)
    l[me + k] = u[me + k] = 0;
  QpSolver solver(P, A, o.qp);
  QpSolution s = solver.solve(q, l, u);
  if (s.status == QpStatus::infeasible)
    throw GeometryError("fit_weights: infeasible: no weights keep *1 >= " +
                        std::to_string(o.epsilon) + " on every interior edge of this mesh");
  if (s.status != QpStatus::solved)
    throw GeometryError("fit_weights: the QP solver did not converge (max violation " +
                        std::to_string(s.max_violation) + ")");
  VertexData<double> w(s.x.data(), s.x.data() + n);
  std::tie(res.residual_before_max, res.residual_before_rms) =
      vertical_residual(m, VertexData<double>(n, 0.0));
  std::tie(res.residual_after_max, res.residual_after_rms) = vertical_residual(m, w);
  const Vec star = hs.evaluate(w);
  res.min_star = star.size() ? star.minCoeff() : 0;
  for (int r = 0; r < me; ++r)
    res.active_edges += s.active[r] != 0;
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
