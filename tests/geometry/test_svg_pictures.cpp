// The SVG pictures (svg_pictures.hpp), read back with svg_elements.hpp: every element inside
// the viewBox, one reaction arrow per loaded support ending at it, the vertex classes of a
// triangulation counted, the histogram bars summing to the summary's count, three different
// pictures, and the segment clipping of svg_canvas.hpp against hand-computed ends.
#include <catch2/catch.hpp>
#include <set>
#include <sstream>

#include "fixtures.hpp"
#include "geometry/equilibrium/height_solve.hpp"
#include "geometry/io/svg_canvas.hpp"
#include "geometry/io/svg_pictures.hpp"
#include "svg_elements.hpp"

using namespace vaultgraph::geometry;
using namespace fixtures;

namespace {

struct Solved {
  PowerDiagram d;
  EdgeData<double> r;
  ThrustNetwork net;
};
Solved solved(const PointSet& ps) {
  Solved s;
  s.d = power_dual(regular_triangulation(ps, constant_weights(ps.size(), 0.0)));
  s.r = hodge_star(s.d);
  s.net = solve_heights(s.d, s.r, loads_per_cell_area(s.d, 1.0));
  return s;
}

template <class Write>
svg_test::Picture picture(std::string& text, Write write) {
  std::ostringstream os;
  write(os);
  text = os.str();
  return svg_test::parse(text);
}

}  // namespace

TEST_CASE("svg: the network has one 3D reaction arrow per support, ending at it, in the frame",
          "[geometry][svg]") {
  const Solved s = solved(jittered_square(9, 4, 10.0));  // 10 m square
  std::string text;
  const svg_test::Picture p =
      picture(text, [&](std::ostream& os) { write_network_svg(os, s.net); });
  CHECK(svg_test::outside(p).empty());
  const auto arrows = p.in("reactions", "line");
  const auto dots = p.in("supports", "circle");
  int supports = 0, loaded = 0;
  for (std::size_t i = 0; i < s.net.vertices.size(); ++i) {
    supports += s.net.supported[i];
    loaded += s.net.supported[i] && s.net.reaction_vectors[i].norm() > 0;
  }
  REQUIRE(loaded > supports / 2);
  CHECK(int(arrows.size()) == loaded);  // a support with R_s = 0 has nothing to draw
  CHECK(int(dots.size()) == supports);
  int open = 0;
  for (const auto* c : dots)
    open += c->attr.at("fill") == "white";
  CHECK(open == supports - loaded);
  // each arrow ends on a support dot (the head is at the support)
  std::set<std::pair<std::string, std::string>> heads, centres;
  for (const auto* a : arrows)
    heads.insert({a->attr.at("x2"), a->attr.at("y2")});
  for (std::size_t k = 0, i = 0; i < s.net.vertices.size(); ++i)
    if (s.net.supported[i] && k++ < dots.size() && s.net.reaction_vectors[i].norm() > 0)
      centres.insert({dots[k - 1]->attr.at("cx"), dots[k - 1]->attr.at("cy")});
  CHECK(heads == centres);
  CHECK(int(p.in("network", "line").size()) == int(s.net.edges.size()));
  CHECK_THAT(text, Catch::Contains("kN") && Catch::Contains(" m"));
}

TEST_CASE("svg: a triangulation in plan marks supported, free and hidden vertices",
          "[geometry][svg]") {
  const Solved s = solved(jittered_square(7, 2));
  Triangulation t = s.d.triangulation;
  std::string text;
  const svg_test::Picture p =
      picture(text, [&](std::ostream& os) { write_triangulation_svg(os, t); });
  CHECK(svg_test::outside(p).empty());
  int supported = 0, by_fill_black = 0, by_fill_white = 0;
  for (std::size_t i = 0; i < t.points.size(); ++i)
    supported += t.supported[i];
  for (const auto* c : p.in("vertices", "circle")) {
    by_fill_black += c->attr.at("fill") == "black";
    by_fill_white += c->attr.at("fill") == "white";
  }
  CHECK(by_fill_black == supported);
  CHECK(by_fill_white == int(t.points.size()) - supported - int(t.hidden.size()));
  CHECK(p.in("force-diagram", "line").empty());
}

TEST_CASE("svg: the force diagram's histogram counts exactly the summary's edges",
          "[geometry][svg]") {
  const Solved s = solved(jittered_square(8, 3));
  const ForceDensitySummary sm = summarize_interior(s.r, s.d.topology, 17);
  std::string text;
  const svg_test::Picture p =
      picture(text, [&](std::ostream& os) { write_force_diagram_svg(os, s.d, s.r, sm); });
  CHECK(svg_test::outside(p).empty());
  const auto bars = p.in("histogram", "rect");
  REQUIRE(bars.size() == 17);
  int total = 0;
  for (const auto* b : bars)
    total += std::stoi(b->attr.at("data-count"));
  CHECK(total == sm.count);
  CHECK(sm.count < s.d.topology.num_edges());  // boundary edges are not in the summary
  CHECK(!p.in("force-diagram", "line").empty());
  // the force diagram is the dual turned 90 degrees: each drawn edge parallel to its primal
  const auto primal = p.in("primal", "line");
  const auto dual = p.in("force-diagram", "line");
  int parallel = 0, compared = 0;
  for (int e = 0, k = 0; e < s.d.topology.num_edges(); ++e) {
    if ((s.d.dual_edges[e][0] - s.d.dual_edges[e][1]).norm() == 0) continue;
    const auto* a = primal[e];
    const auto* b = dual[k++];
    const double ax = a->num("x2") - a->num("x1"), ay = a->num("y2") - a->num("y1");
    const double bx = b->num("x2") - b->num("x1"), by = b->num("y2") - b->num("y1");
    const double cross = ax * by - ay * bx, norms = std::hypot(ax, ay) * std::hypot(bx, by);
    if (norms < 4) continue;  // a few px: the 6-digit text is too coarse to compare directions
    ++compared;
    parallel += std::abs(cross) < 1e-3 * norms;
  }
  CHECK(compared > 20);
  CHECK(parallel == compared);
}

TEST_CASE("svg: the three pictures differ and each is the same bytes twice", "[geometry][svg]") {
  const Solved s = solved(jittered_square(6, 5));
  auto render = [&](int which) {
    std::ostringstream os;
    if (which == 0) write_network_svg(os, s.net);
    if (which == 1) write_triangulation_svg(os, s.d.triangulation);
    if (which == 2) write_force_diagram_svg(os, s.d, s.r, summarize_interior(s.r, s.d.topology));
    return os.str();
  };
  CHECK(render(0) != render(1));
  CHECK(render(1) != render(2));
  CHECK(render(0) != render(2));
  for (int k = 0; k < 3; ++k)
    CHECK(render(k) == render(k));
}

TEST_CASE("svg: segments are clipped to their panel (Liang-Barsky)", "[geometry][svg]") {
  // world [0, 10]^2 onto the pixel square [100, 200]^2: 10 px per unit, y down
  const svg::Panel panel(Eigen::AlignedBox2d(Point2(0, 0), Point2(10, 10)), {100, 100, 100, 100});
  CHECK(panel.px_per_unit() == 10);
  CHECK(panel.to_px({0, 0}) == Point2(100, 200));
  CHECK(panel.to_px({10, 10}) == Point2(200, 100));
  Point2 a(50, 150), b(250, 150);  // leaves through the right side
  REQUIRE(panel.clip(a, b));
  CHECK(a == Point2(100, 150));
  CHECK(b == Point2(200, 150));
  a = {150, 0}, b = {150, 300};  // crosses top and bottom
  REQUIRE(panel.clip(a, b));
  CHECK(a == Point2(150, 100));
  CHECK(b == Point2(150, 200));
  a = {0, 0}, b = {300, 30};  // misses the panel
  CHECK(!panel.clip(a, b));
  a = {120, 120}, b = {180, 130};  // inside: unchanged
  REQUIRE(panel.clip(a, b));
  CHECK(a == Point2(120, 120));
  CHECK(b == Point2(180, 130));
  CHECK(svg::round_down_125(7.3) == 5);
  CHECK(svg::round_down_125(0.031) == Approx(0.02));
  CHECK(svg::round_down_125(100) == 100);
}
