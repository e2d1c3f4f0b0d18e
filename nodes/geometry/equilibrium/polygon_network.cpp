// Vertical equilibrium of polygonal networks with compas tributary self-weight (see
// polygon_network.hpp).
#include "geometry/equilibrium/polygon_network.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace vaultgraph::geometry {

void validate_polygon_network(const PolygonNetwork& net) {
  const std::size_t n = net.vertices.size();
  if (n == 0) throw GeometryError("the network has no vertices");
  if (net.supported.size() != n || net.thickness.size() != n || net.point_loads.size() != n)
    throw GeometryError("per-vertex data does not match the " + std::to_string(n) + " vertices");
  if (net.q.size() != net.edges.size() || net.face_loaded.size() != net.faces.size())
    throw GeometryError("per-edge or per-face data does not match the edges / faces");
  for (std::size_t i = 0; i < n; ++i)
    if (!net.vertices[i].allFinite() || !net.point_loads[i].allFinite() ||
        !std::isfinite(net.thickness[i]))
      throw GeometryError("vertex " + std::to_string(i) +
                          " has a non-finite coordinate, load or thickness");
  for (std::size_t e = 0; e < net.edges.size(); ++e) {
    const Edge& ed = net.edges[e];
    if (ed[0] < 0 || ed[1] >= int(n) || ed[0] >= ed[1])
      throw GeometryError("edge " + std::to_string(e) + " (" + std::to_string(ed[0]) + ", " +
                          std::to_string(ed[1]) + ") is not a pair i < j of vertices");
    if (!std::isfinite(net.q[e]))
      throw GeometryError("edge " + std::to_string(e) + " has a non-finite force density");
  }
  for (std::size_t f = 0; f < net.faces.size(); ++f) {
    if (net.faces[f].size() < 3)
      throw GeometryError("face " + std::to_string(f) + " has fewer than 3 vertices");
    for (int v : net.faces[f])
      if (v < 0 || v >= int(n))
        throw GeometryError("face " + std::to_string(f) + " names vertex " + std::to_string(v));
  }
}

VertexData<double> compas_tributary_areas(const PolygonNetwork& net, const VertexData<double>& z) {
  VertexData<double> area(net.vertices.size(), 0.0);
  auto point = [&](int i) { return Point3(net.vertices[i].x(), net.vertices[i].y(), z[i]); };
  for (std::size_t f = 0; f < net.faces.size(); ++f) {
    if (!net.face_loaded[f]) continue;
    const std::vector<int>& face = net.faces[f];
    Point3 c = Point3::Zero();
    for (int v : face)
      c += point(v);
    c /= double(face.size());
    // Each face edge (u, v) gives u and v a quarter of |(p_v - p_u) x (c_f - p_u)| (the
    // triangle u, v, c_f has twice that area; compas_tna splits it between u and v).
    for (std::size_t k = 0; k < face.size(); ++k) {
      const int u = face[k], v = face[(k + 1) % face.size()];
      const double a = 0.25 * (point(v) - point(u)).cross(c - point(u)).norm();
      area[u] += a;
      area[v] += a;
    }
  }
  return area;
}

std::vector<Face> fan_triangulate(const std::vector<std::vector<int>>& faces) {
  std::vector<Face> out;
  for (const std::vector<int>& f : faces)
    for (std::size_t k = 1; k + 1 < f.size(); ++k)
      out.push_back({f[0], f[k], f[k + 1]});
  return out;
}

namespace {

/// The connectivity the height solver needs (edges and each vertex's neighbours and edges);
/// faces play no part in a polygonal network's equilibrium.
MeshTopology edgeTopology(const PolygonNetwork& net) {
  MeshTopology t;
  const int n = int(net.vertices.size());
  t.num_vertices = n;
  t.edges = net.edges;
  std::vector<std::vector<std::pair<int, int>>> around(n);  // (neighbour, edge)
  for (std::size_t e = 0; e < net.edges.size(); ++e) {
    around[net.edges[e][0]].push_back({net.edges[e][1], int(e)});
    around[net.edges[e][1]].push_back({net.edges[e][0], int(e)});
  }
  t.vertex_neighbors.reserve(n, 2 * net.edges.size());
  t.vertex_edges.reserve(n, 2 * net.edges.size());
  t.isolated.assign(n, false);
  t.on_boundary.assign(n, false);
  for (int v = 0; v < n; ++v) {
    std::sort(around[v].begin(), around[v].end());
    t.vertex_neighbors.start_list();
    t.vertex_edges.start_list();
    for (const auto& [u, e] : around[v]) {
      t.vertex_neighbors.push(u);
      t.vertex_edges.push(e);
    }
    t.isolated[v] = around[v].empty();
  }
  return t;
}

ThrustNetwork assemble(const PolygonNetwork& net, const EdgeData<double>& q,
                       const VertexData<double>& F, const VertexData<double>& z, int iterations) {
  const std::size_t n = net.vertices.size();
  ThrustNetwork out;
  out.vertices.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    out.vertices[i] = Point3(net.vertices[i].x(), net.vertices[i].y(), z[i]);
  out.faces = loaded_triangles(net);  // unloaded faces are openings: not part of the surface
  out.edges = net.edges;
  out.force_densities = q;
  out.loads = F;
  out.supported = net.supported;
  out.hidden.assign(n, false);
  out.power_cell_areas.assign(n, 0.0);
  out.iterations = iterations;
  complete_equilibrium(out);
  return out;
}

VertexData<bool> fixedFlags(const PolygonNetwork& net) {
  return net.supported;
}

VertexData<double> storedSupportHeights(const PolygonNetwork& net) {
  VertexData<double> z(net.vertices.size(), 0.0);
  for (std::size_t i = 0; i < z.size(); ++i)
    if (net.supported[i]) z[i] = net.vertices[i].z();
  return z;
}

HeightSolverOptions directOptions() {
  HeightSolverOptions o;
  o.method = SolveMethod::direct;  // imported networks are small; the edge topology suffices
  return o;
}

}  // namespace

ThrustNetwork solve_polygon_network(const PolygonNetwork& net, const EdgeData<double>& q,
                                    const VertexData<double>& F) {
  validate_polygon_network(net);
  HeightSolver solver(edgeTopology(net), fixedFlags(net), directOptions());
  solver.factorize(q);
  const VertexData<double> z = solver.solve(F, storedSupportHeights(net));
  return assemble(net, q, F, z, 1);
}

std::vector<Face> loaded_triangles(const PolygonNetwork& net) {
  std::vector<std::vector<int>> loaded;
  for (std::size_t f = 0; f < net.faces.size(); ++f)
    if (net.face_loaded[f]) loaded.push_back(net.faces[f]);
  return fan_triangulate(loaded);
}

ThrustNetwork solve_polygon_loaded(const PolygonNetwork& net, const EdgeData<double>& q,
                                   const HeightLoads& loads, bool constant_loads,
                                   const HeightTarget& target, LoadFixedPointOptions o) {
  validate_polygon_network(net);
  HeightSolver solver(edgeTopology(net), fixedFlags(net), directOptions());
  solver.factorize(q);  // once: q and the connectivity stay fixed through the iteration
  const auto solve = [&](const VertexData<double>& F, const VertexData<double>& zf,
                         double accuracy) { return solver.solve(F, zf, accuracy); };
  if (o.span == 0) {
    double lo[2] = {std::numeric_limits<double>::infinity(),
                    std::numeric_limits<double>::infinity()};
    double hi[2] = {-lo[0], -lo[1]};
    for (const Point3& v : net.vertices)
      for (int k = 0; k < 2; ++k)
        lo[k] = std::min(lo[k], v[k]), hi[k] = std::max(hi[k], v[k]);
    o.span = std::max(hi[0] - lo[0], hi[1] - lo[1]);
  }
  const LoadFixedPointResult x = solve_load_fixed_point(solve, loads, storedSupportHeights(net),
                                                        fixedFlags(net), constant_loads, target, o);
  EdgeData<double> scaled = q;
  for (double& v : scaled)
    v *= x.lambda;
  ThrustNetwork out = assemble(net, scaled, x.F, x.z, x.iterations);
  out.lambda = x.lambda;
  return out;
}

ThrustNetwork solve_polygon_self_weight(const PolygonNetwork& net, const EdgeData<double>& q,
                                        const PolygonSelfWeight& o) {
  return solve_polygon_self_weight(net, q, o, {});
}

ThrustNetwork solve_polygon_self_weight(const PolygonNetwork& net, const EdgeData<double>& q,
                                        const PolygonSelfWeight& o, const HeightTarget& target) {
  const std::size_t n = net.vertices.size();
  const auto loads = [&](const VertexData<double>& z) {
    const VertexData<double> area = compas_tributary_areas(net, z);
    VertexData<double> F(n);
    for (std::size_t i = 0; i < n; ++i)
      F[i] = o.density * (o.use_network_thickness ? net.thickness[i] : o.thickness) * area[i] -
             net.point_loads[i].z();
    return F;
  };
  LoadFixedPointOptions fp;
  fp.max_iterations = o.max_iterations;
  fp.tolerance = o.tolerance;
  return solve_polygon_loaded(net, q, loads, false, target, fp);
}

ThrustNetwork polygon_network_state(const PolygonNetwork& net, const EdgeData<double>& q,
                                    double density) {
  validate_polygon_network(net);
  const std::size_t n = net.vertices.size();
  VertexData<double> z(n), F(n);
  for (std::size_t i = 0; i < n; ++i)
    z[i] = net.vertices[i].z();
  const VertexData<double> area = compas_tributary_areas(net, z);
  for (std::size_t i = 0; i < n; ++i)
    F[i] = density * net.thickness[i] * area[i] - net.point_loads[i].z();
  return assemble(net, q, F, z, 0);
}

PolygonNetwork polygon_network_from(const PowerDiagram& d, const EdgeData<double>& r,
                                    double thickness) {
  const Triangulation& t = d.triangulation;
  const std::size_t n = t.points.size();
  PolygonNetwork net;
  net.vertices.resize(n);
  net.supported.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const bool fixed = t.supported[i] || d.topology.isolated[i];
    net.supported[i] = fixed;
    net.vertices[i] = Point3(t.points[i].x(), t.points[i].y(),
                             t.supported[i] && !d.topology.isolated[i] ? t.support_z[i] : 0.0);
  }
  for (const Face& f : t.faces)
    net.faces.push_back({f[0], f[1], f[2]});
  net.face_loaded.assign(net.faces.size(), true);
  net.edges = d.topology.edges;
  net.q = r;
  net.thickness.assign(n, thickness);
  net.point_loads.assign(n, Point3::Zero());
  return net;
}

}  // namespace vaultgraph::geometry
