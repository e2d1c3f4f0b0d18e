// Plans of circles, arcs and polygons with per-loop spacing, support and sag, and columns
// (issue 13 §4), against exact identities: points on their circle, the regular n-gon's area,
// the circumcircle of three resampled points, global equilibrium with a column.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "fixtures.hpp"
#include "geometry/equilibrium/height_solve.hpp"
#include "geometry/input/boundary_segments.hpp"
#include "geometry/input/free_edges.hpp"
#include "geometry/input/plan.hpp"
#include "geometry/input/polygon.hpp"
#include "geometry/triangulation/predicates.hpp"

using namespace vaultgraph::geometry;
using Catch::Contains;

namespace {

std::vector<Point2> loop_points(const PointSet& ps, int k) {
  std::vector<Point2> q;
  for (int v : ps.loops[k])
    q.push_back(ps.points[v]);
  return q;
}

// circumcentre of a, b, c
Point2 circumcentre(const Point2& a, const Point2& b, const Point2& c) {
  const Point2 B = b - a, C = c - a;
  const double d = 2 * (B.x() * C.y() - B.y() * C.x());
  return a + Point2(C.y() * B.squaredNorm() - B.y() * C.squaredNorm(),
                    B.x() * C.squaredNorm() - C.x() * B.squaredNorm()) /
                 d;
}

// Issue 13's oculus as a plan: [-4, 4]^2, a 32-gon of radius 1.2 (CCW as written) unsupported.
Plan oculus_plan(double sag) {
  Plan plan;
  plan.loops.push_back(polygon_loop({{-4, -4}, {4, -4}, {4, 4}, {-4, 4}}));
  std::vector<Point2> gon;
  for (int k = 0; k < 32; ++k)
    gon.emplace_back(1.2 * std::cos(2 * M_PI * k / 32), 1.2 * std::sin(2 * M_PI * k / 32));
  PlanLoop hole = polygon_loop(gon);
  hole.supported = false;
  hole.sag = sag;
  plan.loops.push_back(hole);
  return plan;
}

std::string position(const Point2& p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%.10g, %.10g)", p.x(), p.y());
  return buf;
}

}  // namespace

TEST_CASE("plan: a circle's points lie on it, at its spacing, and its meshed area is the n-gon's",
          "[plan]") {
  const double r = 1.3, spacing = 0.17;
  const Point2 c(0.4, -0.2);
  Plan plan;
  plan.loops.push_back(polygon_loop({{-3, -3}, {3, -3}, {3, 3}, {-3, 3}}));
  plan.loops.push_back(circle_loop(c, r));
  plan.loops[1].spacing = spacing;
  LayoutParams lp;
  lp.nx = lp.ny = 25;
  const PointSet ps = make_point_set(plan, lp);
  const std::vector<Point2> rim = loop_points(ps, 1);
  const int n = int(rim.size());
  // four quarter arcs of ceil((pi r / 2) / spacing) parts each
  const int quarter = int(std::ceil(M_PI * r / 2 / spacing));
  REQUIRE(n == 4 * quarter);
  for (const Point2& q : rim)
    CHECK(std::abs((q - c).norm() - r) <= 1e-14 * r * 4);
  // equal arcs: every chord 2 r sin(pi / n); arc spacing 2 pi r / n within the count's rounding
  for (int j = 0; j < n; ++j)
    CHECK(std::abs((rim[(j + 1) % n] - rim[j]).norm() - 2 * r * std::sin(M_PI / n)) <= 1e-13);
  const double arc = 2 * M_PI * r / n;
  CHECK(arc <= spacing);
  CHECK(arc > spacing * (M_PI * r / 2) / (M_PI * r / 2 + spacing));  // L / ceil(L / s)
  // the hole's polygon is the regular n-gon: area n r^2 sin(2 pi / n) / 2 (exact), short of
  // pi r^2 by the polygonal error only
  const double ngon = n * r * r * std::sin(2 * M_PI / n) / 2;
  CHECK(std::abs(-signed_area(rim) - ngon) <= 1e-13 * ngon);
  // the meshed plan: the triangles' areas sum to 36 - the n-gon, i.e. 36 - pi r^2 plus the
  // polygonal error pi r^2 - ngon (0 < error < pi r^2 (2 pi / n)^2 / 6)
  const Triangulation t = regular_triangulation(ps, VertexData<double>(ps.size(), 0.0));
  double meshed = 0;
  for (const auto& f : t.faces)
    meshed += cross(t.points[f[0]], t.points[f[1]], t.points[f[2]]) / 2;
  CHECK(std::abs(meshed - (36 - ngon)) <= 1e-12 * 36);
  const double error = meshed - (36 - M_PI * r * r);
  CHECK(error > 0);
  CHECK(error < M_PI * r * r * std::pow(2 * M_PI / n, 2) / 6);
  // every rim vertex a strict right turn of the CW hole (the domain is outside the circle)
  for (int j = 0; j < n; ++j)
    CHECK(orientation(rim[(j + n - 1) % n], rim[j], rim[(j + 1) % n]) < 0);
}

TEST_CASE("plan: an outer circle is convex and meshes to the inscribed n-gon", "[plan]") {
  Plan plan;
  plan.loops.push_back(circle_loop({0, 0}, 2.0));
  LayoutParams lp;
  lp.nx = lp.ny = 21;  // spacing 0.2: ceil(pi / 0.2) = 16 parts per quarter
  const PointSet ps = make_point_set(plan, lp);
  REQUIRE(ps.loops[0].size() == 64);
  CHECK(ps.convex);
  CHECK(signed_area(loop_points(ps, 0)) ==
        Approx(64 * 4 * std::sin(2 * M_PI / 64) / 2).epsilon(1e-14));
  for (int i = 0; i < ps.size(); ++i)
    CHECK(ps.points[i].norm() <= 2 * (1 + 1e-15));
}

TEST_CASE("plan: an arc by centre and degrees is the arc through three of its points", "[plan]") {
  const Point2 c(1, 2);
  const double r = 0.8;
  auto at = [&](double deg) -> Point2 {
    return c + r * Point2(std::cos(deg * M_PI / 180), std::sin(deg * M_PI / 180));
  };
  for (const auto& [from, to] : {std::pair{30.0, 200.0}, {-45.0, 45.0}, {10.0, 340.0}}) {
    INFO("arc " << from << " .. " << to);
    const PlanLoop a = arc_loop(c, r, from, to);
    const PlanLoop b = arc_loop(at(from), at(0.5 * (from + to) + 7), at(to));
    REQUIRE(a.corners.size() == 2);
    CHECK((a.corners[0] - b.corners[0]).norm() < 1e-15);
    CHECK(b.bulge[0] == Approx(a.bulge[0]).epsilon(1e-12));
    // sagitta / chord of a circular segment of central angle span: (1 - cos(span/2)) /
    // (2 sin(span/2)); the CCW arc bulges right of its chord
    const double span = (to - from) * M_PI / 180;
    CHECK(-a.bulge[0] ==
          Approx((1 - std::cos(span / 2)) / (2 * std::sin(span / 2))).epsilon(1e-14));
    // its resampled points on the circle, spacing within the count's rounding
    const std::vector<Point2> q = sample_edge(a.corners[0], a.corners[1], a.bulge[0], 0.05);
    const int parts = int(q.size());
    CHECK(parts == int(std::ceil(r * span / 0.05)));
    for (const Point2& p : q)
      CHECK(std::abs((p - c).norm() - r) <= 1e-15 * 8);
    for (int j = 0; j + 1 < parts; ++j)
      CHECK((q[j + 1] - q[j]).norm() == Approx(2 * r * std::sin(span / parts / 2)).epsilon(1e-12));
  }
  CHECK_THROWS_WITH(arc_loop({0, 0}, {1, 1}, {2, 2}), Contains("collinear"));
  CHECK_THROWS_WITH(arc_loop(c, r, 10, 10), Contains("0 < to - from < 360"));
  // an arc loop (a circular segment) as the outer boundary meshes
  Plan plan;
  plan.loops.push_back(arc_loop(c, r, 200, 340));
  LayoutParams lp;
  lp.nx = lp.ny = 15;
  CHECK_NOTHROW(make_point_set(plan, lp));
}

// Issue 13 §4: a free edge's sag is the designer's fraction of the chord, whatever the
// lattice; the oculus with an unsupported rim stays valid from nx = 9 to 129.
TEST_CASE("plan: per-loop sag, the oculus with an unsupported rim is valid at every nx 9..129",
          "[plan][free_edges]") {
  // the 32-gon's corners turn by 2 pi / 32: two arcs of half-angle theta keep them concave
  // for 2 theta < 2 pi / 32; sag 0.02 is theta = 2 atan(0.04) = 0.080 < 0.098
  for (const double sag : {0.02, std::numeric_limits<double>::quiet_NaN()}) {
    // the default: 0.1, reduced to half-angle 0.4 x the turn (sag tan(0.2 pi / 32) / 2)
    const double expected = std::isnan(sag) ? std::tan(0.4 * 2 * M_PI / 32 / 2) / 2 : sag;
    for (int nx = 9; nx <= 129; ++nx) {
      INFO("sag " << sag << ", nx = " << nx);
      PlanPlacement where;
      LayoutParams lp;
      lp.nx = lp.ny = nx;
      const PointSet ps = make_point_set(oculus_plan(sag), lp, &where);
      REQUIRE_NOTHROW(check_unsupported_concave(ps, &where));
      const auto& L = ps.loops[1];
      const int m = int(L.size());
      for (int j = 0; j < m; ++j) {
        CHECK_FALSE(ps.supported[L[j]]);
        CHECK(orientation(ps.points[L[(j + m - 1) % m]], ps.points[L[j]],
                          ps.points[L[(j + 1) % m]]) < 0);
      }
      // each edge of the 32-gon as written: its resampled points on one circle through its
      // corners whose sag (circumcircle of corner, point, corner) is sag x chord
      for (int i = 0; i < 32; ++i) {
        const int p0 = where.corner_position[1][i], p1 = where.corner_position[1][(i + 1) % 32];
        const Point2 a = where.corners[1][i], b = where.corners[1][(i + 1) % 32];
        REQUIRE(ps.points[L[p0]] == a);
        REQUIRE(ps.points[L[p1]] == b);
        const double chord = (b - a).norm();
        // the loop runs CW (reversed): from corner i + 1 back to corner i
        for (int p = p1 + 1; p < (p0 == 0 ? m : p0); ++p) {
          const Point2 q = ps.points[L[p]];
          const Point2 o = circumcentre(a, q, b);
          const double R = (a - o).norm();
          const double s = R - (o - 0.5 * (a + b)).norm();  // the arc is the minor one
          CHECK(std::abs(s - expected * chord) <= 1e-12 * chord);
          CHECK(q.norm() > 0.5 * (a + b).norm());  // into the domain, away from the opening
        }
      }
      // the power dual of the closed segment's weights exists
      const Triangulation t =
          regular_triangulation(ps, close_segments(ps, VertexData<double>(ps.size(), 0.0)));
      CHECK_NOTHROW(power_dual(t));
    }
  }
}

TEST_CASE("plan: a free edge left straight (sag 0) is named by its loop and written corners",
          "[plan][free_edges]") {
  PlanPlacement where;
  LayoutParams lp;
  lp.nx = lp.ny = 101;
  const Plan plan = oculus_plan(0.0);
  const PointSet ps = make_point_set(plan, lp, &where);
  std::string message;
  try {
    check_unsupported_concave(ps, &where);
  } catch (const GeometryError& e) {
    message = e.what();
  }
  INFO(message);
  REQUIRE_THAT(message, Contains("loop 1 (hole 0), on the edge from corner "));
  REQUIRE_THAT(message, Contains("sag > 0"));
  // the two corners named are neighbours as written, at the positions written
  const auto& gon = plan.loops[1].corners;
  bool named = false;
  for (int i = 0; i < 32; ++i) {
    const int j = (i + 31) % 32;  // the loop runs CW: corner i, then corner i - 1
    named = named ||
            message.find("corner " + std::to_string(i) + " " + position(gon[i]) + " to corner " +
                         std::to_string(j) + " " + position(gon[j])) != std::string::npos;
  }
  CHECK(named);
  // a sag that turns the corners convex (2 theta > 2 pi / 32) names a corner as written
  const PointSet too_much = make_point_set(oculus_plan(0.1), lp, &where);
  CHECK_THROWS_WITH(check_unsupported_concave(too_much, &where),
                    Contains("loop 1 (hole 0), corner ") && Contains("unsupported but convex"));
}

TEST_CASE("plan: columns are supported sites, a column in an opening, outside or on a site fails",
          "[plan][columns]") {
  Plan plan;
  plan.loops.push_back(polygon_loop({{0, 0}, {6, 0}, {6, 4}, {0, 4}}));
  plan.loops.push_back(circle_loop({4.5, 2}, 0.6));
  plan.columns = {{2.05, 1.93}, {2.0, 3.1}};
  LayoutParams lp;
  lp.nx = 25, lp.ny = 17;  // spacing 0.25
  PlanPlacement where;
  const PointSet ps = make_point_set(plan, lp, &where);
  REQUIRE(where.column_vertex.size() == 2);
  for (int i = 0; i < 2; ++i) {
    const int v = where.column_vertex[i];
    CHECK(ps.points[v] == plan.columns[i]);
    CHECK(ps.supported[v]);
    CHECK_FALSE(ps.boundary_flags()[v]);
    for (int u = 0; u < ps.size(); ++u)
      if (u != v) CHECK((ps.points[u] - ps.points[v]).norm() >= 0.125);
  }
  int supported = 0;
  for (int u = 0; u < ps.size(); ++u)
    supported += ps.supported[u];
  CHECK(supported == int(ps.loops[0].size() + ps.loops[1].size() + 2));

  auto fails = [&](std::vector<Point2> columns) {
    Plan p = plan;
    p.columns = std::move(columns);
    try {
      make_point_set(p, lp);
    } catch (const GeometryError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK_THAT(fails({{1, 1}, {4.6, 2.1}}), Contains("column 1 (4.6, 2.1) lies in hole 0"));
  CHECK_THAT(fails({{7, 1}}), Contains("column 0 (7, 1) lies outside the outer loop"));
  CHECK_THAT(fails({{1, 1}, {1.05, 1}}),
             Contains("column 1 (1.05, 1) is 0.05 from column 0 (1, 1)") &&
                 Contains("on top of another site"));
  CHECK_THAT(fails({{3, 0.05}}), Contains("from the outer loop") && Contains("boundary site"));
}

TEST_CASE("plan: a column carries its reaction, the reactions sum to the total load",
          "[plan][columns][reactions]") {
  Plan plan;
  plan.loops.push_back(polygon_loop({{0, 0}, {4, 0}, {4, 4}, {0, 4}}));
  plan.columns = {{2.02, 1.97}};
  LayoutParams lp;
  lp.nx = lp.ny = 17;
  PlanPlacement where;
  PointSet ps = make_point_set(plan, lp, &where);
  const int col = where.column_vertex[0];
  ps.support_z[col] = 0.3;  // the column's top
  const PowerDiagram d = power_dual(regular_triangulation(ps, VertexData<double>(ps.size(), 0.0)));
  const ThrustNetwork net = solve_heights(d, hodge_star(d), loads_per_cell_area(d, 1.0));
  CHECK(net.vertices[col].z() == Approx(0.3).epsilon(1e-14));
  double load = 0, reaction = 0, boundary_reaction = 0;
  for (std::size_t i = 0; i < net.vertices.size(); ++i) {
    load += net.loads[i];
    reaction += net.reaction_vectors[i].z();
    if (ps.boundary_flags()[i]) boundary_reaction += net.reaction_vectors[i].z();
  }
  CHECK(reaction == Approx(load).epsilon(1e-12));
  // the column takes what the boundary does not: its reaction closes the balance
  CHECK(net.reaction_vectors[col].z() == Approx(load - boundary_reaction).epsilon(1e-12));
  CHECK(net.reaction_vectors[col].z() > 0.01 * load);
}

TEST_CASE("plan: walls stay straight and supported on a free loop, its other edges bow",
          "[plan][walls]") {
  // a barrel vault's plan: [0, 6] x [0, 4] unsupported (sag 0.1) but for its walls y = 0 and
  // y = 4; the free ends x = 0 and x = 6 arch into the vault by 0.1 x 4 at every lattice size
  Plan plan;
  plan.loops.push_back(polygon_loop({{0, 0}, {6, 0}, {6, 4}, {0, 4}}));
  plan.loops[0].supported = false;
  plan.loops[0].sag = 0.1;
  plan.walls = {{{0, 0}, {6, 0}}, {{6, 4}, {0, 4}}};
  for (int nx = 7; nx <= 61; nx += 6) {
    INFO("nx = " << nx);
    LayoutParams lp;
    lp.nx = nx, lp.ny = (nx - 1) * 2 / 3 + 1;
    PlanPlacement where;
    const PointSet ps = make_point_set(plan, lp, &where);
    REQUIRE_NOTHROW(check_unsupported_concave(ps, &where));
    for (int v : ps.loops[0]) {
      const Point2 p = ps.points[v];
      const bool wall = p.y() == 0 || p.y() == 4;
      CHECK(ps.supported[v] == wall);
      if (wall) continue;
      // on the arc of an end: circumcircle with its corners, sag 0.4
      const double x0 = p.x() < 3 ? 0.0 : 6.0;
      const Point2 o = circumcentre({x0, 0}, p, {x0, 4});
      const double R = (o - Point2(x0, 0)).norm();
      CHECK(std::abs(R - (o - Point2(x0, 2)).norm() - 0.4) <= 1e-12 * 4);
      CHECK(std::abs(p.x() - x0) > 0);
      CHECK(std::abs(p.x() - 3) < 3);  // into the vault
    }
    const Triangulation t =
        regular_triangulation(ps, close_segments(ps, VertexData<double>(ps.size(), 0.0)));
    CHECK_NOTHROW(power_dual(t));
  }
  Plan off = plan;
  off.walls.push_back({{1, 1}, {2, 1}});
  CHECK_THROWS_WITH(make_point_set(off, LayoutParams{}),
                    Contains("wall 2 (1, 1) - (2, 1) lies along no straight edge"));
}
