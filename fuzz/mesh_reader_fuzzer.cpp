// Fuzz harness: mesh text through the OFF / OBJ / PLY reader and on into the point set the
// PointSet node's `mesh` layout builds from it. Compiled once per format; the extension
// comes from VAULTGRAPH_FUZZ_MESH_EXT (".off", ".obj" or ".ply").
#include <cstddef>
#include <cstdint>
#include <exception>

#include "fuzz_input.hpp"
#include "geometry/io/mesh_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto text = vaultgraph::fuzz::fuzzInput(data, size);
  if (!text) return 0;
  try {
    const vaultgraph::geometry::MeshData mesh =
        vaultgraph::geometry::read_mesh_text(*text, VAULTGRAPH_FUZZ_MESH_EXT);
    (void)vaultgraph::geometry::point_set_from_mesh(mesh);
  } catch (const std::exception&) {
    // a node turns any exception into an error naming the node: that is the contract
  }
  return 0;
}
