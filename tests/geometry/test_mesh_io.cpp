// Writers and readers: OBJ / PLY / SVG strings and OpenMesh reading of a given initial mesh.
#include <catch2/catch.hpp>
#include <sstream>

#include "fixtures.hpp"
#include "geometry/equilibrium/height_solve.hpp"
#include "geometry/io/mesh_io.hpp"

using namespace vaultgraph::geometry;
using namespace fixtures;
using Catch::Matchers::Contains;

namespace {
struct Solved {
  PointSet ps;
  Triangulation t;
  PowerDiagram d;
  EdgeData<double> r;
  ThrustNetwork net;
};
Solved solved(int n) {
  Solved s;
  s.ps = jittered_square(n, 1);
  s.t = regular_triangulation(s.ps, constant_weights(s.ps.size(), 0.0));
  s.d = power_dual(s.t);
  s.r = hodge_star(s.d);
  s.net = solve_heights(s.d, s.r, loads_per_cell_area(s.d, 1.0));
  return s;
}
}  // namespace

TEST_CASE("mesh io: OBJ round-trips through OpenMesh with the same faces and heights",
          "[geometry][io]") {
  const Solved s = solved(7);
  const std::string obj = write_obj(s.net);
  const MeshData back = read_mesh_text(obj, ".obj");
  REQUIRE(back.vertices.size() == s.net.vertices.size());
  REQUIRE(canonical_faces(back.faces) == s.net.faces);
  for (std::size_t i = 0; i < back.vertices.size(); ++i)
    REQUIRE((back.vertices[i] - s.net.vertices[i]).norm() < 1e-6);  // OpenMesh reads OBJ as float
}

TEST_CASE("mesh io: PLY has vertex, face and edge elements with force densities",
          "[geometry][io]") {
  const Solved s = solved(5);
  const std::string ply = write_ply(s.net, s.t.weights);
  REQUIRE_THAT(ply, Contains("element vertex " + std::to_string(s.net.vertices.size())));
  REQUIRE_THAT(ply, Contains("element edge " + std::to_string(s.net.edges.size())));
  REQUIRE_THAT(ply, Contains("property double force_density"));
  // OpenMesh reads the vertex and face part back
  const MeshData back = read_mesh_text(ply, ".ply");
  REQUIRE(back.faces.size() == s.net.faces.size());
}

TEST_CASE("mesh io: a triangulation writes as OBJ and PLY that OpenMesh reads back",
          "[geometry][io]") {
  const Solved s = solved(6);
  REQUIRE(canonical_faces(read_mesh_text(write_obj(s.t), ".obj").faces) == s.t.faces);
  const std::string ply = write_ply(s.t);
  REQUIRE_THAT(ply, Contains("property double weight"));
  REQUIRE(read_mesh_text(ply, ".ply").faces.size() == s.t.faces.size());
}

TEST_CASE("mesh io: a given OFF mesh becomes a point set and flips to a regular triangulation",
          "[geometry][io]") {
  // unit square split into 4 triangles around a centre vertex, listed clockwise
  const std::string off =
      "OFF\n5 4 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 0.5 0\n"
      "3 0 4 1\n3 1 4 2\n3 2 4 3\n3 3 4 0\n";
  const MeshData m = read_mesh_text(off, ".off");
  const PointSet ps = point_set_from_mesh(m);
  REQUIRE(ps.loops.size() == 1);
  REQUIRE(ps.loops[0].size() == 4);
  REQUIRE(ps.supported == VertexData<bool>{true, true, true, true, false});
  const Triangulation t = regular_triangulation(ps, constant_weights(5, 0.0), m.faces);
  REQUIRE(t.faces.size() == 4);
  REQUIRE(t.hidden.empty());
  REQUIRE_THROWS_AS(read_mesh("/nonexistent/mesh.off"), GeometryError);
}

TEST_CASE(
    "mesh io: OBJ coordinates are doubles in shortest round-trip form (issue 13: -2.922 was "
    "written as -2.9219999313354492)",
    "[geometry][io]") {
  Solved s = solved(5);
  s.net.vertices[0] = Eigen::Vector3d(-4.75, -2.922, 0.1 + 0.2);  // 0.1 + 0.2 needs 17 digits
  const std::string obj = write_obj(s.net);
  CHECK_THAT(obj, Contains("v -4.75 -2.922 0.30000000000000004\n"));
  // every coordinate parses back to the same double
  std::istringstream in(obj);
  std::string tag;
  std::size_t i = 0;
  while (in >> tag)
    if (tag == "v") {
      double x, y, z;
      in >> x >> y >> z;
      REQUIRE(i < s.net.vertices.size());
      CHECK(Eigen::Vector3d(x, y, z) == s.net.vertices[i]);
      ++i;
    } else {
      std::getline(in, tag);
    }
  CHECK(i == s.net.vertices.size());
}
