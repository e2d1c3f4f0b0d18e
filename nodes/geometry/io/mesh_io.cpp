// Mesh I/O (see mesh_io.hpp).
#include "geometry/io/mesh_io.hpp"
#include "geometry/core/number_text.hpp"
#include "geometry/io/stream_writers.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "geometry/equilibrium/hodge_star.hpp"
#include "geometry/input/polygon.hpp"
#include "geometry/triangulation/mesh_topology.hpp"

namespace vaultgraph::geometry {

std::string write_obj(const VertexData<Point3>& v, const std::vector<Face>& faces) {
  // our own writer: OpenMesh's OBJ writer goes through float (v -2.9219999313354492)
  std::ostringstream os;
  write_obj(os, v, faces);
  return os.str();
}

std::string write_obj(const ThrustNetwork& net) {
  return write_obj(net.vertices, net.faces);
}

std::string write_ply(const ThrustNetwork& net, const VertexData<double>& weights) {
  std::ostringstream os;
  os << std::setprecision(17);
  write_ply_header(os, net, "ascii");
  for (std::size_t i = 0; i < net.vertices.size(); ++i) {
    const auto& p = net.vertices[i];
    os << Shortest{p.x()} << ' ' << Shortest{p.y()} << ' ' << Shortest{p.z()} << ' '
       << Shortest{weights.empty() ? 0.0 : weights[i]} << ' ' << Shortest{net.loads[i]} << ' '
       << int(net.supported[i]) << ' ' << int(net.hidden[i]) << '\n';
  }
  for (const auto& f : net.faces)
    os << "3 " << f[0] << ' ' << f[1] << ' ' << f[2] << '\n';
  for (std::size_t e = 0; e < net.edges.size(); ++e)
    os << net.edges[e][0] << ' ' << net.edges[e][1] << ' ' << Shortest{net.force_densities[e]}
       << ' ' << Shortest{net.axial_forces[e]} << '\n';
  return os.str();
}

static VertexData<Point3> planar(const VertexData<Point2>& p) {
  VertexData<Point3> v;
  v.reserve(p.size());
  for (const auto& q : p)
    v.emplace_back(q.x(), q.y(), 0.0);
  return v;
}

std::string write_obj(const Triangulation& t) {
  return write_obj(planar(t.points), t.faces);
}

std::string write_ply(const Triangulation& t) {
  std::vector<char> hidden(t.points.size(), 0);
  for (int v : t.hidden)
    hidden[v] = 1;
  std::ostringstream os;
  os << std::setprecision(17);
  write_ply_header(os, t, "ascii");
  for (std::size_t i = 0; i < t.points.size(); ++i)
    os << Shortest{t.points[i].x()} << ' ' << Shortest{t.points[i].y()} << " 0 "
       << Shortest{t.weights[i]} << ' ' << int(t.supported[i]) << ' ' << int(hidden[i]) << '\n';
  for (const auto& f : t.faces)
    os << "3 " << f[0] << ' ' << f[1] << ' ' << f[2] << '\n';
  return os.str();
}

/// Arrows R_s (xy) ending at p_s, the longest `longest` long (drawing units before X, Y).
template <class ToX, class ToY>
static void write_reaction_arrows(std::ostream& os, const VertexData<Point2>& p,
                                  const VertexData<Point2>& R, double longest, ToX X, ToY Y) {
  double rmax = 0;
  for (const Point2& v : R)
    rmax = std::max(rmax, v.norm());
  if (!(rmax > 0)) return;
  os << "<defs><marker id=\"reaction-head\" viewBox=\"0 0 10 10\" refX=\"10\" refY=\"5\" "
        "markerWidth=\"6\" markerHeight=\"6\" orient=\"auto-start-reverse\"><path d=\"M 0 0 "
        "L 10 5 L 0 10 z\" fill=\"#107040\"/></marker></defs>\n"
     << "<g id=\"reactions\" stroke=\"#107040\" stroke-width=\"1.5\">\n";
  for (std::size_t i = 0; i < p.size() && i < R.size(); ++i) {
    if (R[i].norm() <= 1e-12 * rmax) continue;
    const Point2 tail = p[i] - R[i] * (longest / rmax);
    os << "<line x1=\"" << X(tail) << "\" y1=\"" << Y(tail) << "\" x2=\"" << X(p[i]) << "\" y2=\""
       << Y(p[i]) << "\" marker-end=\"url(#reaction-head)\"/>\n";
  }
  os << "</g>\n";
}

std::string write_svg(const PowerDiagram& d, const EdgeData<double>& r, const SvgOptions& o) {
  const auto& p = d.triangulation.points;
  Eigen::AlignedBox2d box;
  for (const auto& q : p)
    box.extend(q);
  const double span = std::max(box.sizes().maxCoeff(), 1e-300);
  const double margin = (o.reactions.empty() ? 0.05 : 0.15) * span;  // room for the arrows
  const double W = o.width_px;
  const double s = W / (box.sizes().x() + 2 * margin);
  const double H = (box.sizes().y() + 2 * margin) * s;
  const double hist_h = o.histogram ? 0.25 * W : 0.0;
  auto X = [&](const Point2& q) { return G6{(q.x() - box.min().x() + margin) * s}; };
  auto Y = [&](const Point2& q) { return G6{H - (q.y() - box.min().y() + margin) * s}; };
  std::ostringstream os;
  os << std::setprecision(6);
  os << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H + hist_h
     << "\" viewBox=\"0 0 " << W << ' ' << H + hist_h << "\">\n"
     << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  double rmax = 0;
  for (double x : r)
    rmax = std::max(rmax, std::abs(x));
  // primal edges, width ~ |r_e|
  os << "<g id=\"primal\" stroke-linecap=\"round\">\n";
  for (int e = 0; e < d.topology.num_edges(); ++e) {
    const auto [i, j] = d.topology.edges[e];
    const double wpx = rmax > 0 ? std::max(0.3, o.max_edge_width_px * std::abs(r[e]) / rmax) : 0.5;
    os << "<line x1=\"" << X(p[i]) << "\" y1=\"" << Y(p[i]) << "\" x2=\"" << X(p[j]) << "\" y2=\""
       << Y(p[j]) << "\" stroke=\"" << (is_tension(r[e], rmax) ? "#e08000" : "#2050c0")
       << "\" stroke-width=\"" << G6{wpx} << "\""
       << (is_tension(r[e], rmax) ? " stroke-dasharray=\"4 2\"" : "") << "/>\n";
  }
  os << "</g>\n";
  if (o.power_diagram) {
    os << "<g id=\"power-diagram\" stroke=\"#d02020\" stroke-width=\"0.8\">\n";
    for (const auto& de : d.dual_edges) {
      if ((de[0] - de[1]).norm() == 0) continue;
      os << "<line x1=\"" << X(de[0]) << "\" y1=\"" << Y(de[0]) << "\" x2=\"" << X(de[1])
         << "\" y2=\"" << Y(de[1]) << "\"/>\n";
    }
    os << "</g>\n";
  }
  os << "<g id=\"vertices\">\n";
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (d.topology.isolated[i])
      os << "<circle cx=\"" << X(p[i]) << "\" cy=\"" << Y(p[i])
         << "\" r=\"3\" fill=\"none\" stroke=\"#10a010\"/>\n";
    else if (d.triangulation.supported[i])
      os << "<circle cx=\"" << X(p[i]) << "\" cy=\"" << Y(p[i])
         << "\" r=\"1.5\" fill=\"black\"/>\n";
  }
  os << "</g>\n";
  if (!o.reactions.empty()) write_reaction_arrows(os, p, o.reactions, 0.1 * span, X, Y);
  if (o.histogram) {
    const ForceDensitySummary sm = summarize(r, 30);
    int hmax = 1;
    for (int c : sm.histogram)
      hmax = std::max(hmax, c);
    const double x0 = 0.1 * W, bw = 0.8 * W / sm.histogram.size(), base = H + 0.85 * hist_h;
    os << "<g id=\"histogram\" font-family=\"sans-serif\" font-size=\"11\">\n";
    for (std::size_t k = 0; k < sm.histogram.size(); ++k) {
      const double hh = 0.65 * hist_h * sm.histogram[k] / hmax;
      os << "<rect x=\"" << x0 + k * bw << "\" y=\"" << base - hh << "\" width=\"" << bw * 0.9
         << "\" height=\"" << hh << "\" fill=\"#2050c0\"/>\n";
    }
    os << "<text x=\"" << x0 << "\" y=\"" << base + 14 << "\">" << sm.min << "</text>\n"
       << "<text x=\"" << x0 + 0.8 * W << "\" y=\"" << base + 14 << "\" text-anchor=\"end\">"
       << sm.max << "</text>\n"
       << "<text x=\"" << 0.5 * W << "\" y=\"" << H + 0.12 * hist_h
       << "\" text-anchor=\"middle\">force density r_e: " << sm.count << " edges, " << sm.negative
       << " negative, median " << sm.median << "</text>\n</g>\n";
  }
  os << "</svg>\n";
  return os.str();
}

PointSet point_set_from_mesh(const MeshData& mesh) {
  std::vector<Point2> p;
  for (const auto& v : mesh.vertices)
    p.push_back(v.head<2>());
  const MeshTopology topo = build_topology(static_cast<int>(p.size()), mesh.faces);
  for (int i = 0; i < topo.num_vertices; ++i)
    if (topo.isolated[i])
      throw GeometryError("mesh vertex " + std::to_string(i) + " is in no face");
  auto loops = boundary_loops(topo);
  if (loops.empty()) throw GeometryError("mesh has no boundary (closed surface)");
  std::stable_sort(loops.begin(), loops.end(), [&](const auto& a, const auto& b) {
    auto area = [&](const std::vector<int>& L) {
      std::vector<Point2> q;
      for (int v : L)
        q.push_back(p[v]);
      return std::abs(signed_area(q));
    };
    return area(a) > area(b);
  });
  PointSet ps = make_point_set(p, loops);
  for (std::size_t i = 0; i < p.size(); ++i)
    ps.support_z[i] = mesh.vertices[i].z();
  return ps;
}

}  // namespace vaultgraph::geometry
