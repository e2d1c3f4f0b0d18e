// The SVG pictures of networks, triangulations and force diagrams (see svg_pictures.hpp).
#include "geometry/io/svg_pictures.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "geometry/core/number_text.hpp"
#include "geometry/io/svg_canvas.hpp"

namespace vaultgraph::geometry {

namespace {

using svg::num;
using svg::Panel;
using svg::Rect;

constexpr double kPad = 16;        // margin around everything (px)
constexpr double kTop = 34;        // top of the drawing panels, below their titles
constexpr double kLineStep = 16;   // caption line spacing
constexpr double kMaxBarPx = 160;  // longest scale bar
constexpr const char* kFont = "font-family=\"sans-serif\" font-size=\"12\"";
constexpr const char* kTensionColour = "#e08000";
constexpr const char* kReactionColour = "#8a2be2";  // apart from the force ramp

/// The <svg> element, a white page and the title line (none when empty).
void open_svg(std::ostream& os, double W, double H, const std::string& title) {
  os << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << G6{W} << "\" height=\"" << G6{H}
     << "\" viewBox=\"0 0 " << G6{W} << ' ' << G6{H} << "\">\n";
  svg::rect(os, {0, 0, W, H}, "fill=\"white\"");
  if (!title.empty()) svg::text(os, kPad, 22, title, kFont);
}

/// Panel height for a world box drawn `w` px wide: its aspect, kept between `lo` and `hi` x w.
double panel_height(const Eigen::AlignedBox2d& box, double w, double lo, double hi) {
  const double sx = box.sizes().x(), sy = box.sizes().y();
  const double aspect = sx > 0 ? sy / sx : hi;
  return w * std::clamp(aspect, lo, hi);
}

/// The one drawing panel of a full-width picture, below its title.
Panel full_width_panel(const Eigen::AlignedBox2d& box, double W) {
  return Panel(box, {kPad, kTop, W - 2 * kPad, panel_height(box, W - 2 * kPad, 0.3, 1.2)});
}

Eigen::AlignedBox2d box_of(const VertexData<Point2>& p) {
  Eigen::AlignedBox2d b;
  for (const Point2& q : p)
    b.extend(q);
  if (b.isEmpty()) b.extend(Point2(0, 0));
  return b;
}

/// A scale bar `value` `unit` long at (x, y): a line of value * px_per_unit px with end ticks.
void scale_bar(std::ostream& os, double x, double y, double value, double px_per_unit,
               const std::string& unit, const std::string& what) {
  const double len = value * px_per_unit;
  os << "<g class=\"scale-bar\" stroke=\"black\" stroke-width=\"1.5\">\n";
  svg::segment(os, {x, y}, {x + len, y}, "");
  svg::segment(os, {x, y - 4}, {x, y + 4}, "");
  svg::segment(os, {x + len, y - 4}, {x + len, y + 4}, "");
  os << "</g>\n";
  svg::text(os, x, y - 7, what + ": " + num(value) + " " + unit, kFont);
}

/// A bar length in world units: round (1, 2, 5 x 10^k), at most `fraction` of `span` and
/// kMaxBarPx on the page.
double bar_value(double span, double fraction, double px_per_unit) {
  return svg::round_down_125(std::min(fraction * span, kMaxBarPx / px_per_unit));
}

void caption(std::ostream& os, double y, const std::vector<std::string>& lines) {
  for (std::size_t k = 0; k < lines.size(); ++k)
    svg::text(os, kPad, y + k * kLineStep, lines[k], kFont);
}

void arrow_marker(std::ostream& os) {
  os << "<defs><marker id=\"reaction-head\" viewBox=\"0 0 10 10\" refX=\"10\" refY=\"5\" "
        "markerWidth=\"6\" markerHeight=\"6\" orient=\"auto-start-reverse\"><path d=\"M 0 0 "
        "L 10 5 L 0 10 z\" fill=\""
     << kReactionColour << "\"/></marker></defs>\n";
}

std::string stroke(const std::string& colour, double width, bool dashed = false) {
  std::string s = "stroke=\"" + colour + "\" stroke-width=\"" + num(width) + "\"";
  if (dashed) s += " stroke-dasharray=\"4 2\"";
  return s;
}

double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v)
    m = std::max(m, std::abs(x));
  return m;
}

/// Edge style from its force density r (tension, zero, compression) and a width fraction.
std::string force_stroke(double r, double r_max, double fraction, const std::string& colour,
                         double max_width) {
  if (is_tension(r, r_max))
    return stroke(kTensionColour, std::max(0.6, max_width * fraction), true);
  if (std::abs(r) <= kRoundOffZero * r_max) return stroke("#b0b0b0", 0.4);
  return stroke(colour, std::max(0.4, max_width * fraction));
}

}  // namespace

// ---- the thrust network, axonometric -----------------------------------------------------

void write_network_svg(std::ostream& os, const ThrustNetwork& net, const SvgOptions& o) {
  const double W = o.width_px;
  const double a = o.azimuth_deg * M_PI / 180, el = o.elevation_deg * M_PI / 180;
  // orthographic view: plan turned by a about z (u, v), seen from the -v side, el above
  // the horizon: screen (u, v sin el + z cos el), depth v cos el - z sin el (far = large)
  auto view = [&](const Point3& p) {
    const double u = std::cos(a) * p.x() - std::sin(a) * p.y();
    const double v = std::sin(a) * p.x() + std::cos(a) * p.y();
    return Point2(u, v * std::sin(el) + p.z() * std::cos(el));
  };
  auto depth = [&](const Point3& p) {
    const double v = std::sin(a) * p.x() + std::cos(a) * p.y();
    return v * std::cos(el) - p.z() * std::sin(el);
  };
  const std::size_t nv = net.vertices.size();
  Eigen::AlignedBox3d box3;
  for (std::size_t i = 0; i < nv; ++i)
    if (!net.hidden[i]) box3.extend(net.vertices[i]);
  if (box3.isEmpty()) box3.extend(Point3(0, 0, 0));
  const double span = std::max(box3.sizes().maxCoeff(), 1e-300);
  double r_react = 0;  // largest |R_s|
  int supports = 0;
  for (std::size_t i = 0; i < nv; ++i)
    if (net.supported[i] && !net.hidden[i]) {
      ++supports;
      r_react = std::max(r_react, net.reaction_vectors[i].norm());
    }
  const double k_react = r_react > 0 ? 0.12 * span / r_react : 0;  // m per kN of the arrows
  auto has_arrow = [&](std::size_t i) {
    return net.supported[i] && !net.hidden[i] &&
           net.reaction_vectors[i].norm() > kRoundOffZero * r_react;
  };
  auto tail_of = [&](std::size_t i) {
    return Point3(net.vertices[i] - net.reaction_vectors[i] * k_react);
  };
  Eigen::AlignedBox2d box;
  for (std::size_t i = 0; i < nv; ++i) {
    if (net.hidden[i]) continue;
    box.extend(view(net.vertices[i]));
    if (has_arrow(i)) box.extend(view(tail_of(i)));
  }
  if (box.isEmpty()) box.extend(Point2(0, 0));
  const Panel panel = full_width_panel(box, W);
  const double legend_y = panel.rect().y + panel.rect().h + 18;
  const double H = legend_y + 40 + 4 * kLineStep;
  open_svg(os, W, H, "Thrust network, axonometric view (lengths m, forces kN)");

  // edges far to near, colour and width by the axial force N_e = r_e |e|
  const double n_max = max_abs(net.axial_forces), r_max = max_abs(net.force_densities);
  std::vector<int> order(net.edges.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<double> edge_depth(net.edges.size());
  for (std::size_t e = 0; e < net.edges.size(); ++e)
    edge_depth[e] = depth(0.5 * (net.vertices[net.edges[e][0]] + net.vertices[net.edges[e][1]]));
  std::sort(order.begin(), order.end(), [&](int x, int y) {
    return edge_depth[x] != edge_depth[y] ? edge_depth[x] > edge_depth[y] : x < y;
  });
  os << "<g id=\"network\" stroke-linecap=\"round\">\n";
  for (int e : order) {
    const auto [i, j] = net.edges[e];
    const double t = n_max > 0 ? std::abs(net.axial_forces[e]) / n_max : 0;
    svg::line(
        os, panel, panel.to_px(view(net.vertices[i])), panel.to_px(view(net.vertices[j])),
        force_stroke(net.force_densities[e], r_max, t, svg::ramp_colour(t), o.max_edge_width_px));
  }
  // supports: black dots, open when R_s = 0 (no force reaches them: nothing to draw)
  os << "</g>\n<g id=\"supports\" stroke=\"black\">\n";
  for (std::size_t i = 0; i < nv; ++i)
    if (net.supported[i] && !net.hidden[i])
      svg::circle(os, panel.to_px(view(net.vertices[i])), 2.2,
                  has_arrow(i) ? "fill=\"black\"" : "fill=\"white\"");
  os << "</g>\n";
  arrow_marker(os);
  const std::string arrow_style =
      stroke(kReactionColour, 1.5) + " marker-end=\"url(#reaction-head)\"";
  os << "<g id=\"reactions\">\n";
  for (std::size_t i = 0; i < nv; ++i)
    if (has_arrow(i))
      svg::line(os, panel, panel.to_px(view(tail_of(i))), panel.to_px(view(net.vertices[i])),
                arrow_style);
  os << "</g>\n";

  // legend: colour bar of N_e, a length bar, a reaction bar
  os << "<g id=\"legend\">\n";
  const int cells = 10;
  const double cell_w = 24, bar_y = legend_y + 8;
  svg::text(os, kPad, legend_y - 3, "axial force N_e (kN)", kFont);
  for (int c = 0; c < cells; ++c)
    svg::rect(os, {kPad + c * cell_w, bar_y, cell_w, 10},
              "fill=\"" + svg::ramp_colour((c + 0.5) / cells) + "\"");
  svg::text(os, kPad, bar_y + 24, "0", kFont);
  svg::text(os, kPad + cells * cell_w, bar_y + 24, num(n_max),
            std::string(kFont) + " text-anchor=\"end\"");
  const double scale = panel.px_per_unit();
  scale_bar(os, 300, bar_y + 8, bar_value(span, 0.25, scale), scale, "m", "length");
  if (r_react > 0) {
    const double f = bar_value(r_react, 1.0, k_react * scale);
    svg::text(os, 520, bar_y + 1, "reaction: " + num(f) + " kN", kFont);
    svg::segment(os, {520, bar_y + 10}, {520 + f * k_react * scale, bar_y + 10}, arrow_style);
  }
  os << "</g>\n";
  caption(
      os, legend_y + 52,
      {"azimuth " + num(o.azimuth_deg) + "°, elevation " + num(o.elevation_deg) +
           "° (orthographic; horizontal bars are true length)",
       std::to_string(nv) + " vertices, " + std::to_string(net.edges.size()) + " edges, " +
           std::to_string(supports) + " supports; z from " + num(box3.min().z()) + " to " +
           num(box3.max().z()) + " m",
       "edges: N_e = r_e·|e| (3D length), largest " + num(n_max) + " kN; dashed orange: tension",
       "arrows: support reactions R_s (3D), largest " + num(r_react) + " kN; open dots: R_s = 0"});
  os << "</svg>\n";
}

// ---- the triangulation, in plan ----------------------------------------------------------

void write_triangulation_svg(std::ostream& os, const Triangulation& t, const SvgOptions& o) {
  const double W = o.width_px;
  const Eigen::AlignedBox2d box = box_of(t.points);
  const Panel panel = full_width_panel(box, W);
  const double legend_y = panel.rect().y + panel.rect().h + 24;
  const double H = legend_y + 24 + 2 * kLineStep;
  open_svg(os, W, H, "Triangulation in plan (lengths m)");
  std::vector<Edge> edges;
  edges.reserve(3 * t.faces.size());
  for (const Face& f : t.faces)
    for (int k = 0; k < 3; ++k)
      edges.push_back({std::min(f[k], f[(k + 1) % 3]), std::max(f[k], f[(k + 1) % 3])});
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  os << "<g id=\"edges\">\n";
  for (const Edge& e : edges)
    svg::line(os, panel, panel.to_px(t.points[e[0]]), panel.to_px(t.points[e[1]]),
              stroke("#7090b0", 0.7));
  os << "</g>\n";
  std::vector<char> hidden(t.points.size(), 0);
  for (int v : t.hidden)
    hidden[v] = 1;
  const std::string supported_style = "fill=\"black\"",
                    free_style = "fill=\"white\" stroke=\"#404040\"",
                    hidden_style = "fill=\"none\" stroke=\"#10a010\" stroke-width=\"1.5\"";
  int n_supported = 0, n_free = 0;
  os << "<g id=\"vertices\">\n";
  for (std::size_t i = 0; i < t.points.size(); ++i) {
    const Point2 c = panel.to_px(t.points[i]);
    if (hidden[i])
      svg::circle(os, c, 3.5, hidden_style);
    else if (t.supported[i])
      ++n_supported, svg::circle(os, c, 2, supported_style);
    else
      ++n_free, svg::circle(os, c, 1.6, free_style);
  }
  os << "</g>\n<g id=\"legend\">\n";
  const std::string counts[] = {"supported (" + std::to_string(n_supported) + ")",
                                "free (" + std::to_string(n_free) + ")",
                                "hidden, in no face (" + std::to_string(t.hidden.size()) + ")"};
  const std::string styles[] = {supported_style, free_style, hidden_style};
  for (int k = 0; k < 3; ++k) {
    svg::circle(os, {kPad + 4 + 150 * k, legend_y - 4}, 3, styles[k]);
    svg::text(os, kPad + 12 + 150 * k, legend_y, counts[k], kFont);
  }
  const double scale = panel.px_per_unit();
  scale_bar(os, 560, legend_y, bar_value(box.sizes().maxCoeff(), 0.25, scale), scale, "m",
            "length");
  os << "</g>\n";
  caption(os, legend_y + 24,
          {std::to_string(t.points.size()) + " vertices, " + std::to_string(edges.size()) +
           " edges, " + std::to_string(t.faces.size()) + " faces (the primal, z = 0)"});
  os << "</svg>\n";
}

// ---- plan and force diagram with the histogram -------------------------------------------

void write_force_diagram_svg(std::ostream& os, const PowerDiagram& d, const EdgeData<double>& r,
                             const ForceDensitySummary& summary, const SvgOptions& o) {
  const double W = o.width_px;
  const auto& p = d.triangulation.points;
  // the force diagram: every dual edge turned +90 degrees, (x, y) -> (-y, x)
  auto turn = [](const Point2& q) { return Point2(-q.y(), q.x()); };
  const Eigen::AlignedBox2d plan_box = box_of(p);
  Eigen::AlignedBox2d force_box;
  for (const auto& de : d.dual_edges)
    force_box.extend(turn(de[0])).extend(turn(de[1]));
  if (force_box.isEmpty()) force_box.extend(Point2(0, 0));
  const double pw = (W - 3 * kPad) / 2;
  const double ph =
      std::max(panel_height(plan_box, pw, 0.5, 1.2), panel_height(force_box, pw, 0.5, 1.2));
  const Rect left{kPad, kTop, pw, ph}, right{2 * kPad + pw, kTop, pw, ph};
  const Panel plan(plan_box, left), force(force_box, right);
  const double bars_y = kTop + ph + 30, hist_top = bars_y + 30, hist_h = 110;
  const double H = hist_top + hist_h + 30 + 3 * kLineStep;
  open_svg(os, W, H, "");
  svg::text(os, left.x, 22, "plan: width ∝ force density r_e (kN/m)", kFont);
  svg::text(os, right.x, 22, "force diagram: power diagram turned 90°", kFont);
  for (const Rect& frame : {left, right})
    svg::rect(os, frame, "fill=\"none\" stroke=\"#d0d0d0\"");
  const double r_max = max_abs(r);
  os << "<g id=\"primal\" stroke-linecap=\"round\">\n";
  for (int e = 0; e < d.topology.num_edges(); ++e) {
    const auto [i, j] = d.topology.edges[e];
    svg::line(os, plan, plan.to_px(p[i]), plan.to_px(p[j]),
              force_stroke(r[e], r_max, r_max > 0 ? std::abs(r[e]) / r_max : 0, "#2050c0",
                           o.max_edge_width_px));
  }
  os << "</g>\n<g id=\"vertices\">\n";
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (d.topology.isolated[i])
      svg::circle(os, plan.to_px(p[i]), 3, "fill=\"none\" stroke=\"#10a010\"");
    else if (d.triangulation.supported[i])
      svg::circle(os, plan.to_px(p[i]), 1.5, "fill=\"black\"");
  }
  os << "</g>\n<g id=\"force-diagram\">\n";
  for (std::size_t e = 0; e < d.dual_edges.size(); ++e) {
    const auto& de = d.dual_edges[e];
    if ((de[0] - de[1]).norm() == 0) continue;
    svg::line(os, force, force.to_px(turn(de[0])), force.to_px(turn(de[1])),
              is_tension(r[e], r_max) ? stroke(kTensionColour, 0.8, true) : stroke("#d02020", 0.8));
  }
  os << "</g>\n<g id=\"scales\">\n";
  scale_bar(os, left.x + 8, bars_y,
            bar_value(plan_box.sizes().maxCoeff(), 0.25, plan.px_per_unit()), plan.px_per_unit(),
            "m", "length");
  scale_bar(os, right.x + 8, bars_y,
            bar_value(force_box.sizes().maxCoeff(), 0.25, force.px_per_unit()), force.px_per_unit(),
            "kN", "horizontal force |e*| = r_e·|e|");
  os << "</g>\n";

  // the summary's histogram, bar k = bin k: [min + k w, min + (k + 1) w)
  int h_max = 1;
  for (int c : summary.histogram)
    h_max = std::max(h_max, c);
  const double x0 = kPad + 40, span_px = W - 2 * kPad - 80;
  const double bw = span_px / std::max<std::size_t>(summary.histogram.size(), 1);
  const double base = hist_top + hist_h;
  os << "<g id=\"histogram\">\n";
  for (std::size_t k = 0; k < summary.histogram.size(); ++k) {
    const double hh = (hist_h - 10) * summary.histogram[k] / h_max;
    os << "<rect class=\"bar\" data-count=\"" << summary.histogram[k] << "\" x=\""
       << G6{x0 + k * bw} << "\" y=\"" << G6{base - hh} << "\" width=\"" << G6{bw * 0.9}
       << "\" height=\"" << G6{hh} << "\" fill=\"#2050c0\"/>\n";
  }
  svg::text(os, x0, base + 14, num(summary.min) + " kN/m", kFont);
  svg::text(os, x0 + span_px, base + 14, num(summary.max) + " kN/m",
            std::string(kFont) + " text-anchor=\"end\"");
  svg::text(os, x0 - 4, hist_top + 4, std::to_string(h_max),
            std::string(kFont) + " text-anchor=\"end\"");
  os << "</g>\n";
  caption(os, base + 36,
          {"histogram: force density r_e (kN/m) over the " + std::to_string(summary.count) +
               " edges the summary counts, " + std::to_string(summary.histogram.size()) +
               " bins of " + num(summary.bin_width) + " kN/m",
           std::to_string(summary.negative) +
               " tension (r_e &lt; −1e-12·max|r|, dashed orange), median " + num(summary.median) +
               " kN/m",
           "force diagram at its own scale: each edge parallel to its primal edge"});
  os << "</svg>\n";
}

}  // namespace vaultgraph::geometry
