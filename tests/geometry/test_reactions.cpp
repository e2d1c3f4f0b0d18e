// Support reactions as 3D vectors (issue 13 §3): global equilibrium of the whole network,
// an analytic truss and support loops (the SVG arrows: test_svg_pictures.cpp).
#include <catch2/catch.hpp>
#include <cmath>

#include "fixtures.hpp"
#include "geometry/equilibrium/height_solve.hpp"
#include "geometry/equilibrium/network_metrics.hpp"
#include "geometry/input/boundary_segments.hpp"

using namespace vaultgraph::geometry;
using namespace fixtures;

namespace {
ThrustNetwork solved(const PointSet& ps, const VertexData<double>& w) {
  const PowerDiagram d = power_dual(regular_triangulation(ps, w));
  return solve_heights(d, hodge_star(d), loads_per_cell_area(d, 1.0));
}
// sum of the reaction vectors against the total load; the horizontal scale is sum |H_s|
void require_global_equilibrium(const ThrustNetwork& net) {
  Point3 sum = Point3::Zero();
  double load = 0, scale = 0;
  for (std::size_t i = 0; i < net.vertices.size(); ++i) {
    load += net.loads[i];
    sum += net.reaction_vectors[i];
    scale += net.reaction_vectors[i].head<2>().norm();
    if (!net.supported[i]) REQUIRE(net.reaction_vectors[i] == Point3::Zero());
  }
  INFO("sum of reactions " << sum.transpose() << ", total load " << load);
  REQUIRE(scale > 0);
  REQUIRE(std::abs(sum.x()) <= 1e-12 * scale);
  REQUIRE(std::abs(sum.y()) <= 1e-12 * scale);
  REQUIRE(sum.z() == Approx(load).epsilon(1e-12));
}
}  // namespace

TEST_CASE("reactions: the 3D reactions sum to the total load vertically and to zero horizontally",
          "[geometry][reactions]") {
  SECTION("all boundary vertices supported, random weights") {
    const PointSet ps = jittered_square(12, 3);
    require_global_equilibrium(solved(ps, random_scaled_weights(ps, 1.0 / 11, 0.5, 3)));
  }
  SECTION("an unsupported concave segment between supports (weights from close_segments)") {
    PointSet ps = square_with_concave_top();
    int freed = 0;
    for (int i = 0; i < ps.size(); ++i)
      if (ps.points[i].y() > 0.6 && ps.points[i].x() > 1e-9 && ps.points[i].x() < 1 - 1e-9 &&
          ps.boundary_flags()[i])
        ps.supported[i] = false, ++freed;
    REQUIRE(freed == 7);
    require_global_equilibrium(
        solved(ps, close_segments(ps, random_weights(ps.size(), 0, 0.003, 11))));
  }
}

TEST_CASE("reactions: a loaded vertex on four struts has the statics textbook's reactions",
          "[geometry][reactions]") {
  // free vertex 0 at the origin, supports at (2, 0), (0, 1), (-2, 0), (0, -1) on z = 0,
  // force densities r = (1, 3, 1, 3): z_0 = F / sum r = 10 / 8; support s carries
  // R_s = r_s (p_0 - p_s) horizontally and r_s z_0 vertically (equilibrium of vertex s)
  ThrustNetwork net;
  net.vertices = {{0, 0, 1.25}, {2, 0, 0}, {0, 1, 0}, {-2, 0, 0}, {0, -1, 0}};
  net.edges = {{0, 1}, {0, 2}, {0, 3}, {0, 4}};
  net.force_densities = {1, 3, 1, 3};
  net.loads = {10, 0, 0, 0, 0};
  net.supported = {false, true, true, true, true};
  net.hidden.assign(5, false);
  complete_equilibrium(net);
  REQUIRE(net.residual_max < 1e-14);
  const std::vector<Point3> expected = {
      {0, 0, 0}, {-2, 0, 1.25}, {0, -3, 3.75}, {2, 0, 1.25}, {0, 3, 3.75}};
  for (int i = 0; i < 5; ++i) {
    INFO("vertex " << i);
    REQUIRE((net.reaction_vectors[i] - expected[i]).norm() < 1e-14);
  }
  const NetworkMetrics m = network_metrics(net);
  REQUIRE(m.max_horizontal_reaction == Approx(3.0));
  REQUIRE(m.horizontal_thrust == Approx(10.0));
  // no edge joins two supports: four loops of one support each
  REQUIRE(m.support_loops.size() == 4);
  REQUIRE(m.max_loop_thrust == Approx(3.0));
  REQUIRE(m.support_loops[1].vertices == std::vector<int>{2});
  REQUIRE((m.support_loops[1].resultant - expected[2]).norm() < 1e-14);
}

TEST_CASE("reactions: a supported boundary is one support loop carrying all the thrust",
          "[geometry][reactions]") {
  const PointSet ps = jittered_square(10, 4);
  const ThrustNetwork net = solved(ps, constant_weights(ps.size(), 0.0));
  const NetworkMetrics m = network_metrics(net);
  int supports = 0;
  for (int i = 0; i < ps.size(); ++i)
    supports += ps.supported[i];
  REQUIRE(m.support_loops.size() == 1);
  REQUIRE(int(m.support_loops[0].vertices.size()) == supports);
  REQUIRE(m.max_loop_thrust == Approx(m.horizontal_thrust).epsilon(1e-12));
  // the loop's resultant is the whole load, straight up
  REQUIRE(m.support_loops[0].resultant.z() == Approx(m.total_load).epsilon(1e-12));
  REQUIRE(std::abs(m.support_loops[0].resultant.x()) < 1e-12 * m.horizontal_thrust);
}
