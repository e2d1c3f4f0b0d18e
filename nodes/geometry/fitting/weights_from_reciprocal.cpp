// Weights from a reciprocal diagram, paper Sec. 3.4 (see weights_from_reciprocal.hpp).
#include "geometry/fitting/weights_from_reciprocal.hpp"

#include <Eigen/OrderingMethods>
#include <Eigen/SVD>
#include <Eigen/SparseQR>
#include <cmath>

#include "geometry/equilibrium/hodge_star_linear.hpp"
#include "geometry/triangulation/point_location.hpp"

namespace vaultgraph::geometry {

using Vec = Eigen::VectorXd;
using SpMat = Eigen::SparseMatrix<double>;

ReciprocalResult weights_from_reciprocal(const Triangulation& t, const EdgeData<double>& r,
                                         const ReciprocalOptions& o) {
  const int n = int(t.points.size());
  const MeshTopology topo = build_topology(n, t.faces);
  if (int(r.size()) != topo.num_edges())
    throw GeometryError("weights_from_reciprocal: " + std::to_string(r.size()) +
                        " force densities for " + std::to_string(topo.num_edges()) + " edges");
  for (int e = 0; e < topo.num_edges(); ++e)
    if (!std::isfinite(r[e]))
      throw GeometryError("weights_from_reciprocal: force density of edge " + std::to_string(e) +
                          " is not finite");
  const auto& p = t.points;
  const HodgeStarLinear hs = hodge_star_linear(p, topo);
  if (hs.edges.empty()) throw GeometryError("weights_from_reciprocal: no interior edge");
  ReciprocalResult res;
  res.interior_edges = int(hs.edges.size());
  std::vector<int> row_of_edge(topo.num_edges(), -1);
  for (int k = 0; k < int(hs.edges.size()); ++k)
    row_of_edge[hs.edges[k]] = k;

  // 1. closure tagging
  std::vector<bool> tagged(hs.edges.size(), false);
  for (int i = 0; i < n; ++i) {
    if (topo.isolated[i]) continue;
    if (topo.on_boundary[i]) {
      ++res.boundary_vertices;
      continue;
    }
    ++res.interior_vertices;
    int first = -1, got = 0;
    for (std::size_t k = 0; k < topo.vertex_edges[i].size() && got < 2; ++k) {
      const int row = row_of_edge[topo.vertex_edges[i][k]];
      if (row < 0 || tagged[row]) continue;
      const Point2 d = (p[topo.vertex_neighbors[i][k]] - p[i]).normalized();
      if (first >= 0) {
        const Point2 d0 = (p[topo.vertex_neighbors[i][first]] - p[i]).normalized();
        if (std::abs(d0.x() * d.y() - d0.y() * d.x()) < 1e-8) continue;  // parallel
      }
      tagged[row] = true;
      if (first < 0) first = int(k);
      ++got;
    }
    if (got < 2) ++res.untagged_vertices;
  }
  // vertices in the system
  std::vector<int> col_of(n, -1), verts;
  int fixed = o.fixed_vertex;
  if (fixed < 0)
    for (int i = 0; i < n && fixed < 0; ++i)
      if (!topo.isolated[i]) fixed = i;
  if (fixed >= n || topo.isolated[fixed])
    throw GeometryError("weights_from_reciprocal: fixed vertex " + std::to_string(fixed) +
                        " is not in the triangulation");
  for (int i = 0; i < n; ++i)
    if (!topo.isolated[i] && i != fixed) {
      col_of[i] = int(verts.size());
      verts.push_back(i);
    }
  res.unknowns = int(verts.size());

  // 2. selected equations (the fixed weight is 0, so its column drops out)
  std::vector<Eigen::Triplet<double>> trip;
  std::vector<double> rhs;
  int row = 0;
  for (int k = 0; k < int(hs.edges.size()); ++k) {
    if (tagged[k]) continue;
    rhs.push_back(r[hs.edges[k]] - hs.c0[k]);
    ++row;
  }
  {
    // assemble rows from hs.A (column-major) in one pass
    std::vector<int> sel(hs.edges.size(), -1);
    int s = 0;
    for (int k = 0; k < int(hs.edges.size()); ++k)
      if (!tagged[k]) sel[k] = s++;
    for (int j = 0; j < hs.A.outerSize(); ++j)
      for (SpMat::InnerIterator it(hs.A, j); it; ++it)
        if (sel[it.row()] >= 0 && col_of[j] >= 0)
          trip.emplace_back(sel[it.row()], col_of[j], it.value());
  }
  res.equations = row;
  SpMat M(row, res.unknowns);
  M.setFromTriplets(trip.begin(), trip.end());

  // rank and kernel of the reduced system
  if (res.unknowns <= o.svd_max_unknowns) {
    const Eigen::MatrixXd Md(M);
    Eigen::BDCSVD<Eigen::MatrixXd> svd(Md);
    const Vec sv = svd.singularValues();
    const double smax = sv.size() ? sv[0] : 0;
    res.rank = 0;
    for (int k = 0; k < sv.size(); ++k)
      if (sv[k] > o.rank_tolerance * smax) {
        ++res.rank;
        res.smallest_nonzero_singular_value = sv[k];
      }
    res.kernel_dimension = res.unknowns - res.rank;
  }

  // 3. prescribe one weighted circumcenter
  const int f = o.fixed_face < 0 ? 0 : o.fixed_face;
  if (f >= int(t.faces.size()))
    throw GeometryError("weights_from_reciprocal: face " + std::to_string(f) + " does not exist");
  const Face& F = t.faces[f];
  const CircumcenterLinear cl = circumcenter_linear(p[F[0]], p[F[1]], p[F[2]]);
  const Point2 target = o.circumcenter ? *o.circumcenter : Point2(cl.c0);
  std::vector<Eigen::Triplet<double>> trip2 = trip;
  for (int d = 0; d < 2; ++d) {
    for (int k = 0; k < 3; ++k)
      if (col_of[F[k]] >= 0) trip2.emplace_back(row + d, col_of[F[k]], cl.C(d, k));
    rhs.push_back(target[d] - cl.c0[d]);
  }
  SpMat M2(row + 2, res.unknowns);
  M2.setFromTriplets(trip2.begin(), trip2.end());
  M2.makeCompressed();
  Eigen::SparseQR<SpMat, Eigen::COLAMDOrdering<int>> qr;
  qr.compute(M2);
  if (qr.info() != Eigen::Success) throw GeometryError("weights_from_reciprocal: sparse QR failed");
  const Vec b = Eigen::Map<Vec>(rhs.data(), Eigen::Index(rhs.size()));
  const Vec x = qr.solve(b);

  res.weights.assign(n, 0.0);
  for (int k = 0; k < res.unknowns; ++k)
    res.weights[verts[k]] = x[k];
  // hidden vertices: lifted 1e-3 h^2 above the lifted triangle containing them (stay hidden)
  bool any_hidden = false;
  for (int i = 0; i < n; ++i)
    any_hidden = any_hidden || topo.isolated[i];
  if (any_hidden) {
    const FaceLocator loc(p, t.faces);
    for (int v = 0; v < n; ++v) {
      if (!topo.isolated[v]) continue;
      const auto hit = loc.locate(p[v], true);
      const Face& G = loc.faces()[hit.face];
      double phi = 0, h2 = 0;
      for (int k = 0; k < 3; ++k) {
        phi += hit.bary[k] * 0.5 * (p[G[k]].squaredNorm() - res.weights[G[k]]);
        h2 = std::max(h2, (p[G[k]] - p[G[(k + 1) % 3]]).squaredNorm());
      }
      res.weights[v] = p[v].squaredNorm() - 2 * (phi + 1e-3 * h2);
    }
  }
  const Vec star = hs.evaluate(res.weights);
  for (int k = 0; k < int(hs.edges.size()); ++k)
    res.residual_max = std::max(res.residual_max, std::abs(star[k] - r[hs.edges[k]]));
  return res;
}

}  // namespace vaultgraph::geometry
