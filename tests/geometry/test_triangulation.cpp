// Regular triangulation: CGAL oracle vs the flip algorithm, hidden vertices, concave domains.
#include <catch2/catch.hpp>

#include "geometry/point_set.hpp"
#include "geometry/triangulation.hpp"
#include "geometry/weights.hpp"

using namespace vaultgraph::geometry;

TEST_CASE("triangulation: placeholder", "[geometry]") {
  LayoutParams lp;
  lp.layout = Layout::jittered_grid;
  lp.nx = lp.ny = 10;
  const PointSet ps = make_point_set(Domain::rectangle(0, 0, 1, 1), lp);
  const auto t = regular_triangulation(ps, constant_weights(ps.size(), 0.0));
  REQUIRE(t.hidden.empty());
}
