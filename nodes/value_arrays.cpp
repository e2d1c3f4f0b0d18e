// The network's and the triangulation's members as typed arrays in place (ArrayValue, see
// vaultgraph/engine/value_arrays.hpp), for hosts that read them without JSON: doubles and
// int32 indices point into the value; packed bools and hidden-vertex lists are small copies.
#include "values.hpp"

namespace vaultgraph::nodes {

namespace g = geometry;

namespace {

static_assert(sizeof(g::Point3) == 3 * sizeof(double) && sizeof(g::Point2) == 2 * sizeof(double),
              "points must be packed doubles to be read in place");
static_assert(sizeof(g::Face) == 3 * sizeof(std::int32_t) &&
                  sizeof(g::Edge) == 2 * sizeof(std::int32_t),
              "faces and edges must be packed int32 to be read in place");

using Element = ValueArray::Element;

ValueArray doubles(std::string name, const std::vector<double>& v) {
  return {std::move(name), Element::float64, {v.size()}, v.data(), nullptr};
}

template <class Row>
ValueArray rows(std::string name, Element element, const std::vector<Row>& v, std::size_t cols) {
  return {std::move(name), element, {v.size(), cols}, v.data(), nullptr};
}

ValueArray bools(std::string name, const std::vector<bool>& b) {
  auto copy = std::make_shared<std::vector<std::uint8_t>>(b.begin(), b.end());
  return {std::move(name), Element::boolean, {copy->size()}, copy->data(), copy};
}

ValueArray indices(std::string name, std::vector<std::int32_t> v) {
  auto copy = std::make_shared<std::vector<std::int32_t>>(std::move(v));
  return {std::move(name), Element::int32, {copy->size()}, copy->data(), copy};
}

}  // namespace

std::vector<ValueArray> NetworkValue::arrays() const {
  const g::ThrustNetwork& n = network;
  std::vector<std::int32_t> hidden;
  for (std::size_t i = 0; i < n.hidden.size(); ++i)
    if (n.hidden[i]) hidden.push_back(std::int32_t(i));
  std::vector<ValueArray> out = {rows("vertices", Element::float64, n.vertices, 3),
                                 rows("faces", Element::int32, n.faces, 3),
                                 rows("edges", Element::int32, n.edges, 2),
                                 indices("hidden", std::move(hidden)),
                                 bools("supported", n.supported),
                                 doubles("force_densities", n.force_densities),
                                 doubles("axial_forces", n.axial_forces),
                                 doubles("loads", n.loads),
                                 doubles("power_cell_areas", n.power_cell_areas),
                                 doubles("reactions", n.reactions),
                                 rows("reaction_vectors", Element::float64, n.reaction_vectors, 3)};
  if (densities->dual)
    out.push_back(doubles("weights", densities->dual->diagram.triangulation.weights));
  if (network.lambda != 1 && densities->dual) {  // one double per vertex: an array, not JSON
    auto scaled = std::make_shared<std::vector<double>>(scaledWeights(*this));
    out.push_back({"scaled_weights", Element::float64, {scaled->size()}, scaled->data(), scaled});
  }
  return out;
}

nlohmann::json NetworkValue::nonArrayJson() const {
  nlohmann::json j;
  if (densities->network) j["polygons"] = densities->network->faces;
  j["residual"] = {{"max", network.residual_max}, {"rms", network.residual_rms}};
  j["iterations"] = network.iterations;
  j["lambda"] = network.lambda;
  j["support_loops"] = supportLoopsJson(network);
  j["units"] = networkUnitsJson();
  j["force_density_summary"] = summaryJson(densities->summary);
  return j;
}

namespace {

std::vector<ValueArray> triangulationArrays(const g::Triangulation& t) {
  return {rows("vertices", Element::float64, t.points, 2),
          doubles("weights", t.weights),
          rows("faces", Element::int32, t.faces, 3),
          indices("hidden", std::vector<std::int32_t>(t.hidden.begin(), t.hidden.end())),
          bools("supported", t.supported),
          doubles("support_z", t.support_z)};
}

}  // namespace

nlohmann::json triangulationNonArrayJson(const g::Triangulation& t) {
  nlohmann::json j;
  j["loops"] = t.loops;
  j["flips"] = t.flips;
  j["method"] = triangulationMethodName(t.method);
  nlohmann::json nonregular = nlohmann::json::array();
  for (const g::Edge& e : t.nonregular)
    nonregular.push_back({e[0], e[1]});
  j["nonregular_edges"] = nonregular;
  j["units"] = triangulationUnitsJson();
  return j;
}

std::vector<ValueArray> TriangulationValue::arrays() const {
  return triangulationArrays(triangulation);
}

nlohmann::json TriangulationValue::nonArrayJson() const {
  return triangulationNonArrayJson(triangulation);
}

static_assert(sizeof(std::array<g::Point2, 2>) == 4 * sizeof(double),
              "dual edges must be packed doubles to be read in place");

std::vector<ValueArray> PowerDiagramValue::arrays() const {
  const g::PowerDiagram& d = diagram;
  std::vector<ValueArray> out = triangulationArrays(d.triangulation);
  out.push_back(rows("circumcenters", Element::float64, d.circumcenters, 2));
  out.push_back(rows("edges", Element::int32, d.topology.edges, 2));
  out.push_back(
      {"dual_edges", Element::float64, {d.dual_edges.size(), 2, 2}, d.dual_edges.data(), nullptr});
  out.push_back(doubles("power_cell_areas", d.cell_areas));
  // power_cells as two arrays (not JSON): cell i is power_cell_points[offsets[i] ..
  // offsets[i + 1]); the points in place (the lists are stored back to back), offsets a copy
  const g::Point2* base = d.cells.size() > 0 ? d.cells[0].begin() : nullptr;
  std::vector<std::int32_t> offsets(1, 0);
  for (int i = 0; i < d.cells.size(); ++i)
    offsets.push_back(std::int32_t(d.cells[i].end() - base));
  const std::size_t points = std::size_t(offsets.back());
  auto owned = std::make_shared<std::vector<std::int32_t>>(std::move(offsets));
  out.push_back({"power_cell_offsets", Element::int32, {owned->size()}, owned->data(), owned});
  out.push_back({"power_cell_points", Element::float64, {points, 2}, base, nullptr});
  return out;
}

}  // namespace vaultgraph::nodes
