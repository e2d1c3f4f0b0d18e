// JSON forms, content hashes, sizes and file exports of the domain value types.
#include "values.hpp"

#include <stdexcept>

#include "geometry/equilibrium/network_metrics.hpp"
#include "geometry/io/glb_writer.hpp"
#include "geometry/io/mesh_io.hpp"
#include "geometry/io/stream_writers.hpp"
#include "geometry/io/svg_pictures.hpp"
#include "non_finite_scan.hpp"

namespace vaultgraph::nodes {

namespace g = geometry;
using nlohmann::json;

namespace {

template <class T>
std::size_t bytesOf(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}

json pointsJson(const g::VertexData<g::Point2>& p) {
  json a = json::array();
  for (const g::Point2& q : p)
    a.push_back({q.x(), q.y()});
  return a;
}

json facesJson(const std::vector<g::Face>& faces) {
  json a = json::array();
  for (const g::Face& f : faces)
    a.push_back({f[0], f[1], f[2]});
  return a;
}

json boolsJson(const std::vector<bool>& b) {
  json a = json::array();
  for (bool x : b)
    a.push_back(bool(x));
  return a;
}

void hashPoints(Hasher& h, const g::VertexData<g::Point2>& p) {
  h.add(std::uint64_t(p.size()));
  for (const g::Point2& q : p)
    h.add(q.x()).add(q.y());
}
void hashBools(Hasher& h, const std::vector<bool>& b) {
  h.add(std::uint64_t(b.size()));
  for (bool x : b)
    h.add(static_cast<std::uint8_t>(x));
}
void hashLoops(Hasher& h, const std::vector<std::vector<int>>& loops) {
  h.add(std::uint64_t(loops.size()));
  for (const auto& l : loops)
    h.add(l);
}

void hashTriangulation(Hasher& h, const g::Triangulation& t) {
  hashPoints(h, t.points);
  h.add(t.weights).add(t.faces).add(t.hidden).add(t.support_z).add(t.flips);
  hashBools(h, t.supported);
  hashLoops(h, t.loops);
}

json triangulationJson(const g::Triangulation& t) {
  json j;
  j["vertices"] = pointsJson(t.points);
  j["weights"] = t.weights;
  j["faces"] = facesJson(t.faces);
  j["hidden"] = t.hidden;
  j["supported"] = boolsJson(t.supported);
  j["support_z"] = t.support_z;
  j["loops"] = t.loops;
  j["flips"] = t.flips;
  j["method"] = triangulationMethodName(t.method);
  json nonregular = json::array();
  for (const g::Edge& e : t.nonregular)
    nonregular.push_back({e[0], e[1]});
  j["nonregular_edges"] = nonregular;
  j["units"] = triangulationUnitsJson();
  return j;
}

json segmentsJson(const std::vector<g::SegmentTuple>& segments) {
  json a = json::array();
  for (const g::SegmentTuple& s : segments)
    a.push_back({{"loop", s.loop},
                 {"vertices", s.vertices},
                 {"cyclic", s.cyclic},
                 {"a", s.a},
                 {"b", s.b},
                 {"h", s.h},
                 {"residual", s.residual}});
  return a;
}

json powerCellsJson(const g::PowerDiagram& d) {
  json cells = json::array();
  for (int i = 0; i < d.cells.size(); ++i) {
    const auto cell = d.cells[i];
    cells.push_back(pointsJson(g::VertexData<g::Point2>(cell.begin(), cell.end())));
  }
  return cells;
}

json diagramJson(const g::PowerDiagram& d) {
  json j = triangulationJson(d.triangulation);
  j["circumcenters"] = pointsJson(d.circumcenters);
  json edges = json::array(), dual = json::array();
  for (std::size_t e = 0; e < d.topology.edges.size(); ++e) {
    edges.push_back({d.topology.edges[e][0], d.topology.edges[e][1]});
    const auto& de = d.dual_edges[e];
    dual.push_back({{de[0].x(), de[0].y()}, {de[1].x(), de[1].y()}});
  }
  j["edges"] = edges;
  j["dual_edges"] = dual;
  j["power_cells"] = powerCellsJson(d);
  j["power_cell_areas"] = d.cell_areas;
  j["segments"] = segmentsJson(d.segments);
  j["units"] = diagramUnitsJson();
  return j;
}

NonFiniteScan& scanTriangulation(NonFiniteScan& scan, const g::Triangulation& t) {
  return scan.add("vertices", t.points).add("weights", t.weights).add("support_z", t.support_z);
}

NonFiniteScan& scanDiagram(NonFiniteScan& scan, const g::PowerDiagram& d) {
  scanTriangulation(scan, d.triangulation)
      .add("circumcenters", d.circumcenters)
      .add("power_cell_areas", d.cell_areas);
  for (std::size_t e = 0; e < d.dual_edges.size() && !scan.result(); ++e)
    scan.add("dual_edges[" + std::to_string(e) + "]",
             std::vector<g::Point2>{d.dual_edges[e][0], d.dual_edges[e][1]});
  for (std::size_t k = 0; k < d.segments.size() && !scan.result(); ++k) {
    const g::SegmentTuple& s = d.segments[k];
    const std::string at = "segments[" + std::to_string(k) + "].";
    scan.add(at + "a", s.a).add(at + "b", s.b).add(at + "h", s.h).add(at + "residual", s.residual);
  }
  return scan;
}

NonFiniteScan& scanSummary(NonFiniteScan& scan, const g::ForceDensitySummary& s) {
  return scan.add("summary.min", s.min)
      .add("summary.max", s.max)
      .add("summary.mean", s.mean)
      .add("summary.median", s.median)
      .add("summary.bin_width", s.bin_width);
}

}  // namespace

const char* triangulationMethodName(g::TriangulationMethod method) {
  static const char* kMethods[] = {"cgal_regular", "constrained_delaunay_flips",
                                   "given_mesh_flips"};
  return kMethods[int(method)];
}

std::vector<double> scaledWeights(const NetworkValue& v) {
  // Phi -> lambda Phi with Phi_i = (|p_i|^2 - w_i)/2 (Eq. 9): w' = (1 - lambda)|p|^2 + lambda w
  const g::Triangulation& t = v.densities->dual->diagram.triangulation;
  const double lambda = v.network.lambda;
  std::vector<double> w(t.weights.size());
  for (std::size_t i = 0; i < w.size(); ++i)
    w[i] = (1 - lambda) * t.points[i].squaredNorm() + lambda * t.weights[i];
  return w;
}

// Units (docs/conventions.md): positions in m, weights in m^2 (Eq. 10), force densities in
// kN/m; the power diagram's points are gradients of Phi (kN m / m = kN), so a dual edge is
// r_e |e| long in kN and a power cell's area is in kN^2.
json networkUnitsJson() {
  return {// the base units by kind, as before
          {"length", "m"},
          {"force", "kN"},
          {"load", "kN"},
          {"reaction", "kN"},
          {"force_density", "kN/m"},
          {"axial_force", "kN"},
          {"area", "m^2"},
          {"weight", "m^2"},
          // every member with numbers
          {"vertices", "m"},
          {"weights", "m^2"},
          {"scaled_weights", "m^2"},
          {"force_densities", "kN/m"},
          {"axial_forces", "kN"},
          {"loads", "kN"},
          {"reactions", "kN"},
          {"reaction_vectors", "kN"},
          {"power_cell_areas", "kN^2"},
          {"support_loops", "kN"},
          {"residual", "kN"},
          {"lambda", "1"}};
}

json pointSetUnitsJson() {
  return {{"vertices", "m"}, {"support_z", "m"}};
}

json triangulationUnitsJson() {
  return {{"vertices", "m"}, {"weights", "m^2"}, {"support_z", "m"}};
}

json diagramUnitsJson() {
  json u = triangulationUnitsJson();
  for (const char* dual : {"circumcenters", "dual_edges", "power_cells", "segments.a", "segments.b",
                           "segments.residual"})
    u[dual] = "kN";
  u["power_cell_areas"] = "kN^2";
  u["segments.h"] = "kN m";
  return u;
}

json supportLoopsJson(const g::ThrustNetwork& network) {
  json loops = json::array();
  for (const g::SupportLoop& l : g::support_loops(network))
    loops.push_back({{"vertices", l.vertices},
                     {"thrust", l.thrust},
                     {"resultant", {l.resultant.x(), l.resultant.y(), l.resultant.z()}}});
  return loops;
}

json summaryJson(const g::ForceDensitySummary& s) {
  return {{"min", s.min},
          {"max", s.max},
          {"mean", s.mean},
          {"median", s.median},
          {"negative", s.negative},
          {"count", s.count},
          {"histogram", s.histogram},
          {"bin_width", s.bin_width},
          {"units",
           {{"min", "kN/m"},
            {"max", "kN/m"},
            {"mean", "kN/m"},
            {"median", "kN/m"},
            {"bin_width", "kN/m"}}}};
}

// ---- PointSet ----------------------------------------------------------------------------

std::size_t PointSetValue::approxBytes() const {
  return sizeof(*this) + bytesOf(points.points) + bytesOf(points.support_z) +
         points.supported.size() / 8 + bytesOf(initialFaces);
}
std::optional<Hash64> PointSetValue::contentHash() const {
  Hasher h;
  h.add(kTypeName);
  hashPoints(h, points.points);
  hashLoops(h, points.loops);
  hashBools(h, points.supported);
  h.add(points.support_z).add(points.convex).add(initialFaces);
  return h.digest();
}
json PointSetValue::toJson() const {
  json j;
  j["vertices"] = pointsJson(points.points);
  j["loops"] = points.loops;
  j["supported"] = boolsJson(points.supported);
  j["support_z"] = points.support_z;
  j["convex"] = points.convex;
  if (!initialFaces.empty()) j["initial_faces"] = facesJson(initialFaces);
  j["units"] = pointSetUnitsJson();
  return j;
}

// ---- Weights -----------------------------------------------------------------------------

std::size_t WeightsValue::approxBytes() const {
  return sizeof(*this) + bytesOf(weights);
}
std::optional<Hash64> WeightsValue::contentHash() const {
  Hasher h;
  h.add(kTypeName).add(*points->contentHash()).add(weights);
  return h.digest();
}
json WeightsValue::toJson() const {
  return {{"weights", weights}, {"units", {{"weights", "m^2"}}}};
}

// ---- Triangulation -----------------------------------------------------------------------

std::size_t TriangulationValue::approxBytes() const {
  const g::Triangulation& t = triangulation;
  return sizeof(*this) + bytesOf(t.points) + bytesOf(t.weights) + bytesOf(t.faces) +
         bytesOf(t.hidden) + bytesOf(t.support_z);
}
std::optional<Hash64> TriangulationValue::contentHash() const {
  Hasher h;
  h.add(kTypeName);
  hashTriangulation(h, triangulation);
  return h.digest();
}
json TriangulationValue::toJson() const {
  return triangulationJson(triangulation);
}
std::vector<ValueExport> TriangulationValue::exports() const {
  return {{"json", [this](std::ostream& os) { writeTriangulationJson(os, triangulation); }},
          {"obj",
           [this](std::ostream& os) {
             g::VertexData<g::Point3> flat;
             flat.reserve(triangulation.points.size());
             for (const g::Point2& p : triangulation.points)
               flat.emplace_back(p.x(), p.y(), 0.0);
             g::write_obj(os, flat, triangulation.faces);
           }},
          {"ply", [this](std::ostream& os) { g::write_ply_binary(os, triangulation); }},
          {"svg", [this](std::ostream& os) { g::write_triangulation_svg(os, triangulation); }}};
}

// ---- PowerDiagram ------------------------------------------------------------------------

std::size_t PowerDiagramValue::approxBytes() const {
  const g::PowerDiagram& d = diagram;
  std::size_t cells = 0;
  for (int i = 0; i < d.cells.size(); ++i)
    cells += d.cells[i].size() * sizeof(g::Point2);
  return sizeof(*this) + 2 * (bytesOf(d.triangulation.points) + bytesOf(d.triangulation.faces)) +
         bytesOf(d.circumcenters) + bytesOf(d.dual_edges) + cells + bytesOf(d.cell_areas) +
         bytesOf(d.topology.edges) * 4;
}
std::optional<Hash64> PowerDiagramValue::contentHash() const {
  // The dual is a function of its triangulation: hashing that identifies it.
  Hasher h;
  h.add(kTypeName);
  hashTriangulation(h, diagram.triangulation);
  return h.digest();
}
json PowerDiagramValue::toJson() const {
  return diagramJson(diagram);
}
json PowerDiagramValue::nonArrayJson() const {
  json j = triangulationNonArrayJson(diagram.triangulation);  // power_cells: two arrays
  j["segments"] = segmentsJson(diagram.segments);
  j["units"] = diagramUnitsJson();
  return j;
}
std::vector<ValueExport> PowerDiagramValue::exports() const {
  return {{"svg", [this](std::ostream& os) {
             // the densities and summary ForceDensity computes by default (Eq. 4, 20 bins)
             const g::EdgeData<double> r = g::hodge_star(diagram);
             g::write_force_diagram_svg(os, diagram, r,
                                        g::summarize_interior(r, diagram.topology, 20));
           }}};
}

// ---- ForceDensities ----------------------------------------------------------------------

const g::EdgeData<g::Edge>& ForceDensitiesValue::edges() const {
  return dual ? dual->diagram.topology.edges : network->edges;
}

std::size_t ForceDensitiesValue::approxBytes() const {
  return sizeof(*this) + bytesOf(densities) + bytesOf(summary.histogram);
}
std::optional<Hash64> ForceDensitiesValue::contentHash() const {
  Hasher h;
  h.add(kTypeName);
  if (dual) h.add(*dual->contentHash());
  if (network) {
    h.add(std::uint64_t(network->vertices.size()));
    for (const g::Point3& v : network->vertices)
      h.add(v.x()).add(v.y()).add(v.z());
    h.add(network->edges).add(network->thickness);
    hashBools(h, network->supported);
    hashBools(h, network->face_loaded);
    for (const auto& f : network->faces)
      h.add(f);
    for (const g::Point3& p : network->point_loads)
      h.add(p.x()).add(p.y()).add(p.z());
  }
  h.add(densities);
  return h.digest();
}
json ForceDensitiesValue::toJson() const {
  json edgeList = json::array();
  for (const g::Edge& e : edges())
    edgeList.push_back({e[0], e[1]});
  return {{"edges", edgeList},
          {"force_densities", densities},
          {"summary", summaryJson(summary)},
          {"units", {{"force_densities", "kN/m"}}}};
}
std::vector<ValueExport> ForceDensitiesValue::exports() const {
  if (!dual) return {};
  return {{"svg", [this](std::ostream& os) {
             g::write_force_diagram_svg(os, dual->diagram, densities, summary);
           }}};
}

// ---- ThrustNetwork -----------------------------------------------------------------------

const geometry::NetworkMetrics& NetworkValue::metrics() const {
  std::call_once(metricsOnce_, [this] { metrics_ = geometry::network_metrics(network); });
  return metrics_;
}

std::size_t NetworkValue::approxBytes() const {
  const g::ThrustNetwork& n = network;
  return sizeof(*this) + bytesOf(n.vertices) + bytesOf(n.faces) + bytesOf(n.edges) +
         bytesOf(n.force_densities) + bytesOf(n.axial_forces) + bytesOf(n.loads) +
         bytesOf(n.reactions) + bytesOf(n.reaction_vectors) + bytesOf(n.power_cell_areas);
}
std::optional<Hash64> NetworkValue::contentHash() const {
  const g::ThrustNetwork& n = network;
  Hasher h;
  h.add(kTypeName).add(*densities->contentHash());
  // the same byte stream as adding x, y, z of each vertex and x, y of each reaction vector
  // one number at a time (XXH3's digest depends on the bytes only, not on how they are
  // split), in a few large updates: the vertices as one block, the reactions' x, y gathered
  static_assert(sizeof(g::Point3) == 3 * sizeof(double), "Point3 is x, y, z contiguous");
  h.add(std::uint64_t(n.vertices.size()));
  h.addBytes(n.vertices.data(), n.vertices.size() * sizeof(g::Point3));
  h.add(n.loads).add(n.reactions).add(n.iterations);
  double xy[512];
  for (std::size_t i = 0; i < n.reaction_vectors.size();) {
    std::size_t k = 0;
    for (; k < 512 && i < n.reaction_vectors.size(); k += 2, ++i)
      xy[k] = n.reaction_vectors[i].x(), xy[k + 1] = n.reaction_vectors[i].y();
    h.addBytes(xy, k * sizeof(double));
  }
  return h.digest();
}
json NetworkValue::toJson() const {
  const g::ThrustNetwork& n = network;
  json vertices = json::array();
  for (const g::Point3& v : n.vertices)
    vertices.push_back({v.x(), v.y(), v.z()});
  json edges = json::array();
  for (const g::Edge& e : n.edges)
    edges.push_back({e[0], e[1]});
  std::vector<int> hidden;
  for (std::size_t i = 0; i < n.hidden.size(); ++i)
    if (n.hidden[i]) hidden.push_back(int(i));
  json j;
  j["vertices"] = vertices;
  if (densities->dual) j["weights"] = densities->dual->diagram.triangulation.weights;
  if (densities->network) j["polygons"] = densities->network->faces;
  j["faces"] = facesJson(n.faces);
  j["hidden"] = hidden;
  j["supported"] = boolsJson(n.supported);
  j["edges"] = edges;
  j["force_densities"] = n.force_densities;
  j["axial_forces"] = n.axial_forces;
  j["loads"] = n.loads;
  j["power_cell_areas"] = n.power_cell_areas;
  j["reactions"] = n.reactions;
  json reactionVectors = json::array();
  for (const g::Point3& R : n.reaction_vectors)
    reactionVectors.push_back({R.x(), R.y(), R.z()});
  j["reaction_vectors"] = reactionVectors;
  j["support_loops"] = supportLoopsJson(n);
  j["units"] = networkUnitsJson();
  j["residual"] = {{"max", n.residual_max}, {"rms", n.residual_rms}};
  j["iterations"] = n.iterations;
  j["lambda"] = n.lambda;
  if (n.lambda != 1 && densities->dual) j["scaled_weights"] = scaledWeights(*this);
  j["force_density_summary"] = summaryJson(densities->summary);
  return j;
}
std::vector<ValueExport> NetworkValue::exports() const {
  std::vector<ValueExport> out = {
      {"json", [this](std::ostream& os) { writeNetworkJson(os, *this); }},
      {"obj", [this](std::ostream& os) { g::write_obj(os, network.vertices, network.faces); }},
      {"ply", [this](std::ostream& os) {
         const auto& dual = densities->dual;
         g::write_ply_binary(os, network,
                             dual ? dual->diagram.triangulation.weights : g::VertexData<double>{});
       }}};
  out.push_back({"svg", [this](std::ostream& os) { g::write_network_svg(os, network); }});
  out.push_back({"compas.json", [this](std::ostream& os) { writeCompasMeshJson(os, *this); }});
  out.push_back({"glb", [this](std::ostream& os) {
                   g::write_glb(os, network.vertices, network.faces, network.edges);
                 }});
  return out;
}

}  // namespace vaultgraph::nodes

// ---- non-finite numbers (Value::firstNonFinite) ------------------------------------------

namespace vaultgraph::nodes {

std::optional<std::string> PointSetValue::firstNonFinite() const {
  return NonFiniteScan().add("vertices", points.points).add("support_z", points.support_z).result();
}
std::optional<std::string> WeightsValue::firstNonFinite() const {
  return NonFiniteScan().add("weights", weights).result();
}
std::optional<std::string> TriangulationValue::firstNonFinite() const {
  NonFiniteScan scan;
  return scanTriangulation(scan, triangulation).result();
}
std::optional<std::string> PowerDiagramValue::firstNonFinite() const {
  NonFiniteScan scan;
  return scanDiagram(scan, diagram).result();
}
std::optional<std::string> ForceDensitiesValue::firstNonFinite() const {
  NonFiniteScan scan;
  scan.add("densities", densities);
  return scanSummary(scan, summary).result();
}
std::optional<std::string> NetworkValue::firstNonFinite() const {
  return NonFiniteScan()
      .add("vertices", network.vertices)
      .add("force_densities", network.force_densities)
      .add("axial_forces", network.axial_forces)
      .add("loads", network.loads)
      .add("reactions", network.reactions)
      .add("reaction_vectors", network.reaction_vectors)
      .add("power_cell_areas", network.power_cell_areas)
      .add("residual_max", network.residual_max)
      .add("residual_rms", network.residual_rms)
      .result();
}

}  // namespace vaultgraph::nodes
