// Mesh envelopes refuse meshes that cannot be an envelope, naming the place: an intrados above
// the extrados (the two files swapped) and a mesh that is not a height field over the plan (two
// layers, or a fold: one plan point under two triangles, where the lowest-index one would
// silently win). A valid pair over the same plan, and a middle-surface mesh, are accepted and
// say what they are.
#include <catch2/catch.hpp>
#include <sstream>

#include "geometry/assessment/mesh_envelope.hpp"
#include "geometry/io/mesh_read.hpp"

using namespace vaultgraph::geometry;
using Catch::Matchers::Contains;

namespace {
/// The square [0, 2]^2 as a 2 x 2 grid of quads at heights z(x, y) = base + slope * x, OBJ.
std::string square(double base, double slope) {
  std::ostringstream obj;
  for (int j = 0; j <= 2; ++j)
    for (int i = 0; i <= 2; ++i)
      obj << "v " << i << " " << j << " " << base + slope * i << "\n";
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      const int a = 1 + j * 3 + i;
      obj << "f " << a << " " << a + 1 << " " << a + 4 << " " << a + 3 << "\n";
    }
  return obj.str();
}

MeshData mesh(const std::string& obj) {
  return read_mesh_text(obj, ".obj", "test.obj");
}
}  // namespace

TEST_CASE("mesh envelope: an intrados above the extrados is an error naming the point") {
  const MeshData low = mesh(square(1.0, 0.1)), high = mesh(square(1.5, 0.1));
  CHECK_NOTHROW(make_mesh_envelope(low, high, 0.0));
  CHECK_THROWS_WITH(make_mesh_envelope(high, low, 0.0),
                    Contains("the intrados lies above the extrados at (0, 0)"));
  // crossing surfaces: equal at x = 1, the intrados above beyond it
  const MeshData crossing = mesh(square(0.5, 0.5));  // 0.5 .. 1.5 against 1.0 .. 1.2
  CHECK_THROWS_WITH(make_mesh_envelope(crossing, mesh(square(1.0, 0.1)), 0.0),
                    Contains("the intrados lies above the extrados at (2, 0)"));
}

TEST_CASE("mesh envelope: a mesh that is not a height field over the plan is an error") {
  // two layers of the same square in one file: every plan point under two triangles
  std::string layers = square(1.0, 0.0);
  std::istringstream second(square(2.0, 0.0));
  for (std::string line; std::getline(second, line);) {
    if (line[0] == 'v') layers += line + "\n";
    if (line[0] == 'f') {  // shift the indices by the first layer's 9 vertices
      std::istringstream f(line.substr(2));
      layers += "f";
      for (int k; f >> k;)
        layers += " " + std::to_string(k + 9);
      layers += "\n";
    }
  }
  const MeshData two = mesh(layers);
  CHECK_THROWS_WITH(make_middle_mesh_envelope(two, 0.1, 0.0),
                    Contains("the middle mesh is not a height field over the plan"));
  CHECK_THROWS_WITH(make_mesh_envelope(mesh(square(0.0, 0.0)), two, 0.0),
                    Contains("the extrados mesh is not a height field over the plan"));
  // a fold: the last vertex column pulled back over the middle one (x = 2 -> x = 0.5)
  std::string folded = square(1.0, 0.1);
  for (const char* from : {"v 2 0 ", "v 2 1 ", "v 2 2 "}) {
    std::string to = from;
    to[2] = '0', to.insert(3, ".5");
    folded.replace(folded.find(from), std::string(from).size(), to);
  }
  CHECK_THROWS_WITH(make_middle_mesh_envelope(mesh(folded), 0.1, 0.0),
                    Contains("not a height field") && Contains("overlap"));
}

TEST_CASE("mesh envelope: a valid middle-surface mesh is accepted and is a middle_mesh") {
  const auto e = make_middle_mesh_envelope(mesh(square(1.0, 0.1)), 0.2, 0.0);
  CHECK(e->kind() == "middle_mesh");
  CHECK(e->middle(Point2(1.5, 0.5)) == Approx(1.15));
  CHECK(make_mesh_envelope(mesh(square(1.0, 0.1)), mesh(square(1.5, 0.1)), 0.0)->kind() ==
        "meshes");
}
