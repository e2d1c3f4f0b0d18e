// COMPAS mesh JSON reading and writing (see compas_json.hpp).
#include "compas_json.hpp"

#include <algorithm>
#include <map>
#include <ostream>
#include <set>
#include <stdexcept>

#include "geometry/core/number_text.hpp"
#include "values.hpp"

namespace vaultgraph::nodes {

namespace g = geometry;
using nlohmann::json;

namespace {

const json* findDiagram(const json& doc, CompasDiagram which, std::string& source) {
  const json* items = nullptr;
  if (doc.contains("scene") && doc["scene"].contains("data") &&
      doc["scene"]["data"].contains("items"))
    items = &doc["scene"]["data"]["items"];
  if (items) {
    const char* wanted[2] = {"ThrustDiagram", "FormDiagram"};
    if (which == CompasDiagram::Form) wanted[0] = wanted[1] = "FormDiagram";
    if (which == CompasDiagram::Thrust) wanted[1] = "ThrustDiagram";
    for (const char* w : wanted)
      for (const json& item : *items) {
        const std::string dtype = item.value("dtype", "");
        if (dtype.size() >= std::string(w).size() &&
            dtype.compare(dtype.size() - std::string(w).size(), std::string::npos, w) == 0 &&
            item.contains("data")) {
          source = w;
          return &item["data"];
        }
      }
    throw std::runtime_error(
        std::string("the session has no ") +
        (which == CompasDiagram::Form ? "FormDiagram" : "ThrustDiagram or FormDiagram"));
  }
  if (doc.contains("data") && doc["data"].is_object() && doc["data"].contains("vertex")) {
    source = doc.value("dtype", "mesh");
    return &doc["data"];
  }
  if (doc.contains("vertex") && doc.contains("face")) {
    source = "mesh";
    return &doc;
  }
  throw std::runtime_error(
      "neither a RhinoVAULT session (scene.data.items) nor a COMPAS mesh (vertex, face)");
}

double number(const json& attrs, const json& defaults, const char* key, double fallback) {
  auto it = attrs.find(key);
  if (it != attrs.end() && it->is_number()) return it->get<double>();
  auto d = defaults.find(key);
  if (d != defaults.end() && d->is_number()) return d->get<double>();
  return fallback;
}

bool flag(const json& attrs, const json& defaults, const char* key, bool fallback) {
  auto it = attrs.find(key);
  if (it != attrs.end() && it->is_boolean()) return it->get<bool>();
  auto d = defaults.find(key);
  if (d != defaults.end() && d->is_boolean()) return d->get<bool>();
  return fallback;
}

}  // namespace

g::PolygonNetwork readCompasNetwork(const json& doc, CompasDiagram which, std::string& source) {
  const json& m = *findDiagram(doc, which, source);
  for (const char* k : {"vertex", "face"})
    if (!m.contains(k) || !m[k].is_object())
      throw std::runtime_error(source + ": no \"" + k + "\" object");
  const json empty = json::object();
  const json& dva =
      m.contains("default_vertex_attributes") ? m["default_vertex_attributes"] : empty;
  const json& dea = m.contains("default_edge_attributes") ? m["default_edge_attributes"] : empty;
  const json& dfa = m.contains("default_face_attributes") ? m["default_face_attributes"] : empty;
  // Vertex keys are strings of integers; order them numerically.
  std::vector<std::pair<long long, std::string>> keys;
  for (auto it = m["vertex"].begin(); it != m["vertex"].end(); ++it) {
    try {
      keys.emplace_back(std::stoll(it.key()), it.key());
    } catch (const std::exception&) {
      throw std::runtime_error(source + ": vertex key '" + it.key() + "' is not an integer");
    }
  }
  std::sort(keys.begin(), keys.end());
  std::map<long long, int> index;
  g::PolygonNetwork net;
  for (const auto& [k, name] : keys) {
    const json& a = m["vertex"][name];
    index[k] = int(net.vertices.size());
    net.vertices.emplace_back(number(a, dva, "x", 0), number(a, dva, "y", 0),
                              number(a, dva, "z", 0));
    net.supported.push_back(flag(a, dva, "is_support", false));
    net.thickness.push_back(number(a, dva, "t", 1.0));
    net.point_loads.emplace_back(number(a, dva, "px", 0), number(a, dva, "py", 0),
                                 number(a, dva, "pz", 0));
  }
  auto vertexIndex = [&](long long k, const std::string& where) {
    auto it = index.find(k);
    if (it == index.end())
      throw std::runtime_error(source + ": " + where + " names vertex " + std::to_string(k) +
                               ", which does not exist");
    return it->second;
  };
  std::vector<std::pair<long long, std::string>> faceKeys;
  for (auto it = m["face"].begin(); it != m["face"].end(); ++it)
    faceKeys.emplace_back(std::stoll(it.key()), it.key());
  std::sort(faceKeys.begin(), faceKeys.end());
  std::map<g::Edge, json> edgeAttrs;  // every face edge, with its edgedata when present
  for (const auto& [k, name] : faceKeys) {
    std::vector<int> face;
    for (const json& v : m["face"][name])
      face.push_back(vertexIndex(v.get<long long>(), "face " + name));
    const json* fd =
        m.contains("facedata") && m["facedata"].contains(name) ? &m["facedata"][name] : &empty;
    net.faces.push_back(face);
    net.face_loaded.push_back(flag(*fd, dfa, "_is_loaded", true));
    for (std::size_t i = 0; i < face.size(); ++i) {
      int u = face[i], v = face[(i + 1) % face.size()];
      edgeAttrs.emplace(g::Edge{std::min(u, v), std::max(u, v)}, json::object());
    }
  }
  if (m.contains("edgedata"))
    for (auto it = m["edgedata"].begin(); it != m["edgedata"].end(); ++it) {
      long long u = 0, v = 0;
      if (std::sscanf(it.key().c_str(), "(%lld, %lld)", &u, &v) != 2 &&
          std::sscanf(it.key().c_str(), "(%lld,%lld)", &u, &v) != 2)
        throw std::runtime_error(source + ": edgedata key '" + it.key() + "' is not \"(u, v)\"");
      int a = vertexIndex(u, "edge " + it.key()), b = vertexIndex(v, "edge " + it.key());
      edgeAttrs[g::Edge{std::min(a, b), std::max(a, b)}] = it.value();
    }
  for (const auto& [e, a] : edgeAttrs) {  // std::map: edges sorted, i < j
    if (!flag(a, dea, "_is_edge", true)) continue;
    net.edges.push_back(e);
    net.q.push_back(number(a, dea, "q", 1.0));
  }
  if (net.edges.empty()) throw std::runtime_error(source + ": no edges carry force (_is_edge)");
  g::validate_polygon_network(net);
  return net;
}

void writeCompasMeshJson(std::ostream& os, const g::ThrustNetwork& net,
                         const std::vector<std::vector<int>>& polygons) {
  // the faces: the imported polygons, else the network's triangles (read in place)
  const std::size_t face_count = polygons.empty() ? net.faces.size() : polygons.size();
  auto face_size = [&](std::size_t f) { return polygons.empty() ? 3 : polygons[f].size(); };
  auto corner = [&](std::size_t f, std::size_t k) {
    return polygons.empty() ? net.faces[f][k] : polygons[f][k];
  };
  os << "{\"dtype\": \"compas.datastructures/Mesh\", \"data\": {\n"
     << " \"attributes\": {\"name\": \"vaultgraph thrust network\"},\n"
     << " \"default_vertex_attributes\": {\"x\": 0.0, \"y\": 0.0, \"z\": 0.0, "
        "\"is_support\": false, \"px\": 0.0, \"py\": 0.0, \"pz\": 0.0, \"t\": 1.0},\n"
     << " \"default_edge_attributes\": {\"q\": 1.0, \"_is_edge\": true},\n"
     << " \"default_face_attributes\": {\"_is_loaded\": true},\n";
  os << " \"vertex\": {";
  bool first = true;
  for (std::size_t i = 0; i < net.vertices.size(); ++i) {
    if (net.hidden[i]) continue;
    const g::Point3& v = net.vertices[i];
    os << (first ? "\n  \"" : ",\n  \"") << i << "\": {\"x\": " << g::JsonNumber{v.x()}
       << ", \"y\": " << g::JsonNumber{v.y()} << ", \"z\": " << g::JsonNumber{v.z()}
       << ", \"is_support\": " << (net.supported[i] ? "true" : "false")
       << ", \"pz\": " << g::JsonNumber{-net.loads[i]} << "}";
    first = false;
  }
  os << "},\n \"face\": {";
  for (std::size_t f = 0; f < face_count; ++f) {
    os << (f ? ",\n  \"" : "\n  \"") << f << "\": [";
    for (std::size_t k = 0; k < face_size(f); ++k)
      os << (k ? ", " : "") << corner(f, k);
    os << "]";
  }
  os << "},\n \"facedata\": {},\n \"edgedata\": {";
  bool anyEdge = false;
  auto edgeKey = [&](const g::Edge& e) {
    os << (anyEdge ? ",\n  \"(" : "\n  \"(") << e[0] << ", " << e[1] << ")\": ";
    anyEdge = true;
  };
  for (std::size_t e = 0; e < net.edges.size(); ++e) {
    edgeKey(net.edges[e]);
    os << "{\"q\": " << g::JsonNumber{net.force_densities[e]}
       << ", \"_f\": " << g::JsonNumber{net.axial_forces[e]} << ", \"_is_edge\": true}";
  }
  std::vector<g::Edge> carrying(net.edges.begin(), net.edges.end());
  std::sort(carrying.begin(), carrying.end());
  // Face edges that carry no force (diagonals of fanned polygons) are marked so, once each.
  std::vector<g::Edge> idle;
  for (std::size_t f = 0; f < face_count; ++f)
    for (std::size_t k = 0, m = face_size(f); k < m; ++k) {
      const int u = corner(f, k), v = corner(f, (k + 1) % m);
      idle.push_back({std::min(u, v), std::max(u, v)});
    }
  std::sort(idle.begin(), idle.end());
  idle.erase(std::unique(idle.begin(), idle.end()), idle.end());
  for (const g::Edge& e : idle)
    if (!std::binary_search(carrying.begin(), carrying.end(), e)) {
      edgeKey(e);
      os << "{\"_is_edge\": false}";
    }
  os << "},\n \"max_vertex\": " << (net.vertices.empty() ? -1 : int(net.vertices.size()) - 1)
     << ",\n \"max_face\": " << int(face_count) - 1 << "\n}}\n";
}

void writeCompasMeshJson(std::ostream& out, const NetworkValue& v) {
  writeCompasMeshJson(
      out, v.network,
      v.densities->network ? v.densities->network->faces : std::vector<std::vector<int>>{});
}

}  // namespace vaultgraph::nodes
