// NAME.json of the two values that grow with the network (ThrustNetwork, Triangulation),
// streamed member by member: the same bytes as writeJson(value.toJson()) (a test checks it),
// without the JSON document, which at 10^6 vertices takes several times the network's memory
// and most of the writing time. Members in key order, as nlohmann-json's objects keep them.
#include <type_traits>

#include "values.hpp"
#include "vaultgraph/engine/json_text.hpp"

namespace vaultgraph::nodes {

namespace g = geometry;

namespace {

template <class T>
void appendScalar(std::string& text, const T& x) {
  if constexpr (std::is_same_v<T, bool>)
    text += x ? "true" : "false";
  else if constexpr (std::is_floating_point_v<T>)
    appendJsonNumber(text, double(x));
  else
    appendJsonNumber(text, static_cast<long long>(x));
}

/// [a, b, c] of a short fixed-size tuple (a point, a face, an edge).
template <class Tuple>
void appendTuple(std::string& text, const Tuple& t, int size) {
  text += '[';
  for (int i = 0; i < size; ++i) {
    if (i) text += ", ";
    appendScalar(text, t[i]);
  }
  text += ']';
}

template <class T>
void scalars(JsonObjectStream& j, std::string_view key, const std::vector<T>& v) {
  j.array(key, v.size(), true,
          [&](std::string& text, std::size_t k) { appendScalar(text, T(v[k])); });
}

template <class T>
void tuples(JsonObjectStream& j, std::string_view key, const std::vector<T>& v, int size) {
  j.array(key, v.size(), false,
          [&](std::string& text, std::size_t k) { appendTuple(text, v[k], size); });
}

}  // namespace

void writeNetworkJson(std::ostream& out, const NetworkValue& value) {
  const g::ThrustNetwork& n = value.network;
  std::vector<int> hidden;
  for (std::size_t i = 0; i < n.hidden.size(); ++i)
    if (n.hidden[i]) hidden.push_back(int(i));
  JsonObjectStream j(out);
  scalars(j, "axial_forces", n.axial_forces);
  tuples(j, "edges", n.edges, 2);
  tuples(j, "faces", n.faces, 3);
  scalars(j, "force_densities", n.force_densities);
  j.member("force_density_summary", summaryJson(value.densities->summary));
  scalars(j, "hidden", hidden);
  j.member("iterations", n.iterations);
  j.member("lambda", n.lambda);
  scalars(j, "loads", n.loads);
  if (value.densities->network) j.member("polygons", value.densities->network->faces);
  scalars(j, "power_cell_areas", n.power_cell_areas);
  tuples(j, "reaction_vectors", n.reaction_vectors, 3);
  scalars(j, "reactions", n.reactions);
  j.member("residual", {{"max", n.residual_max}, {"rms", n.residual_rms}});
  if (n.lambda != 1 && value.densities->dual) scalars(j, "scaled_weights", scaledWeights(value));
  j.member("support_loops", supportLoopsJson(n));
  scalars(j, "supported", n.supported);
  j.member("units", networkUnitsJson());
  tuples(j, "vertices", n.vertices, 3);
  if (value.densities->dual)
    scalars(j, "weights", value.densities->dual->diagram.triangulation.weights);
  j.finish();
  out << '\n';
}

void writeTriangulationJson(std::ostream& out, const g::Triangulation& t) {
  JsonObjectStream j(out);
  tuples(j, "faces", t.faces, 3);
  j.member("flips", t.flips);
  scalars(j, "hidden", t.hidden);
  j.member("loops", t.loops);
  j.member("method", triangulationMethodName(t.method));
  tuples(j, "nonregular_edges", t.nonregular, 2);
  scalars(j, "support_z", t.support_z);
  scalars(j, "supported", t.supported);
  j.member("units", triangulationUnitsJson());
  tuples(j, "vertices", t.points, 2);
  scalars(j, "weights", t.weights);
  j.finish();
  out << '\n';
}

}  // namespace vaultgraph::nodes
