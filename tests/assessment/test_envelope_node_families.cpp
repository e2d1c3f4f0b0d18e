// The Envelope node's parametric plan params through a graph: `axis_angle` and `angle` are in
// degrees (the library takes radians), `centre` moves the plan; the domain it gives PointSet is
// the rotated rectangle, computed here from the params.
#include <catch2/catch.hpp>
#include <cmath>
#include <vaultgraph/vaultgraph.hpp>

using namespace vaultgraph;
using nlohmann::json;

namespace {
json domainOf(const json& params) {
  Graph g = loadString(json{{"vaultgraph", 1},
                            {"nodes", {{"env", {{"type", "Envelope"}, {"params", params}}}}},
                            {"outputs", {{"domain", "env.domain"}}}}
                           .dump());
  return g.evaluate("domain")->toJson();
}

/// Every point of the loop on the boundary of the rectangle |u| <= hu, |v| <= hv in the frame
/// turned by `degrees` about `centre` (u along the turned x axis), and the loop reaching all
/// four sides.
void checkRectangle(const json& loop, double cx, double cy, double degrees, double hu, double hv) {
  const double c = std::cos(degrees * M_PI / 180), s = std::sin(degrees * M_PI / 180);
  int sides[4] = {0, 0, 0, 0};
  for (const json& p : loop) {
    const double dx = p[0].get<double>() - cx, dy = p[1].get<double>() - cy;
    const double u = c * dx + s * dy, v = -s * dx + c * dy;
    CHECK(std::abs(u) <= hu + 1e-9);
    CHECK(std::abs(v) <= hv + 1e-9);
    CHECK(std::max(std::abs(u) - hu, std::abs(v) - hv) == Approx(0).margin(1e-9));
    sides[0] += u > hu - 1e-9, sides[1] += u < -hu + 1e-9;
    sides[2] += v > hv - 1e-9, sides[3] += v < -hv + 1e-9;
  }
  for (const int n : sides)
    CHECK(n >= 2);
}
}  // namespace

TEST_CASE("Envelope: barrel axis_angle and cross-vault angle are degrees, the domain turns",
          "[envelope]") {
  // barrel along 30 degrees: the length (10) along the axis, the span (6) across it
  const json barrel = domainOf({{"kind", "barrel"},
                                {"span", 6},
                                {"length", 10},
                                {"axis_angle", 30},
                                {"centre", {1, -2}},
                                {"outline_spacing", 0.5}});
  checkRectangle(barrel["outer"], 1, -2, 30, 5, 3);
  // cross vault turned by 45 degrees: span_x 8 along the turned x axis, span_y 4
  const json cross = domainOf({{"kind", "cross_vault"},
                               {"span_x", 8},
                               {"span_y", 4},
                               {"angle", 45},
                               {"centre", {0, 3}},
                               {"outline_spacing", 0.5}});
  checkRectangle(cross["outer"], 0, 3, 45, 4, 2);
}
