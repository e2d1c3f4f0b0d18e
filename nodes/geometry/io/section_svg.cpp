// Section cuts as SVG (see section_svg.hpp).
#include "geometry/io/section_svg.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace vaultgraph::geometry {

SectionCrossing section_crossing(const VertexData<Point3>& points, const std::vector<Edge>& edges,
                                 const VertexData<bool>& supported, const Point2& a,
                                 const Point2& b) {
  const double length = (b - a).norm();
  if (!(length > 0)) throw GeometryError("section: the two plan points of the cut coincide");
  const Point2 along = (b - a) / length, normal(-along.y(), along.x());
  auto side = [&](int v) { return (points[v].head<2>() - a).dot(normal); };
  auto within = [&](const Point3& p) {
    const double u = (p.head<2>() - a).dot(along);
    return u >= -1e-12 * length && u <= length * (1 + 1e-12);
  };
  SectionCrossing c;
  for (const Edge& e : edges) {
    const double di = side(e[0]), dj = side(e[1]);
    if ((di > 0) == (dj > 0)) continue;  // both on one side (a vertex on the plane counts as <= 0)
    const double t = di / (di - dj);     // where the linear distance along the edge is zero
    Point3 p = points[e[0]] + t * (points[e[1]] - points[e[0]]);
    p.head<2>() -= (p.head<2>() - a).dot(normal) * normal;  // onto the plane exactly
    if (!within(p)) continue;
    c.thrust.push_back(p);
    if (supported[e[0]] && supported[e[1]]) c.supports.push_back(p);
  }
  for (std::size_t v = 0; v < points.size(); ++v)
    if (supported[v] && std::abs(side(static_cast<int>(v))) <= 1e-12 * length && within(points[v]))
      c.supports.push_back(points[v]);
  auto by_distance = [&](const Point3& p, const Point3& q) {
    return (p.head<2>() - a).dot(along) < (q.head<2>() - a).dot(along);
  };
  for (auto* list : {&c.thrust, &c.supports}) {
    std::stable_sort(list->begin(), list->end(), by_distance);
    list->erase(std::unique(list->begin(), list->end(),
                            [&](const Point3& p, const Point3& q) {
                              return (p - q).norm() <= 1e-12 * length;
                            }),
                list->end());
  }
  return c;
}

namespace {

/// Text with &, < and > escaped for SVG.
std::string escaped(const std::string& text) {
  std::string out;
  for (char ch : text)
    out += ch == '&' ? "&amp;" : ch == '<' ? "&lt;" : ch == '>' ? "&gt;" : std::string(1, ch);
  return out;
}

/// A tick step of 1, 2 or 5 times a power of ten giving about `count` ticks over `range`.
double tick_step(double range, int count) {
  const double raw = range / count, decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * decade >= raw) return m * decade;
  return 10 * decade;
}

}  // namespace

std::string write_section_svg(const Envelope& envelope, const VertexData<Point3>& points,
                              const std::vector<Edge>& edges, const VertexData<bool>& supported,
                              const Point2& a, const Point2& b, const SectionSvgOptions& options) {
  const SectionCrossing cut = section_crossing(points, edges, supported, a, b);
  const double length = (b - a).norm();
  const Point2 along = (b - a) / length;
  // The envelope sampled along the cut: runs of consecutive points inside its plan.
  struct Sample {
    double u, lo, hi;
  };
  std::vector<std::vector<Sample>> runs(1);
  const int n = std::max(2, options.samples);
  double zmin = envelope.springing_height(), zmax = zmin;
  auto sample = [&](double u) {
    const EnvelopeBounds e = envelope.bounds(a + u * along, options.s);
    runs.back().push_back({u, e.lo, e.hi});
    zmin = std::min(zmin, e.lo), zmax = std::max(zmax, e.hi);
  };
  // The last inside point between an inside u_in and an outside u_out (bisection), so that each
  // run ends where the extrados meets the springing instead of at the last sample.
  auto edge_of_plan = [&](double u_in, double u_out) {
    for (int k = 0; k < 50; ++k) {
      const double mid = (u_in + u_out) / 2;
      (envelope.contains(a + mid * along) ? u_in : u_out) = mid;
    }
    return u_in;
  };
  bool inside_before = false;
  for (int i = 0; i <= n; ++i) {
    const double u = length * i / n;
    const bool inside = envelope.contains(a + u * along);
    if (inside && !inside_before && i > 0) sample(edge_of_plan(u, length * (i - 1) / n));
    if (!inside && inside_before) {
      sample(edge_of_plan(length * (i - 1) / n, u));
      runs.emplace_back();
    }
    if (inside) sample(u);
    inside_before = inside;
  }
  for (const Point3& p : cut.thrust)
    zmin = std::min(zmin, p.z()), zmax = std::max(zmax, p.z());
  const double zspan = std::max(zmax - zmin, 1e-3 * length);
  const double z0 = zmin - 0.05 * zspan, z1 = zmax + 0.08 * zspan;
  // Frame: margins for the axes' labels and the caption; one scale for both axes.
  const double left = 60, right = 20, top = 20, bottom = 88;
  const double plot_w = options.width_px - left - right;
  const double scale = plot_w / length, plot_h = (z1 - z0) * scale;
  const double height = top + plot_h + bottom;
  auto X = [&](double u) { return left + u * scale; };
  auto Y = [&](double z) { return top + (z1 - z) * scale; };
  std::ostringstream s;
  s.precision(6);
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << options.width_px << "\" height=\""
    << height << "\" viewBox=\"0 0 " << options.width_px << " " << height << "\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << "<defs><clipPath id=\"frame\"><rect x=\"" << left << "\" y=\"" << top << "\" width=\""
    << plot_w << "\" height=\"" << plot_h << "\"/></clipPath></defs>\n"
    << "<g clip-path=\"url(#frame)\">\n";
  for (const auto& run : runs) {
    if (run.size() < 2) continue;
    std::ostringstream lo, hi, fill;
    for (const Sample& q : run) {
      hi << X(q.u) << "," << Y(q.hi) << " ";
      lo << X(q.u) << "," << Y(q.lo) << " ";
    }
    fill << hi.str();
    for (auto it = run.rbegin(); it != run.rend(); ++it)
      fill << X(it->u) << "," << Y(it->lo) << " ";
    s << "<polygon points=\"" << fill.str() << "\" fill=\"#d9d9d9\" stroke=\"none\"/>\n"
      << "<polyline class=\"extrados\" points=\"" << hi.str()
      << "\" fill=\"none\" stroke=\"#444\" stroke-width=\"1.5\"/>\n"
      << "<polyline class=\"intrados\" points=\"" << lo.str()
      << "\" fill=\"none\" stroke=\"#444\" stroke-width=\"1.5\"/>\n";
  }
  const double zs = envelope.springing_height();
  s << "<line x1=\"" << X(0) << "\" y1=\"" << Y(zs) << "\" x2=\"" << X(length) << "\" y2=\""
    << Y(zs) << "\" stroke=\"#888\" stroke-dasharray=\"4 3\"/>\n";
  if (!cut.thrust.empty()) {
    s << "<polyline class=\"thrust\" points=\"";
    for (const Point3& p : cut.thrust)
      s << X((p.head<2>() - a).dot(along)) << "," << Y(p.z()) << " ";
    s << "\" fill=\"none\" stroke=\"#d62728\" stroke-width=\"2\"/>\n";
  }
  for (const Point3& p : cut.supports) {
    const double x = X((p.head<2>() - a).dot(along)), y = Y(p.z());
    s << "<polygon class=\"support\" points=\"" << x << "," << y << " " << x - 7 << "," << y + 12
      << " " << x + 7 << "," << y + 12 << "\" fill=\"black\"/>\n";
  }
  const auto hinges = [&](const std::vector<Point3>& points, const char* kind, const char* colour) {
    for (const Point3& p : points) {
      const Point2 d = p.head<2>() - a;
      const double u = d.dot(along), off = std::abs(d.x() * along.y() - d.y() * along.x());
      if (off > options.hinge_band || u < 0 || u > length) continue;
      s << "<circle class=\"hinge-" << kind << "\" cx=\"" << X(u) << "\" cy=\"" << Y(p.z())
        << "\" r=\"4\" fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"2\"/>\n";
    }
  };
  hinges(options.intrados_hinges, "intrados", "#1f77b4");
  hinges(options.extrados_hinges, "extrados", "#ff7f0e");
  s << "</g>\n<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << plot_w << "\" height=\""
    << plot_h << "\" fill=\"none\" stroke=\"black\"/>\n"
    << "<g font-family=\"sans-serif\" font-size=\"12\">\n";
  const double du = tick_step(length, 8);
  for (double u = 0; u <= length * (1 + 1e-9); u += du)
    s << "<line x1=\"" << X(u) << "\" y1=\"" << top + plot_h << "\" x2=\"" << X(u) << "\" y2=\""
      << top + plot_h + 5 << "\" stroke=\"black\"/><text x=\"" << X(u) << "\" y=\""
      << top + plot_h + 18 << "\" text-anchor=\"middle\">" << u << "</text>\n";
  const double dz = tick_step(z1 - z0, 5);
  for (double z = std::ceil(z0 / dz) * dz; z <= z1; z += dz)
    s << "<line x1=\"" << left - 5 << "\" y1=\"" << Y(z) << "\" x2=\"" << left << "\" y2=\"" << Y(z)
      << "\" stroke=\"black\"/><text x=\"" << left - 8 << "\" y=\"" << Y(z) + 4
      << "\" text-anchor=\"end\">" << (std::abs(z) < 1e-9 * dz ? 0.0 : z) << "</text>\n";
  std::ostringstream from;
  from.precision(4);
  from << "(" << a.x() << ", " << a.y() << ") to (" << b.x() << ", " << b.y() << ")";
  const std::string caption = options.caption.empty()
                                  ? "Section from " + from.str()
                                  : escaped(options.caption) + ", " + from.str();
  s << "<text x=\"" << left << "\" y=\"" << top + plot_h + 45 << "\">" << caption << "</text>\n"
    << "<text x=\"" << left << "\" y=\"" << top + plot_h + 62
    << "\">distance along the cut and z in m (1:1); grey: masonry (thickness scale "
    << std::round(options.s * 1000) / 1000 << "), red: thrust, triangles: supports</text>\n";
  if (!options.intrados_hinges.empty() || !options.extrados_hinges.empty())
    s << "<text x=\"" << left << "\" y=\"" << top + plot_h + 79 << "\">circles: hinges within "
      << options.hinge_band
      << " m of the cut (blue: on the intrados, orange: on the extrados)</text>\n";
  s << "</g>\n</svg>\n";
  return s.str();
}

}  // namespace vaultgraph::geometry
