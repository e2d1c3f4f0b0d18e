// The streamed mesh writers: OBJ holds the doubles themselves (not float32), binary PLY holds
// every record bit for bit, and both are the same bytes every time.
#include <catch2/catch.hpp>
#include <cstdint>
#include <cstring>
#include <sstream>

#include "fixtures.hpp"
#include "geometry/equilibrium/height_solve.hpp"
#include "geometry/io/mesh_io.hpp"
#include "geometry/io/stream_writers.hpp"

using namespace vaultgraph::geometry;
using namespace fixtures;

namespace {

ThrustNetwork solvedNetwork(int n, Triangulation& t) {
  const PointSet ps = jittered_square(n, 2);
  t = regular_triangulation(ps, constant_weights(ps.size(), 0.0));
  const PowerDiagram d = power_dual(t);
  return solve_heights(d, hodge_star(d), loads_per_cell_area(d, 1.0));
}

/// Reads a little-endian T at `at` and advances it.
template <class T>
T take(const std::string& bytes, std::size_t& at) {
  T x;
  std::memcpy(&x, bytes.data() + at, sizeof(T));
  at += sizeof(T);
  return x;
}

}  // namespace

TEST_CASE("stream writers: OBJ vertices are the network's doubles exactly", "[geometry][io]") {
  Triangulation t;
  const ThrustNetwork net = solvedNetwork(9, t);
  std::istringstream obj(write_obj(net));
  std::string tag;
  std::size_t v = 0, f = 0;
  while (obj >> tag) {
    if (tag == "v") {
      std::string x, y, z;
      obj >> x >> y >> z;
      REQUIRE(v < net.vertices.size());
      CHECK(std::stod(x) == net.vertices[v].x());
      CHECK(std::stod(y) == net.vertices[v].y());
      CHECK(std::stod(z) == net.vertices[v].z());
      ++v;
    } else if (tag == "f") {
      int a, b, c;
      obj >> a >> b >> c;
      CHECK(Face{a - 1, b - 1, c - 1} == net.faces[f]);
      ++f;
    } else {
      std::string rest;
      std::getline(obj, rest);
    }
  }
  CHECK(v == net.vertices.size());
  CHECK(f == net.faces.size());
}

TEST_CASE("stream writers: binary PLY records decode to the network's values", "[geometry][io]") {
  Triangulation t;
  const ThrustNetwork net = solvedNetwork(7, t);
  std::ostringstream os;
  write_ply_binary(os, net, t.weights);
  const std::string ply = os.str();
  const std::string endHeader = "end_header\n";
  const std::size_t body = ply.find(endHeader) + endHeader.size();
  const std::string header = ply.substr(0, body);
  CHECK(header.rfind("ply\nformat binary_little_endian 1.0\n", 0) == 0);
  CHECK(header.find("element vertex " + std::to_string(net.vertices.size()) + "\n") !=
        std::string::npos);
  CHECK(header.find("element edge " + std::to_string(net.edges.size()) + "\n") !=
        std::string::npos);
  const std::size_t records =
      net.vertices.size() * 42 + net.faces.size() * 13 + net.edges.size() * 24;
  REQUIRE(ply.size() == body + records);
  std::size_t at = body;
  for (std::size_t i = 0; i < net.vertices.size(); ++i) {
    CHECK(take<double>(ply, at) == net.vertices[i].x());
    CHECK(take<double>(ply, at) == net.vertices[i].y());
    CHECK(take<double>(ply, at) == net.vertices[i].z());
    CHECK(take<double>(ply, at) == t.weights[i]);
    CHECK(take<double>(ply, at) == net.loads[i]);
    CHECK(take<std::uint8_t>(ply, at) == net.supported[i]);
    CHECK(take<std::uint8_t>(ply, at) == net.hidden[i]);
  }
  for (const Face& f : net.faces) {
    CHECK(take<std::uint8_t>(ply, at) == 3);
    for (int k = 0; k < 3; ++k)
      CHECK(take<std::int32_t>(ply, at) == f[k]);
  }
  for (std::size_t e = 0; e < net.edges.size(); ++e) {
    CHECK(take<std::int32_t>(ply, at) == net.edges[e][0]);
    CHECK(take<std::int32_t>(ply, at) == net.edges[e][1]);
    CHECK(take<double>(ply, at) == net.force_densities[e]);
    CHECK(take<double>(ply, at) == net.axial_forces[e]);
  }
  std::ostringstream again;
  write_ply_binary(again, net, t.weights);
  CHECK(again.str() == ply);
}

TEST_CASE("stream writers: a triangulation's binary PLY has its vertices and faces",
          "[geometry][io]") {
  Triangulation t;
  solvedNetwork(6, t);
  std::ostringstream os;
  write_ply_binary(os, t);
  const std::string ply = os.str();
  const std::size_t body = ply.find("end_header\n") + 11;
  REQUIRE(ply.size() == body + t.points.size() * 34 + t.faces.size() * 13);
  std::size_t at = body;
  CHECK(take<double>(ply, at) == t.points[0].x());
  CHECK(take<double>(ply, at) == t.points[0].y());
  CHECK(take<double>(ply, at) == 0.0);
  CHECK(take<double>(ply, at) == t.weights[0]);
}
