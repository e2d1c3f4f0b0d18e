// SVG drawing primitives (see svg_canvas.hpp).
#include "geometry/io/svg_canvas.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>

#include "geometry/core/number_text.hpp"

namespace vaultgraph::geometry::svg {

Panel::Panel(const Eigen::AlignedBox2d& world, const Rect& px) : world_(world), px_(px) {
  const double wx = world.sizes().x(), wy = world.sizes().y();
  const double sx = wx > 0 ? px.w / wx : HUGE_VAL, sy = wy > 0 ? px.h / wy : HUGE_VAL;
  scale_ = std::min(sx, sy);
  if (!std::isfinite(scale_)) scale_ = 1;  // a single point: any scale
  // centre the world box in the rectangle
  offset_x_ = px.x + 0.5 * (px.w - wx * scale_);
  offset_y_ = px.y + 0.5 * (px.h + wy * scale_);
}

Point2 Panel::to_px(const Point2& q) const {
  return {offset_x_ + (q.x() - world_.min().x()) * scale_,
          offset_y_ - (q.y() - world_.min().y()) * scale_};
}

bool Panel::contains(const Point2& q) const {
  return q.x() >= px_.x && q.x() <= px_.x + px_.w && q.y() >= px_.y && q.y() <= px_.y + px_.h;
}

bool Panel::clip(Point2& a, Point2& b) const {
  // Liang-Barsky: p(t) = a + t (b - a), t in [t0, t1], inside the four half-planes
  const Point2 d = b - a;
  double t0 = 0, t1 = 1;
  const std::array<double, 4> p = {-d.x(), d.x(), -d.y(), d.y()};
  const std::array<double, 4> q = {a.x() - px_.x, px_.x + px_.w - a.x(), a.y() - px_.y,
                                   px_.y + px_.h - a.y()};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0) {
      if (q[k] < 0) return false;  // parallel to this side and outside it
      continue;
    }
    const double t = q[k] / p[k];
    if (p[k] < 0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  const Point2 a0 = a;
  a = a0 + t0 * d;
  b = a0 + t1 * d;
  // round-off can leave a clipped end a hair outside: onto the side
  for (Point2* e : {&a, &b}) {
    e->x() = std::clamp(e->x(), px_.x, px_.x + px_.w);
    e->y() = std::clamp(e->y(), px_.y, px_.y + px_.h);
  }
  return true;
}

double round_down_125(double x) {
  if (!(x > 0) || !std::isfinite(x)) return 1;
  const double p = std::pow(10.0, std::floor(std::log10(x)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * p <= x) return m * p;
  return p;
}

std::string ramp_colour(double t) {
  static const std::array<std::array<double, 3>, 4> stops = {
      {{0x20, 0x50, 0xc0}, {0x20, 0xa0, 0x60}, {0xe0, 0xc0, 0x20}, {0xd0, 0x20, 0x20}}};
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * (stops.size() - 1);
  const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(t), stops.size() - 2);
  const double f = t - k;
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x",
                int(std::lround(stops[k][0] + f * (stops[k + 1][0] - stops[k][0]))),
                int(std::lround(stops[k][1] + f * (stops[k + 1][1] - stops[k][1]))),
                int(std::lround(stops[k][2] + f * (stops[k + 1][2] - stops[k][2]))));
  return buf;
}

void segment(std::ostream& os, const Point2& a, const Point2& b, const std::string& attrs) {
  os << "<line x1=\"" << G6{a.x()} << "\" y1=\"" << G6{a.y()} << "\" x2=\"" << G6{b.x()}
     << "\" y2=\"" << G6{b.y()} << "\"" << (attrs.empty() ? "" : " ") << attrs << "/>\n";
}

bool line(std::ostream& os, const Panel& panel, Point2 a, Point2 b, const std::string& attrs) {
  if (!panel.clip(a, b)) return false;
  segment(os, a, b, attrs);
  return true;
}

void text(std::ostream& os, double x, double y, const std::string& s, const std::string& attrs) {
  os << "<text x=\"" << G6{x} << "\" y=\"" << G6{y} << "\"" << (attrs.empty() ? "" : " ") << attrs
     << ">" << s << "</text>\n";
}

void rect(std::ostream& os, const Rect& r, const std::string& attrs) {
  os << "<rect x=\"" << G6{r.x} << "\" y=\"" << G6{r.y} << "\" width=\"" << G6{r.w}
     << "\" height=\"" << G6{r.h} << "\" " << attrs << "/>\n";
}

void circle(std::ostream& os, const Point2& c, double radius, const std::string& attrs) {
  os << "<circle cx=\"" << G6{c.x()} << "\" cy=\"" << G6{c.y()} << "\" r=\"" << G6{radius} << "\" "
     << attrs << "/>\n";
}

std::string num(double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general, 3);
  return std::string(buf, r.ptr);
}

}  // namespace vaultgraph::geometry::svg
