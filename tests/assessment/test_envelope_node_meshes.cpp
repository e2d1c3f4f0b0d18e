// The Envelope node's `meshes` kind from an intrados PLY and an extrados OBJ (the two formats
// the issue names), sampled here from the spheres R -+ t/2 of a dome: its domain is the
// intrados' boundary circle, its self-weight the masonry column between the two surfaces
// (closed form: the shell over the disk r <= R_i, 2 pi / 3 [R_e^3 - (R_e^2 - R_i^2)^(3/2) -
// R_i^3]); the files swapped are an error located at intrados_file, naming the plan point.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <vaultgraph/vaultgraph.hpp>

using namespace vaultgraph;
using Catch::Matchers::Contains;
using nlohmann::json;

namespace {
constexpr int kRings = 24, kSectors = 96;

/// The sphere z = sqrt(r^2 - rho^2) over rho <= r as a centre and rings of vertices.
std::vector<std::array<double, 3>> sphereVertices(double r) {
  std::vector<std::array<double, 3>> v{{0, 0, r}};
  for (int k = 1; k <= kRings; ++k)
    for (int j = 0; j < kSectors; ++j) {
      const double rho = r * k / kRings, th = 2 * M_PI * j / kSectors;
      v.push_back(
          {rho * std::cos(th), rho * std::sin(th), std::sqrt(std::max(0.0, r * r - rho * rho))});
    }
  return v;
}

/// Triangles (0-based) of sphereVertices' grid.
std::vector<std::array<int, 3>> sphereTriangles() {
  auto id = [](int k, int j) { return k == 0 ? 0 : 1 + (k - 1) * kSectors + (j % kSectors); };
  std::vector<std::array<int, 3>> f;
  for (int j = 0; j < kSectors; ++j)
    f.push_back({0, id(1, j), id(1, j + 1)});
  for (int k = 1; k < kRings; ++k)
    for (int j = 0; j < kSectors; ++j) {
      f.push_back({id(k, j), id(k + 1, j), id(k + 1, j + 1)});
      f.push_back({id(k, j), id(k + 1, j + 1), id(k, j + 1)});
    }
  return f;
}

std::string writePly(const std::string& name, double r) {
  const std::string path = std::string(VAULTGRAPH_BUILD_DIR) + "/" + name;
  const auto v = sphereVertices(r);
  const auto f = sphereTriangles();
  std::ofstream out(path);
  out.precision(17);
  out << "ply\nformat ascii 1.0\nelement vertex " << v.size()
      << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << f.size()
      << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& p : v)
    out << p[0] << " " << p[1] << " " << p[2] << "\n";
  for (const auto& t : f)
    out << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  return path;
}

std::string writeObj(const std::string& name, double r) {
  const std::string path = std::string(VAULTGRAPH_BUILD_DIR) + "/" + name;
  std::ofstream out(path);
  out.precision(17);
  for (const auto& p : sphereVertices(r))
    out << "v " << p[0] << " " << p[1] << " " << p[2] << "\n";
  for (const auto& t : sphereTriangles())
    out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  return path;
}

json graph(const std::string& intrados, const std::string& extrados) {
  return {{"vaultgraph", 1},
          {"nodes",
           {{"env",
             {{"type", "Envelope"},
              {"params",
               {{"kind", "meshes"},
                {"intrados_file", intrados},
                {"extrados_file", extrados},
                {"density", 18},
                {"outline_spacing", 0.4}}}}},
            {"pts",
             {{"type", "PointSet"},
              {"params", {{"layout", "jittered_grid"}, {"nx", 33}, {"ny", 33}, {"seed", 2}}},
              {"inputs", {{"domain", "env.domain"}}}}},
            {"w",
             {{"type", "Weights"},
              {"params", {{"mode", "stress_potential"}, {"phi", "(x^2 + y^2)/2"}}},
              {"inputs", {{"points", "pts.points"}}}}},
            {"rt",
             {{"type", "RegularTriangulate"},
              {"inputs", {{"points", "pts.points"}, {"weights", "w.weights"}}}}},
            {"dual", {{"type", "PowerDual"}, {"inputs", {{"triangulation", "rt.triangulation"}}}}},
            {"fd", {{"type", "ForceDensity"}, {"inputs", {{"dual", "dual.diagram"}}}}},
            {"hs",
             {{"type", "HeightSolve"},
              {"inputs", {{"densities", "fd.densities"}, {"loads", "env.loads"}}}}}}},
          {"outputs",
           {{"vault", "hs.network"}, {"domain", "env.domain"}, {"envelope", "env.envelope"}}}};
}
}  // namespace

TEST_CASE("Envelope(meshes): an intrados PLY and an extrados OBJ give the shell's plan and weight",
          "[envelope]") {
  const double R = 5, t = 0.5, ri = R - t / 2, re = R + t / 2;
  const std::string intrados = writePly("envelope_intrados.ply", ri);
  const std::string extrados = writeObj("envelope_extrados.obj", re);
  Graph g = loadString(graph(intrados, extrados).dump(), "meshes.json");
  const json domain = g.evaluate("domain")->toJson();
  REQUIRE(domain["outer"].size() >= std::size_t(kSectors));
  for (const json& p : domain["outer"])  // the intrados' boundary: the 96-gon of radius R_i
    CHECK(std::hypot(p[0].get<double>(), p[1].get<double>()) <= ri + 1e-9);
  CHECK(g.evaluate("envelope")->toJson()["kind"] == "meshes");
  const json vault = g.evaluate("vault")->toJson();
  double total = 0;
  for (const json& f : vault["loads"])
    total += f.get<double>();
  const double column =
      18 * 2 * M_PI / 3 * (re * re * re - std::pow(re * re - ri * ri, 1.5) - ri * ri * ri);
  INFO("total load " << total << " kN, the shell's column over r <= R_i " << column << " kN");
  // the chords of both meshes and the vertex lumping near the rim (O(h), as for the dome)
  CHECK(total == Approx(column).epsilon(0.08));

  // swapped: the error is the node's, at intrados_file, naming where
  Graph swapped = loadString(graph(extrados, intrados).dump(), "swapped.json");
  try {
    swapped.evaluate("domain");
    FAIL("no error");
  } catch (const EvaluationError& e) {
    const Diagnostic& d = e.diagnostics().at(0);
    CHECK(d.node == "env");
    CHECK(d.pointer == "/nodes/env/params/intrados_file");
    CHECK_THAT(d.message, Contains("the intrados lies above the extrados at (0, 0)"));
  }
}
