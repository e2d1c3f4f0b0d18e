// OBJ and binary PLY writers (see stream_writers.hpp). Records are packed into a buffer that
// is flushed every few hundred kilobytes, so memory stays flat however big the mesh.
#include "geometry/io/stream_writers.hpp"

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "geometry/core/number_text.hpp"

namespace vaultgraph::geometry {

namespace {

/// Little-endian binary records, buffered.
class BinaryRecords {
 public:
  explicit BinaryRecords(std::ostream& out) : out_(out) { buffer_.reserve(kFlushAt + 64); }
  ~BinaryRecords() { flush(); }
  template <class T>
  BinaryRecords& put(T x) {
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, &x, sizeof(T));
    if (!hostIsLittleEndian())
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i)
        std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
    buffer_.insert(buffer_.end(), bytes, bytes + sizeof(T));
    if (buffer_.size() >= kFlushAt) flush();
    return *this;
  }
  void flush() {
    out_.write(buffer_.data(), std::streamsize(buffer_.size()));
    buffer_.clear();
  }

 private:
  static bool hostIsLittleEndian() {
    const std::uint16_t one = 1;
    unsigned char first;
    std::memcpy(&first, &one, 1);
    return first == 1;
  }
  static constexpr std::size_t kFlushAt = 1 << 18;
  std::ostream& out_;
  std::vector<char> buffer_;
};

void putFaces(BinaryRecords& r, const std::vector<Face>& faces) {
  for (const Face& f : faces)
    r.put<std::uint8_t>(3).put<std::int32_t>(f[0]).put<std::int32_t>(f[1]).put<std::int32_t>(f[2]);
}

}  // namespace

void write_ply_header(std::ostream& out, const ThrustNetwork& net, const char* format) {
  out << "ply\nformat " << format << " 1.0\ncomment vaultgraph thrust network\n"
      << "element vertex " << net.vertices.size() << "\n"
      << "property double x\nproperty double y\nproperty double z\n"
      << "property double weight\nproperty double load\n"
      << "property uchar supported\nproperty uchar hidden\n"
      << "element face " << net.faces.size() << "\n"
      << "property list uchar int vertex_indices\n"
      << "element edge " << net.edges.size() << "\n"
      << "property int vertex1\nproperty int vertex2\n"
      << "property double force_density\nproperty double axial_force\n"
      << "end_header\n";
}

void write_ply_header(std::ostream& out, const Triangulation& t, const char* format) {
  out << "ply\nformat " << format << " 1.0\ncomment vaultgraph regular triangulation\n"
      << "element vertex " << t.points.size() << "\n"
      << "property double x\nproperty double y\nproperty double z\n"
      << "property double weight\nproperty uchar supported\nproperty uchar hidden\n"
      << "element face " << t.faces.size() << "\n"
      << "property list uchar int vertex_indices\nend_header\n";
}

void write_obj(std::ostream& out, const VertexData<Point3>& vertices,
               const std::vector<Face>& faces) {
  out << "# vaultgraph: " << vertices.size() << " vertices, " << faces.size() << " faces\n";
  for (const Point3& p : vertices)
    out << "v " << Shortest{p.x()} << ' ' << Shortest{p.y()} << ' ' << Shortest{p.z()} << '\n';
  for (const Face& f : faces)
    out << "f " << f[0] + 1 << ' ' << f[1] + 1 << ' ' << f[2] + 1 << '\n';
}

void write_ply_binary(std::ostream& out, const ThrustNetwork& net,
                      const VertexData<double>& weights) {
  write_ply_header(out, net, "binary_little_endian");
  BinaryRecords r(out);
  for (std::size_t i = 0; i < net.vertices.size(); ++i) {
    const Point3& p = net.vertices[i];
    r.put(p.x()).put(p.y()).put(p.z()).put(weights.empty() ? 0.0 : weights[i]).put(net.loads[i]);
    r.put<std::uint8_t>(net.supported[i]).put<std::uint8_t>(net.hidden[i]);
  }
  putFaces(r, net.faces);
  for (std::size_t e = 0; e < net.edges.size(); ++e)
    r.put<std::int32_t>(net.edges[e][0])
        .put<std::int32_t>(net.edges[e][1])
        .put(net.force_densities[e])
        .put(net.axial_forces[e]);
}

void write_ply_binary(std::ostream& out, const Triangulation& t) {
  std::vector<char> hidden(t.points.size(), 0);
  for (int v : t.hidden)
    hidden[v] = 1;
  write_ply_header(out, t, "binary_little_endian");
  BinaryRecords r(out);
  for (std::size_t i = 0; i < t.points.size(); ++i)
    r.put(t.points[i].x())
        .put(t.points[i].y())
        .put(0.0)
        .put(t.weights[i])
        .put<std::uint8_t>(t.supported[i])
        .put<std::uint8_t>(hidden[i]);
  putFaces(r, t.faces);
}

}  // namespace vaultgraph::geometry
