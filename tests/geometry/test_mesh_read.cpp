// The exact mesh readers: OBJ / OFF / PLY (ASCII and binary) coordinates come back as the
// doubles written, polygons are fan-triangulated, and every malformed file of
// tests/data/bad_inputs is an error naming the file and the line (or element), not a vertex or
// face dropped, a float32 rounding, an endless loop or an allocation the file cannot back.
#include <catch2/catch.hpp>
#include <cstring>

#include "geometry/io/mesh_read.hpp"

using namespace vaultgraph::geometry;
using Catch::Matchers::Contains;

namespace {
const std::string kBad = std::string(VAULTGRAPH_SOURCE_DIR) + "/tests/data/bad_inputs/";

// Decimal texts whose nearest float32 is not the double they denote.
const double kX = 0.123456789012345, kY = 0.30000000000000004, kZ = -7.1e-5;

/// The message read_mesh throws for `file`, "" when it reads.
std::string error_of(const std::string& file) {
  try {
    read_mesh(kBad + file);
  } catch (const GeometryError& e) {
    return e.what();
  }
  return "";
}

void append_binary(std::string& out, double v, bool big_endian) {
  unsigned char b[8];
  std::memcpy(b, &v, 8);
  if (big_endian)
    for (int k = 0; k < 4; ++k)
      std::swap(b[k], b[7 - k]);
  out.append(reinterpret_cast<const char*>(b), 8);
}

void append_binary(std::string& out, std::int32_t v, bool big_endian) {
  unsigned char b[4];
  std::memcpy(b, &v, 4);
  if (big_endian) {
    std::swap(b[0], b[3]);
    std::swap(b[1], b[2]);
  }
  out.append(reinterpret_cast<const char*>(b), 4);
}

void check_exact(const MeshData& m) {
  REQUIRE(m.vertices.size() == 3);
  REQUIRE(m.faces.size() == 1);
  CHECK(m.vertices[0].x() == kX);
  CHECK(m.vertices[1].y() == kY);
  CHECK(m.vertices[2].z() == kZ);
}
}  // namespace

TEST_CASE("mesh read: OBJ, OFF and ASCII PLY coordinates are the doubles written",
          "[geometry][io]") {
  check_exact(
      read_mesh_text("v 0.123456789012345 0 0\nv 1 0.30000000000000004 0\n"
                     "v 0 1 -7.1e-5\nf 1 2 3\n",
                     ".obj"));
  check_exact(
      read_mesh_text("OFF\n3 1 0\n0.123456789012345 0 0\n1 0.30000000000000004 0\n"
                     "0 1 -7.1e-5\n3 0 1 2\n",
                     ".off"));
  check_exact(
      read_mesh_text("ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\n"
                     "property double y\nproperty double z\nelement face 1\n"
                     "property list uchar int vertex_indices\nend_header\n"
                     "0.123456789012345 0 0\n1 0.30000000000000004 0\n0 1 -7.1e-5\n"
                     "3 0 1 2\n",
                     ".PLY"));
}

TEST_CASE("mesh read: binary PLY, little and big endian, keeps double coordinates",
          "[geometry][io]") {
  for (bool big : {false, true}) {
    INFO((big ? "big endian" : "little endian"));
    std::string ply = std::string("ply\nformat ") +
                      (big ? "binary_big_endian" : "binary_little_endian") +
                      " 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
                      "property double z\nproperty uchar flag\nelement face 1\n"
                      "property list uchar int vertex_indices\nend_header\n";
    const double v[3][3] = {{kX, 0, 0}, {1, kY, 0}, {0, 1, kZ}};
    for (const auto& p : v) {
      for (double c : p)
        append_binary(ply, c, big);
      ply += char(1);  // flag, skipped
    }
    ply += char(3);
    for (std::int32_t i : {0, 1, 2})
      append_binary(ply, i, big);
    check_exact(read_mesh_text(ply, ".ply"));
  }
}

TEST_CASE("mesh read: polygons fan-triangulate, OBJ corners may be v/t/n or negative",
          "[geometry][io]") {
  const MeshData m = read_mesh_text(
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nf -4/1/1 -3/1/1 -2//1 -1\n", ".obj");
  REQUIRE(m.faces == std::vector<Face>{{0, 1, 2}, {0, 2, 3}});
  // a clockwise mesh is turned counter-clockwise (by majority), as before
  const MeshData cw = read_mesh_text("OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 3 2 1 0\n", ".off");
  REQUIRE(cw.faces == std::vector<Face>{{3, 1, 2}, {3, 0, 1}});
}

TEST_CASE("mesh read: a non-finite coordinate is an error at its line, not a dropped vertex",
          "[geometry][io]") {
  CHECK_THAT(error_of("obj_nan_vertex.obj"),
             Contains("obj_nan_vertex.obj:3: vertex coordinate 'nan' is not a finite number"));
  CHECK_THROWS_WITH(read_mesh_text("OFF\n3 1 0\n0 0 0\ninf 0 0\n0 1 0\n3 0 1 2\n", ".off", "m"),
                    Contains("m:4: vertex coordinate 'inf'"));
}

TEST_CASE("mesh read: an edge of three faces is an error naming the edge and the faces",
          "[geometry][io]") {
  CHECK_THAT(error_of("obj_non_manifold_edge.obj"),
             Contains("edge (1, 2) (vertices numbered from 0) is shared by 3 faces") &&
                 Contains("(line 7, line 8, line 9)") && Contains("not manifold"));
  // two faces running along an edge the same way (OpenMesh dropped the second)
  CHECK_THROWS_WITH(
      read_mesh_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 3 4\n", ".obj", "m"),
      Contains("m:6: edge (1, 2) (vertices numbered from 0) runs the same way as in the face at "
               "line 5"));
  CHECK_THROWS_WITH(read_mesh_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 2\n", ".obj", "m"),
                    Contains("m:4: face names vertex 1 twice"));
  CHECK_THROWS_WITH(read_mesh_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", ".obj", "m"),
                    Contains("m:4: face corner 4 names no vertex"));
  CHECK_THROWS_WITH(read_mesh_text("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", ".off", "m"),
                    Contains("m:6: face corner 3 is not a vertex (the file has 3)"));
}

TEST_CASE("mesh read: an OFF face count of -1 is an error at the header line", "[geometry][io]") {
  CHECK_THAT(error_of("off_negative_face_count.off"),
             Contains("off_negative_face_count.off:2: face count '-1' is not a number from 0"));
}

TEST_CASE("mesh read: counts the file cannot hold are errors at its end, nothing allocated",
          "[geometry][io]") {
  CHECK_THAT(error_of("ply_huge_vertex_count.ply"),
             Contains("ply_huge_vertex_count.ply:9: end of file in item 0 of the "
                      "1000000000000 'vertex' items declared at line 3"));
  CHECK_THAT(error_of("ply_binary_huge_vertex_count.ply"),
             Contains("the file ends before the 1000000000000 items of element 'vertex' "
                      "declared at line 3 (0 bytes left)"));
  CHECK_THAT(error_of("off_huge_vertex_count.off"),
             Contains("off_huge_vertex_count.off:4: end of file after 2 of the 1000000000 "
                      "vertices declared at line 2"));
  // a face list longer than the rest of the file
  CHECK_THROWS_WITH(read_mesh_text("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                   "property float y\nproperty float z\nelement face 1\n"
                                   "property list uint int vertex_indices\nend_header\n"
                                   "0 0 0\n1 0 0\n0 1 0\n4000000000 0 1\n",
                                   ".ply", "m"),
                    Contains("m:13: end of file in item 0 of the 1 'face' items"));
}

TEST_CASE("mesh read: malformed headers and unknown formats are located errors", "[geometry][io]") {
  CHECK_THROWS_WITH(read_mesh_text("OFF BINARY\n", ".off", "m"),
                    Contains("m:1: binary OFF is not supported"));
  CHECK_THROWS_WITH(read_mesh_text("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                                   "end_header\n0\n",
                                   ".ply", "m"),
                    Contains("m:3: element 'vertex' has no scalar property y"));
  CHECK_THROWS_WITH(read_mesh_text("ply\nformat ascii 1.0\n", ".ply", "m"),
                    Contains("m:2: end of file in the header"));
  CHECK_THROWS_WITH(read_mesh_text("v 0 0 0\n", ".stl", "m"), Contains("unknown mesh format"));
  CHECK_THROWS_WITH(read_mesh_text("v 0 0 0\n", ".obj", "m"), Contains("m: mesh has no faces"));
}
