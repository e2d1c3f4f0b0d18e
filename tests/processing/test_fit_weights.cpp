// Weights from a self-supporting mesh and from a reciprocal diagram (paper Sec. 3.4, Prop. 1).
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>

#include "geometry/equilibrium/height_solve.hpp"
#include "geometry/fitting/fit_weights.hpp"
#include "geometry/fitting/weights_from_reciprocal.hpp"
#include "geometry/triangulation/mesh_topology.hpp"
#include "setups.hpp"

using namespace vaultgraph::geometry;

namespace {

FitMesh mesh_of(const ThrustNetwork& net) {
  FitMesh m;
  m.vertices = net.vertices;
  m.faces = net.faces;
  m.supported = net.supported;
  m.loads = net.loads;
  return m;
}

ThrustNetwork forward(const PointSet& ps, const VertexData<double>& w) {
  const Triangulation t = regular_triangulation(ps, w);
  const PowerDiagram d = power_dual(t);
  return solve_heights(d, hodge_star(d), loads_per_cell_area(d, 1.0));
}

}  // namespace

TEST_CASE("fit_weights: a mesh made by HeightSolve from known weights is fitted to zero residual",
          "[fit]") {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const PointSet ps = setups::grid(10, 1.0, seed);
    const ThrustNetwork net = forward(ps, setups::rough_weights(ps, 1.0 / 9, 0.2, seed + 7));
    const FitMesh m = mesh_of(net);
    const FitWeightsResult r = fit_weights(m);
    INFO("seed " << seed << ": residual " << r.residual_before_max << " -> "
                 << r.residual_after_max);
    CHECK(r.residual_before_max > 1e-3);
    CHECK(r.residual_after_max < 1e-9 * r.residual_before_max + 1e-12);
    CHECK(r.min_star >= -1e-12);
    CHECK(r.triangulation.faces == canonical_faces(net.faces));
    // independent check: the force densities of the fitted weights reproduce the heights
    const PowerDiagram d = power_dual(r.triangulation);
    const ThrustNetwork again = solve_heights(d, hodge_star(d), m.loads);
    for (std::size_t i = 0; i < m.vertices.size(); ++i)
      if (!net.hidden[i]) CHECK(again.vertices[i].z() == Approx(m.vertices[i].z()).margin(1e-8));
  }
}

TEST_CASE("fit_weights: a mesh with an unsupported boundary segment (Fig. 10) is fitted too",
          "[fit]") {
  // the segment's tuple (a, b, h) joins the unknowns; its edges carry force
  const setups::Fig10 f = setups::fig10(9);
  const PowerDiagram d0 = power_dual(f.t);
  REQUIRE(d0.segments.size() == 1);
  const ThrustNetwork net = solve_heights(d0, hodge_star(d0), loads_per_cell_area(d0, 1.0));
  const FitMesh m = mesh_of(net);
  const FitWeightsResult r = fit_weights(m);
  INFO("residual " << r.residual_before_max << " -> " << r.residual_after_max << ", " << r.qp.method
                   << ", kkt " << r.qp.kkt_residual << ", active " << r.active_edges);
  CHECK(r.segments == 1);
  CHECK(r.residual_before_max > 1e-3);
  CHECK(r.residual_after_max < 1e-9 * r.residual_before_max + 1e-12);
  CHECK(r.min_star >= -1e-12);
  // the fitted weights close the segment (power_dual checks it) and reproduce the heights
  const PowerDiagram d = power_dual(r.triangulation);
  REQUIRE(d.segments.size() == 1);
  CHECK(d.segments[0].vertices == d0.segments[0].vertices);
  const EdgeData<double> rs = hodge_star(d);
  for (int e = 0; e < d.topology.num_edges(); ++e)
    if (d.edge_segment[e] >= 0) CHECK(rs[e] > 0);  // the segment's boundary edges carry force
  const ThrustNetwork again = solve_heights(d, rs, m.loads);
  for (std::size_t i = 0; i < m.vertices.size(); ++i)
    CHECK(again.vertices[i].z() == Approx(m.vertices[i].z()).margin(1e-8));
}

TEST_CASE("fit_weights: bad inputs give clear errors", "[fit]") {
  const PointSet ps = setups::grid(6, 1.0, 1);
  FitMesh m = mesh_of(forward(ps, VertexData<double>(ps.size(), 0.0)));
  FitMesh none = m;
  none.supported.assign(m.vertices.size(), false);
  CHECK_THROWS_WITH(fit_weights(none), Catch::Contains("unsupported"));
  // a vertex on a straight boundary edge (outside angle pi) cannot hang free
  FitMesh straight = m;
  int v = -1;
  for (int i = 0; i < int(m.vertices.size()) && v < 0; ++i)
    if (m.supported[i] && std::abs(m.vertices[i].x()) < 1e-12 && m.vertices[i].y() > 0.1 &&
        m.vertices[i].y() < 0.9)
      v = i;
  REQUIRE(v >= 0);
  straight.supported[v] = false;
  CHECK_THROWS_WITH(fit_weights(straight),
                    Catch::Contains("boundary vertex " + std::to_string(v)) &&
                        Catch::Contains("unsupported but convex"));
  FitMesh sizes = m;
  sizes.loads.resize(3);
  CHECK_THROWS_WITH(fit_weights(sizes), Catch::Contains("3 loads"));
  FitMesh nonmanifold = m;
  nonmanifold.faces.push_back(nonmanifold.faces[0]);
  CHECK_THROWS_AS(fit_weights(nonmanifold), GeometryError);
}

TEST_CASE("weights_from_reciprocal: recovers w up to w + 2a.p + k, kernel dimension 2",
          "[reciprocal]") {
  for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    const PointSet ps = setups::grid(9 + int(seed), 1.0, seed);
    const Triangulation t =
        regular_triangulation(ps, setups::rough_weights(ps, 1.0 / 9, 0.2, seed + 3));
    const PowerDiagram d = power_dual(t);
    const EdgeData<double> r = hodge_star(d);
    const ReciprocalResult res = weights_from_reciprocal(t, r);
    INFO("seed " << seed << ": " << res.equations << " equations, " << res.unknowns
                 << " unknowns, rank " << res.rank);
    CHECK(res.untagged_vertices == 0);
    CHECK(res.kernel_dimension == 2);
    CHECK(res.residual_max < 1e-8);
    // w_rec - w = 2 a.p + k: fit the affine function, the rest is round-off
    std::vector<int> used;
    for (int i = 0; i < ps.size(); ++i)
      if (!d.topology.isolated[i]) used.push_back(i);
    Eigen::MatrixXd M(used.size(), 3);
    Eigen::VectorXd b(used.size());
    for (std::size_t k = 0; k < used.size(); ++k) {
      const int i = used[k];
      M.row(Eigen::Index(k)) << t.points[i].x(), t.points[i].y(), 1.0;
      b[Eigen::Index(k)] = res.weights[i] - t.weights[i];
    }
    const Eigen::VectorXd c = M.colPivHouseholderQr().solve(b);
    CHECK((M * c - b).lpNorm<Eigen::Infinity>() < 1e-9);
  }
}

TEST_CASE("weights_from_reciprocal: the equation count is N_f - N_i - 1", "[reciprocal]") {
  const PointSet ps = setups::grid(8, 1.0, 6);
  const Triangulation t = regular_triangulation(ps, VertexData<double>(ps.size(), 0.0));
  const ReciprocalResult res = weights_from_reciprocal(t, hodge_star(power_dual(t)));
  CHECK(res.equations == int(t.faces.size()) - res.interior_vertices - 1);
  CHECK(res.equations == res.interior_edges - 2 * res.interior_vertices);
  CHECK_THROWS_WITH(weights_from_reciprocal(t, EdgeData<double>(4, 0.0)),
                    Catch::Contains("4 force densities"));
}
