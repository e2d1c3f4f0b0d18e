// Binary glTF writer (see glb_writer.hpp). Layout (glTF 2.0 spec, section 4.4 "GLB File
// Format"): a 12-byte header (magic "glTF", version 2, total length), a JSON chunk padded
// with spaces to 4 bytes, a BIN chunk padded with zeros: positions (float32 x 3 per
// vertex), triangle indices (uint32 x 3 per face), edge indices (uint32 x 2 per edge).
#include "geometry/io/glb_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <sstream>
#include <string>

#include "geometry/core/number_text.hpp"

namespace vaultgraph::geometry {

namespace {

void putU32(std::ostream& os, std::uint32_t v) {
  const unsigned char b[4] = {static_cast<unsigned char>(v), static_cast<unsigned char>(v >> 8),
                              static_cast<unsigned char>(v >> 16),
                              static_cast<unsigned char>(v >> 24)};
  os.write(reinterpret_cast<const char*>(b), 4);
}

void putF32(std::string& bin, float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, 4);
  for (int k = 0; k < 4; ++k)
    bin += static_cast<char>((u >> (8 * k)) & 0xFF);
}

void putIndex(std::string& bin, int i) {
  const auto u = static_cast<std::uint32_t>(i);
  for (int k = 0; k < 4; ++k)
    bin += static_cast<char>((u >> (8 * k)) & 0xFF);
}

}  // namespace

double write_glb(std::ostream& os, const VertexData<Point3>& vertices,
                 const std::vector<Face>& faces, const EdgeData<Edge>& edges) {
  const std::size_t n = vertices.size();
  Point3 lo = Point3::Constant(n ? std::numeric_limits<double>::infinity() : 0);
  Point3 hi = Point3::Constant(n ? -std::numeric_limits<double>::infinity() : 0);
  for (const Point3& v : vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const Point3 offset = (lo + hi) / 2;
  std::string bin;
  bin.reserve(12 * n + 12 * faces.size() + 8 * edges.size());
  double worst = 0;
  float fmin[3] = {0, 0, 0}, fmax[3] = {0, 0, 0};
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      const float f = static_cast<float>(vertices[i][k] - offset[k]);
      worst = std::max(worst, std::abs(double(f) + offset[k] - vertices[i][k]));
      fmin[k] = i == 0 ? f : std::min(fmin[k], f);
      fmax[k] = i == 0 ? f : std::max(fmax[k], f);
      putF32(bin, f);
    }
  const std::size_t positionBytes = bin.size();
  for (const Face& f : faces)
    for (int c : f)
      putIndex(bin, c);
  const std::size_t faceBytes = bin.size() - positionBytes;
  for (const Edge& e : edges)
    for (int c : e)
      putIndex(bin, c);
  const std::size_t edgeBytes = bin.size() - positionBytes - faceBytes;
  while (bin.size() % 4)
    bin += '\0';

  // z-up to y-up: a rotation of -90 degrees about x, as the quaternion (x, y, z, w)
  const double h = std::sqrt(0.5);
  std::ostringstream js;
  auto vec3 = [&](const float* a) {
    js << '[' << Shortest{a[0]} << ',' << Shortest{a[1]} << ',' << Shortest{a[2]} << ']';
  };
  js << R"({"asset":{"version":"2.0","generator":"vaultgraph"},"scene":0,"scenes":[{"nodes":[0]}],)"
     << R"("nodes":[{"name":"z-up to y-up","rotation":[)" << Shortest{-h} << ",0,0," << Shortest{h}
     << R"(],"children":[1]},{"name":"thrust network","mesh":0,"translation":[)"
     << Shortest{offset.x()} << ',' << Shortest{offset.y()} << ',' << Shortest{offset.z()}
     << R"(],"extras":{"vaultgraph_offset":[)" << Shortest{offset.x()} << ','
     << Shortest{offset.y()} << ',' << Shortest{offset.z()}
     << R"(],"vaultgraph_max_position_error":)" << Shortest{worst} << "}}],"
     << R"("meshes":[{"name":"thrust network","primitives":[{"attributes":{"POSITION":0},"indices":1,"mode":4},)"
     << R"({"attributes":{"POSITION":0},"indices":2,"mode":1}]}],)"
     << R"("buffers":[{"byteLength":)" << bin.size() << "}],"
     << R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":)" << positionBytes
     << R"(,"target":34962},{"buffer":0,"byteOffset":)" << positionBytes << R"(,"byteLength":)"
     << faceBytes << R"(,"target":34963},{"buffer":0,"byteOffset":)" << positionBytes + faceBytes
     << R"(,"byteLength":)" << edgeBytes << R"(,"target":34963}],)"
     << R"("accessors":[{"bufferView":0,"componentType":5126,"count":)" << n
     << R"(,"type":"VEC3","min":)";
  vec3(fmin);
  js << R"(,"max":)";
  vec3(fmax);
  js << R"(},{"bufferView":1,"componentType":5125,"count":)" << 3 * faces.size()
     << R"(,"type":"SCALAR"},{"bufferView":2,"componentType":5125,"count":)" << 2 * edges.size()
     << R"(,"type":"SCALAR"}]})";
  std::string json = js.str();
  while (json.size() % 4)
    json += ' ';
  const std::size_t total = 12 + 8 + json.size() + 8 + bin.size();
  os.write("glTF", 4);
  putU32(os, 2);
  putU32(os, static_cast<std::uint32_t>(total));
  putU32(os, static_cast<std::uint32_t>(json.size()));
  os.write("JSON", 4);
  os << json;
  putU32(os, static_cast<std::uint32_t>(bin.size()));
  os.write("BIN\0", 4);
  os.write(bin.data(), static_cast<std::streamsize>(bin.size()));
  return worst;
}

}  // namespace vaultgraph::geometry
