// Section cuts (nodes/geometry/io/section_svg): a network on the middle surface of a dome cut
// by a vertical plane; the crossing points lie on the plane, in order along the cut, between
// the intrados and the extrados; the supports are the two rim crossings. Set
// VAULTGRAPH_SECTION_SVG=FILE to write the picture (to look at it).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <fstream>

#include "geometry/assessment/parametric_envelopes.hpp"
#include "geometry/io/section_svg.hpp"

using namespace vaultgraph::geometry;

namespace {

struct Network {
  VertexData<Point3> points;
  std::vector<Edge> edges;
  VertexData<bool> supported;
};

/// Rings of a polar grid on the dome's middle surface, the rim (r = R) supported.
Network dome_network(const Envelope& dome, double R, int rings, int sectors) {
  Network n;
  n.points.push_back(Point3(0, 0, dome.middle(Point2::Zero())));
  n.supported.push_back(false);
  for (int k = 1; k <= rings; ++k)
    for (int j = 0; j < sectors; ++j) {
      const double r = R * k / rings, th = 2 * M_PI * (j + 0.5 * (k % 2)) / sectors;
      const Point2 p(r * std::cos(th), r * std::sin(th));
      n.points.push_back(Point3(p.x(), p.y(), dome.middle(p)));
      n.supported.push_back(k == rings);
    }
  auto id = [&](int k, int j) { return k == 0 ? 0 : 1 + (k - 1) * sectors + (j % sectors); };
  auto edge = [&](int u, int v) { n.edges.push_back({std::min(u, v), std::max(u, v)}); };
  for (int k = 1; k <= rings; ++k)
    for (int j = 0; j < sectors; ++j) {
      edge(id(k, j), id(k, j + 1));
      if (k > 1)
        edge(id(k, j), id(k - 1, j)), edge(id(k, j), id(k - 1, j + (k % 2 ? 1 : -1) + sectors));
      else
        edge(id(k, j), 0);
    }
  return n;
}

}  // namespace

TEST_CASE("section cut: crossings on the plane, ordered, between intrados and extrados",
          "[envelope][section]") {
  DomeParams p;
  p.radius = 5, p.rise = 5, p.thickness = 0.5;
  const auto dome = make_dome_envelope(p);
  Network net = dome_network(*dome, 5, 24, 96);
  const Point2 a(-6, 0.3), b(6, 0.3);
  const SectionCrossing cut = section_crossing(net.points, net.edges, net.supported, a, b);
  REQUIRE(cut.thrust.size() > 40);
  double previous = -1;
  for (const Point3& q : cut.thrust) {
    CHECK(std::abs(q.y() - 0.3) < 1e-12);  // on the plane y = 0.3
    const double u = q.x() - a.x();
    CHECK(u > previous);
    previous = u;
    const EnvelopeBounds e = dome->bounds(q.head<2>(), 1.0);
    CHECK(q.z() >= e.lo - 1e-12);
    CHECK(q.z() <= e.hi + 1e-12);
  }
  REQUIRE(cut.supports.size() == 2);  // where the rim crosses the plane, at both ends
  CHECK(cut.supports.front().head<2>().norm() == Approx(5).epsilon(0.01));
  CHECK(cut.supports.back().x() > 0);

  // The same check sees a network that does not fit: lifted by 0.4 m it leaves the extrados.
  Network lifted = net;
  for (Point3& q : lifted.points)
    q.z() += 0.4;
  int above = 0;
  for (const Point3& q :
       section_crossing(lifted.points, lifted.edges, lifted.supported, a, b).thrust)
    above += q.z() > dome->bounds(q.head<2>(), 1.0).hi;
  CHECK(above > 0);

  SectionSvgOptions options;
  options.caption = "Hemispherical dome R = 5 m, t = 0.5 m <test>";
  const std::string svg =
      write_section_svg(*dome, net.points, net.edges, net.supported, a, b, options);
  CHECK(svg.find("class=\"thrust\"") != std::string::npos);
  CHECK(svg.find("clip-path=\"url(#frame)\"") != std::string::npos);
  CHECK(svg.find("&lt;test&gt;") != std::string::npos);
  CHECK(svg.find("in m") != std::string::npos);
  if (const char* path = std::getenv("VAULTGRAPH_SECTION_SVG")) std::ofstream(path) << svg;
  CHECK_THROWS_AS(section_crossing(net.points, net.edges, net.supported, a, a), GeometryError);
}
