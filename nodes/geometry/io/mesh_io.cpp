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
